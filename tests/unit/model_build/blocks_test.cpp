// The builder's append-only arrays: every element reads back through block boundaries, with
// the next block faulted in ahead on another thread or not, after moves, after the block
// mapped ahead is dropped and after clear().
#include "recur/model/build/blocks.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

namespace recur::model::build {
namespace {

template <class T>
void fill_and_check(bool ahead) {
  Blocks<T> a{T(7)};
  a.set_fault_ahead(ahead);
  const size_t n = 3 * Blocks<T>::kSize + 12345;  // four blocks, the last one part full
  for (size_t i = 1; i < n; ++i) a.push_back(static_cast<T>(i * 3));
  ASSERT_EQ(a.size(), n);
  EXPECT_EQ(a[0], T(7));
  for (size_t i = 1; i < n; ++i) ASSERT_EQ(a[i], static_cast<T>(i * 3)) << i;
  // Moved while the block after the last may still be faulting in; the new owner goes on.
  Blocks<T> b = std::move(a);
  EXPECT_EQ(a.size(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty, by contract
  b.drop_spare();           // growing on after it maps blocks as before
  for (size_t i = n; i < n + Blocks<T>::kSize; ++i) b.push_back(static_cast<T>(i * 3));
  for (size_t i = 1; i < n + Blocks<T>::kSize; ++i) ASSERT_EQ(b[i], static_cast<T>(i * 3)) << i;
  Blocks<T> c;
  c = std::move(b);
  c.clear();
  EXPECT_EQ(c.size(), 0u);
  c.push_back(T(1));
  EXPECT_EQ(c[0], T(1));
}

TEST(Blocks, ReadBackAcrossBlocks) { fill_and_check<uint32_t>(false); }
TEST(Blocks, ReadBackWithBlocksFaultedInAhead) {
  fill_and_check<uint32_t>(true);
  fill_and_check<uint64_t>(true);
  fill_and_check<double>(true);
}

}  // namespace
}  // namespace recur::model::build
