#include "recur/solve/steady.h"

#include <gtest/gtest.h>

#include <cmath>

#include "recur/base/error.h"
#include "support/recur_test.h"
#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

using test::make_dtmc;
using test::value_of;

TEST(SteadyState, TwoBsccs) {
  // 0 -> 1 (1/3), 3 (2/3); BSCC {1, 2}: 1 -> 2, 2 -> 1 (1/2), 2 (1/2); BSCC {3}.
  auto m = make_dtmc({{{1, 1.0 / 3}, {3, 2.0 / 3}}, {{2, 1}}, {{1, 0.5}, {2, 0.5}}, {{3, 1}}});
  Solution s = steady_state(m, {0, 0, 1, 0}, {});
  EXPECT_TRUE(s.stats.converged);
  EXPECT_NEAR(s.values[1], value_of("2/3"), 1e-10);
  EXPECT_NEAR(s.values[2], value_of("2/3"), 1e-10);
  EXPECT_NEAR(s.values[3], 0.0, 1e-12);
  EXPECT_NEAR(s.values[0], value_of("2/9"), 1e-9);
  Solution in3 = steady_state(m, {0, 0, 0, 1}, {});
  EXPECT_NEAR(in3.values[0], value_of("2/3"), 1e-9);
}

TEST(SteadyState, PeriodicAndTransientChain) {
  // 0 -> 1 -> 2 -> 3 <-> 4 (period 2).
  auto m = make_dtmc({{{1, 1}}, {{2, 1}}, {{3, 1}}, {{4, 1}}, {{3, 1}}});
  Solution s = steady_state(m, {0, 0, 0, 1, 0}, {});
  EXPECT_NEAR(s.values[0], 0.5, 1e-10);
  std::vector<double> pi = stationary_distribution(m, {3, 4}, {});
  EXPECT_NEAR(pi[0], 0.5, 1e-12);
}

TEST(SteadyState, Larger) {
  // Birth-death chain on 0..9 with p=1/3 up, 2/3 down: pi_i proportional to (1/2)^i.
  std::vector<test::Row> rows(10);
  for (uint32_t i = 0; i < 10; ++i) {
    uint32_t up = i == 9 ? 9 : i + 1, down = i == 0 ? 0 : i - 1;
    rows[i] = {{up, 1.0 / 3}, {down, 2.0 / 3}};
  }
  auto m = make_dtmc(rows);
  std::vector<uint32_t> all(10);
  for (uint32_t i = 0; i < 10; ++i) all[i] = i;
  std::vector<double> pi = stationary_distribution(m, all, {});
  double z = 0;
  for (int i = 0; i < 10; ++i) z += std::pow(0.5, i);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(pi[i], std::pow(0.5, i) / z, 1e-10);
}

TEST(SteadyState, MdpUnsupported) {
  auto m = test::make_mdp({{{{0, 1}}, {{0, 1}}}});
  EXPECT_THROW(steady_state(m, {1}, {}), Error);
}

}  // namespace
}  // namespace recur::solve
