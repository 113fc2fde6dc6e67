// The paper's case study (reduced.prism) against PRISM's figures in
// /work/shared/case-study/README.md: R{"combined"}min=? [ F t=T ] at g = 1..4.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pomdp_test_models.h"
#include "recur/solve/pomdp/fixed_grid.h"

namespace recur::solve::pomdp {
namespace {

struct CaseRow {
  uint32_t g;
  uint64_t grid_points;
  double lower, upper;
};

class ReducedCaseStudy : public ::testing::TestWithParam<CaseRow> {};

TEST_P(ReducedCaseStudy, MatchesPrism) {
  const CaseRow row = GetParam();
  std::vector<uint32_t> unobs;
  model::Model m = test::make_reduced_case_study(unobs);
  ASSERT_EQ(m.num_states(), 4871u);
  ASSERT_EQ(m.num_transitions(), 31137u);
  GridOptions opt;
  opt.resolution = row.g;
  opt.min = true;
  opt.unobservation = unobs;
  GridResult r = fixed_grid_reward(m, m.rewards[0], m.label("target"), opt);
  EXPECT_EQ(r.stats.grid_points, row.grid_points);
  EXPECT_TRUE(r.stats.acyclic);
  EXPECT_NEAR(r.lower, row.lower, 1e-5);
  EXPECT_NEAR(r.upper, row.upper, 1e-5);
  std::printf("g=%u [%.6f, %.6f] solved %llu of %llu grid points, %u strategy states, %.3f s\n",
              row.g, r.lower, r.upper, static_cast<unsigned long long>(r.stats.grid_points_solved),
              static_cast<unsigned long long>(r.stats.grid_points), r.stats.strategy_states,
              r.stats.seconds);
}

INSTANTIATE_TEST_SUITE_P(Prism, ReducedCaseStudy,
                         ::testing::Values(CaseRow{1, 4639, 5475.698193, 8168.452993},
                                           CaseRow{2, 25836, 6408.643942, 8168.452993},
                                           CaseRow{3, 114314, 6964.099736, 8168.452993},
                                           CaseRow{4, 441279, 7343.597481, 8168.452993}));

}  // namespace
}  // namespace recur::solve::pomdp
