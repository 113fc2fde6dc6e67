// The builder's probability column: exact values back in both modes, and the switch from
// indices into the distinct values to plain doubles when there are too many of them.
#include "recur/model/build/probabilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace recur::model::build {
namespace {

TEST(ProbabilityColumn, FewDistinctValuesStayCompact) {
  ProbabilityColumn col;
  const std::vector<double> ps{0.5, 0.25, 0.5, 1.0 / 3, 0.25, 1.0 / 3, 0.015625};
  for (int rep = 0; rep < 1000; ++rep)
    for (double p : ps) col.push_back(p);
  EXPECT_TRUE(col.compact());
  EXPECT_EQ(col.num_distinct(), 4u);
  ASSERT_EQ(col.size(), 7000u);
  for (size_t k = 0; k < col.size(); ++k) ASSERT_EQ(col[k], ps[k % ps.size()]) << k;
  col.set(3, 0.75);
  EXPECT_EQ(col[3], 0.75);
  EXPECT_EQ(col[10], 1.0 / 3);
}

TEST(ProbabilityColumn, ManyDistinctValuesTurnIntoDoubles) {
  ProbabilityColumn col;
  const uint32_t n = ProbabilityColumn::kMaxDistinct + 100;
  auto value = [](uint32_t k) { return std::ldexp(1.0 + k % (n - 50), -20); };
  for (uint32_t k = 0; k < n; ++k) col.push_back(value(k));
  EXPECT_FALSE(col.compact());
  ASSERT_EQ(col.size(), n);
  for (uint32_t k = 0; k < n; ++k) ASSERT_EQ(col[k], value(k)) << k;
  // The values met before the switch kept their bits.
  EXPECT_EQ(col[0], std::ldexp(1.0, -20));
}

TEST(ProbabilityColumn, SetCanTurnItIntoDoubles) {
  ProbabilityColumn col;
  for (uint32_t k = 0; k < ProbabilityColumn::kMaxDistinct; ++k) col.push_back(k * 1e-6);
  EXPECT_TRUE(col.compact());
  col.set(7, 0.5);  // one value too many
  EXPECT_FALSE(col.compact());
  EXPECT_EQ(col[7], 0.5);
  EXPECT_EQ(col[8], 8e-6);
}

TEST(ProbabilityColumn, PlainFromTheStart) {
  ProbabilityColumn col(false);
  col.push_back(0.5);
  col.push_back(0.5);
  EXPECT_FALSE(col.compact());
  EXPECT_EQ(col[1], 0.5);
}

}  // namespace
}  // namespace recur::model::build
