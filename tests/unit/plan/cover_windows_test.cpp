// The cover windows are CT and ωC restated: on random walks, a room's windows all hold a
// visit exactly when its contamination, simulated by the scenario's rule (0 at a step with a
// robot, + rate otherwise, from ω at step 0), stays below the threshold and ends within ω.
#include "recur/plan/cover_windows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "random_plans.h"

namespace recur::plan {
namespace {

using scenario::PlanProblem;
using scenario::PlanRoom;

// The scenario's contamination rule for one room, started at `omega`.
bool room_keeps(const PlanProblem& pb, const PlanRoom& room, int omega,
                const std::vector<std::vector<int>>& place, bool recurrence) {
  int c = omega;
  if (c >= room.threshold) return false;
  for (int t = 1; t <= pb.period; ++t) {
    const bool there =
        std::find(place[t].begin(), place[t].end(), room.place) != place[t].end();
    c = there ? 0 : c + room.rate;
    if (c >= room.threshold) return false;
  }
  return !recurrence || c <= omega;
}

TEST(CoverWindows, AreContaminationOnRandomWalks) {
  std::mt19937 rng(11);
  int kept = 0, broken = 0, auto_rooms = 0, fixed_rooms = 0;
  for (int i = 0; i < 400; ++i) {
    PlanProblem pb = testing::plan_of(rng, 1 + i % 2, 10);
    const bool recurrence = i % 5 != 0;
    const int k = static_cast<int>(pb.robots.size());
    // random walks along doors (sharing does not matter for contamination)
    std::vector<std::vector<int>> place(pb.period + 1, std::vector<int>(k));
    for (int r = 0; r < k; ++r) {
      int p = pb.robots[r].start;
      for (int t = 0; t <= pb.period; ++t) {
        place[t][r] = p;
        const auto& d = pb.doors[p];
        const int choice = std::uniform_int_distribution<int>(-1, static_cast<int>(d.size()) - 1)(rng);
        if (choice >= 0) p = d[choice];
      }
    }
    const RoomCover cover = cover_windows(pb, recurrence);
    const std::vector<int> omega = room_omega_of(pb, place, recurrence);
    for (size_t j = 0; j < pb.rooms.size(); ++j) {
      const PlanRoom& room = pb.rooms[j];
      bool windows_hit = true;
      for (const CoverWindow& w : cover.windows) {
        if (w.room != static_cast<int>(j)) continue;
        bool hit = false;
        for (int t : w.steps) hit = hit || place[t][0] == room.place ||
                                        (k > 1 && place[t][1] == room.place);
        windows_hit = windows_hit && hit;
      }
      const bool impossible = std::any_of(cover.impossible.begin(), cover.impossible.end(),
                                          [&](const std::string& s) {
                                            return s.rfind(pb.places[room.place].name + ":", 0) == 0;
                                          });
      bool truth;
      if (room.omega || !recurrence) {
        ++fixed_rooms;
        truth = room_keeps(pb, room, room.omega.value_or(0), place, recurrence);
      } else {
        ++auto_rooms;
        // auto: some ω works; the tightest is the contamination at T (room_omega_of)
        truth = false;
        for (int w = 0; w < room.threshold && !truth; ++w)
          truth = room_keeps(pb, room, w, place, true);
        if (truth) {
          EXPECT_TRUE(room_keeps(pb, room, omega[j], place, true));
        }
      }
      SCOPED_TRACE("instance " + std::to_string(i) + " room " + std::to_string(j));
      EXPECT_EQ(windows_hit && !impossible, truth);
      (truth ? kept : broken) += 1;
    }
  }
  // the sample exercises both outcomes and both kinds of ω
  EXPECT_GT(kept, 100);
  EXPECT_GT(broken, 100);
  EXPECT_GT(auto_rooms, 100);
  EXPECT_GT(fixed_rooms, 100);
}

}  // namespace
}  // namespace recur::plan
