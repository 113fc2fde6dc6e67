// --max-contamination (exact/contamination_cap.h): the parser, each room's cap, and the
// capped problem's least energy equal to the Pareto front's point within the cap.
#include "recur/scenario/exact/contamination_cap.h"

#include <gtest/gtest.h>

#include "recur/base/error.h"
#include "recur/scenario/exact/exact_extras.h"
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/example_problems.h"

namespace recur::scenario {
namespace {

TEST(ContaminationCap, ParsesNumbersAndShares) {
  const ContaminationCap a = parse_contamination_cap("4");
  EXPECT_FALSE(a.share);
  EXPECT_EQ(a.absolute, 4);
  const ContaminationCap b = parse_contamination_cap("62.5%");
  EXPECT_TRUE(b.share);
  EXPECT_EQ(b.basis_points, 6250);
  EXPECT_EQ(parse_contamination_cap("100%").basis_points, 10000);
  EXPECT_EQ(parse_contamination_cap("0").absolute, 0);
  for (const char* bad : {"", "-1", "4.5", "x%", "0%", "101%", "80.125%", "%", "1e3"})
    EXPECT_THROW(parse_contamination_cap(bad), Error) << bad;
}

TEST(ContaminationCap, EachRoomsCapIsItsShareRoundedDown) {
  const ContaminationCap c = parse_contamination_cap("80%");
  EXPECT_EQ(cap_of_room(c, 14), 11);  // 11.2
  EXPECT_EQ(cap_of_room(c, 10), 8);
  EXPECT_EQ(cap_of_room(parse_contamination_cap("5"), 14), 5);
}

TEST(ContaminationCap, TheCappedProblemLowersOnlyThresholdsAboveTheCap) {
  PlanProblem p = reduced_building(4);
  p.rooms[0].threshold = 6;
  const PlanProblem q = with_contamination_cap(p, parse_contamination_cap("8"));
  EXPECT_EQ(q.rooms[0].threshold, 6);  // 6 <= 8 + 1: unchanged
  for (size_t i = 1; i < q.rooms.size(); ++i) EXPECT_EQ(q.rooms[i].threshold, 9);
  p.rooms[1].omega = 9;
  EXPECT_THROW(with_contamination_cap(p, parse_contamination_cap("8")), Error);
}

TEST(ContaminationCap, LeastEnergyUnderTheCapIsTheFrontsPoint) {
  PlanProblem p = reduced_building(4);
  for (PlanRoom& r : p.rooms) r.threshold = 14;
  const ParetoFront front = pareto_front(p);
  ASSERT_GE(front.points.size(), 2u);
  for (const ParetoPoint& point : front.points) {
    const ExactResult r = solve_exact(with_contamination_cap(
        p, parse_contamination_cap(std::to_string(point.worst_contamination))));
    ASSERT_EQ(r.status, ExactStatus::Optimal);
    EXPECT_EQ(r.schedule->energy, point.energy) << "cap " << point.worst_contamination;
    EXPECT_LE(r.schedule->worst_contamination, point.worst_contamination);
  }
}

}  // namespace
}  // namespace recur::scenario
