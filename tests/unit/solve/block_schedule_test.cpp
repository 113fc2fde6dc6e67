// The level order of block_solve and its parallel loop; a model with many independent blocks
// of one level (solved on several threads where the machine has the cores) against values
// known in closed form.
#include "recur/solve/block_schedule.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "recur/solve/reach.h"
#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

using test::make_dtmc;

// Members per component, as block_solve lays them out.
void layout(const Components& c, std::vector<uint32_t>& start, std::vector<uint32_t>& members) {
  start.assign(c.count + 1, 0);
  for (uint32_t k : c.of)
    if (k != kNoComponent) ++start[k + 1];
  for (uint32_t k = 0; k < c.count; ++k) start[k + 1] += start[k];
  members.assign(start.back(), 0);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t s = 0; s < c.of.size(); ++s)
    if (c.of[s] != kNoComponent) members[fill[c.of[s]]++] = s;
}

TEST(BlockSchedule, LevelsFollowTheSccGraph) {
  // SCCs {0,1} -> {2} -> {3,4}, {5} -> {3,4}, and {6} alone; state 7 (absorbing) is left out.
  auto m = make_dtmc({{{1, 0.5}, {2, 0.5}},
                      {{0, 1}},
                      {{3, 1}},
                      {{4, 0.5}, {7, 0.5}},
                      {{3, 1}},
                      {{3, 1}},
                      {{6, 0.5}, {7, 0.5}},
                      {{7, 1}}});
  Bitset states(8, true);
  states.reset(7);
  Components c = strongly_connected(m.matrix, states);
  std::vector<uint32_t> start, members;
  layout(c, start, members);
  auto levels = component_levels(m.matrix, c, start, members, nullptr);
  ASSERT_EQ(levels.size(), 3u);
  auto level_of = [&](uint32_t s) {
    for (uint32_t l = 0; l < levels.size(); ++l)
      for (uint32_t k : levels[l])
        if (k == c.of[s]) return l;
    return 99u;
  };
  EXPECT_EQ(level_of(3), 0u);
  EXPECT_EQ(level_of(4), 0u);
  EXPECT_EQ(level_of(6), 0u);
  EXPECT_EQ(level_of(2), 1u);
  EXPECT_EQ(level_of(5), 1u);
  EXPECT_EQ(level_of(0), 2u);
  EXPECT_EQ(level_of(1), 2u);
}

TEST(BlockSchedule, RunParallelRunsEveryTaskOnceAndRethrows) {
  for (uint32_t workers : {1u, 2u, 4u}) {
    std::vector<std::atomic<int>> runs(1000);
    run_parallel(1000, workers, [&](uint32_t i, uint32_t w) {
      EXPECT_LT(w, workers);
      ++runs[i];
    });
    for (auto& r : runs) EXPECT_EQ(r.load(), 1);
  }
  run_parallel(0, 2, [](uint32_t, uint32_t) { FAIL() << "no task to run"; });
  EXPECT_THROW(run_parallel(100, 2,
                            [](uint32_t i, uint32_t) {
                              if (i == 37) throw std::runtime_error("task 37");
                            }),
               std::runtime_error);
}

// 120 fair gambler's-ruin walks of 199 interior states each (23,880 states: one level above
// the parallel threshold), all entered from state 0 at their middle: P(win from i) = i / 200.
TEST(BlockSchedule, IndependentBlocksSolvedTogetherAreCertified) {
  constexpr uint32_t kWalks = 120, kN = 200;
  const uint32_t lose = 1, win = 2;
  auto interior = [&](uint32_t w, uint32_t i) { return 3 + w * (kN - 1) + (i - 1); };
  std::vector<test::Row> rows(3 + kWalks * (kN - 1));
  for (uint32_t w = 0; w < kWalks; ++w) {
    rows[0].push_back({interior(w, kN / 2), 1.0 / kWalks});
    for (uint32_t i = 1; i < kN; ++i) {
      uint32_t down = i == 1 ? lose : interior(w, i - 1);
      uint32_t up = i == kN - 1 ? win : interior(w, i + 1);
      rows[interior(w, i)] = {{down, 0.5}, {up, 0.5}};
    }
  }
  rows[lose] = {{lose, 1}};
  rows[win] = {{win, 1}};
  auto m = make_dtmc(rows);
  const auto n = static_cast<uint32_t>(rows.size());
  Bitset goal(n);
  goal.set(win);
  SolveOptions opts;
  Solution sol = until(m, Bitset(n, true), goal, Direction::Max, opts);
  ASSERT_EQ(sol.lower.size(), n);
  for (uint32_t w = 0; w < kWalks; ++w)
    for (uint32_t i = 1; i < kN; ++i) {
      uint32_t s = interior(w, i);
      double exact = static_cast<double>(i) / kN;
      EXPECT_LE(sol.lower[s], exact) << "walk " << w << " state " << i;
      EXPECT_GE(sol.upper[s], exact) << "walk " << w << " state " << i;
      EXPECT_NEAR(sol.values[s], exact, 1e-6 * exact);
    }
  EXPECT_LE(sol.lower[0], 0.5);
  EXPECT_GE(sol.upper[0], 0.5);
}

}  // namespace
}  // namespace recur::solve
