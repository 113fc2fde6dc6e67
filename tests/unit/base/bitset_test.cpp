#include "recur/base/bitset.h"

#include <gtest/gtest.h>

namespace recur {

TEST(Bitset, SetCountIterate) {
  Bitset b(130);
  b.set(0);
  b.set(64);
  b.set(129);
  EXPECT_EQ(b.count(), 3u);
  EXPECT_EQ(b.indices(), (std::vector<uint32_t>{0, 64, 129}));
  EXPECT_EQ(b.next(1), 64u);
  EXPECT_EQ(b.next(130), 130u);
  Bitset c = ~b;
  EXPECT_EQ(c.count(), 127u);
  EXPECT_TRUE((b & c).none());
  EXPECT_TRUE((b | c).all());
  EXPECT_TRUE(b.subset_of(b | c));
  EXPECT_FALSE((b | c).subset_of(b));
}

TEST(Bitset, EmptyAndFull) {
  Bitset e(0);
  EXPECT_TRUE(e.none());
  EXPECT_EQ(e.first(), 0u);
  Bitset f(64, true);
  EXPECT_EQ(f.count(), 64u);
  EXPECT_EQ((~f).count(), 0u);
}

}  // namespace recur
