#include "recur/solve/pomdp/freudenthal.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

namespace recur::solve::pomdp {
namespace {

TEST(Freudenthal, GridPointIsItsOwnVertex) {
  SubSimplex s;
  FreudenthalScratch sc;
  std::vector<double> b{0.25, 0.5, 0.25};
  sub_simplex(b, 4, s, sc);
  ASSERT_EQ(s.num_vertices(), 1u);
  EXPECT_DOUBLE_EQ(s.lambda[0], 1.0);
  EXPECT_EQ(std::vector<uint32_t>(s.vertex(0).begin(), s.vertex(0).end()),
            (std::vector<uint32_t>{1, 2, 1}));
}

TEST(Freudenthal, ResolutionOneInterpolatesLinearly) {
  // At g = 1 the only grid points are the corners and the weights are the belief itself.
  SubSimplex s;
  FreudenthalScratch sc;
  std::vector<double> b{0.2, 0.3, 0.5};
  sub_simplex(b, 1, s, sc);
  ASSERT_EQ(s.num_vertices(), 3u);
  for (uint32_t v = 0; v < 3; ++v) {
    auto c = s.vertex(v);
    uint32_t corner = static_cast<uint32_t>(std::find(c.begin(), c.end(), 1u) - c.begin());
    EXPECT_NEAR(s.lambda[v], b[corner], 1e-12);
  }
}

TEST(Freudenthal, RandomBeliefsAreReconstructed) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  SubSimplex s;
  FreudenthalScratch sc;
  for (int trial = 0; trial < 500; ++trial) {
    uint32_t n = 1 + trial % 6, m = 1 + trial % 7;
    std::vector<double> b(n);
    for (auto& x : b) x = u(rng);
    double sum = std::accumulate(b.begin(), b.end(), 0.0);
    for (auto& x : b) x /= sum;
    sub_simplex(b, m, s, sc);
    std::vector<double> back(n, 0.0);
    double wsum = 0;
    for (uint32_t v = 0; v < s.num_vertices(); ++v) {
      auto c = s.vertex(v);
      EXPECT_EQ(std::accumulate(c.begin(), c.end(), 0u), m);
      for (uint32_t i = 0; i < n; ++i) back[i] += s.lambda[v] * c[i] / m;
      wsum += s.lambda[v];
    }
    EXPECT_NEAR(wsum, 1.0, 1e-5);
    for (uint32_t i = 0; i < n; ++i) EXPECT_NEAR(back[i], b[i], 1e-4) << "trial " << trial;
  }
}

TEST(Freudenthal, ZeroCoordinatesDoNotMatter) {
  SubSimplex a, b;
  FreudenthalScratch sc;
  sub_simplex(std::vector<double>{0.3, 0.0, 0.7}, 3, a, sc);
  sub_simplex(std::vector<double>{0.3, 0.7}, 3, b, sc);
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  for (uint32_t v = 0; v < a.num_vertices(); ++v) {
    EXPECT_EQ(a.lambda[v], b.lambda[v]);
    EXPECT_EQ(a.vertex(v)[0], b.vertex(v)[0]);
    EXPECT_EQ(a.vertex(v)[1], 0u);
    EXPECT_EQ(a.vertex(v)[2], b.vertex(v)[1]);
  }
}

TEST(Freudenthal, GridPointCounts) {
  EXPECT_EQ(num_grid_points(1, 10), 1u);
  EXPECT_EQ(num_grid_points(2, 10), 11u);
  EXPECT_EQ(num_grid_points(3, 2), 6u);
  EXPECT_EQ(num_grid_points(16, 1), 16u);
  EXPECT_EQ(num_grid_points(1000, 1000), UINT64_MAX);
}

}  // namespace
}  // namespace recur::solve::pomdp
