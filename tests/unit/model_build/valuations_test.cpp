// The model's packed valuations: values read back per variable and per state, in the builder's
// encoding or from hand-made rows, and selections keep the encoding.
#include "recur/model/valuations.h"

#include <gtest/gtest.h>

#include <vector>

namespace recur::model {
namespace {

TEST(Valuations, FromRowsReadsBackEveryValue) {
  // Negative, constant and wide variables; ranges come from the rows themselves.
  const std::vector<int32_t> rows{-3, 7, 0, 100000, 4, 7, 1, -100000, 0, 7, 0, 5};
  Valuations v = Valuations::from_rows(4, rows);
  ASSERT_EQ(v.num_states(), 3u);
  ASSERT_EQ(v.num_vars(), 4u);
  EXPECT_EQ(v.encoding().words(), 1u);
  for (uint32_t s = 0; s < 3; ++s)
    for (uint32_t k = 0; k < 4; ++k) EXPECT_EQ(v.value(s, k), rows[s * 4 + k]) << s << "," << k;
  EXPECT_EQ(v.rows(), rows);
  std::vector<int32_t> one(4);
  v.unpack(1, one);
  EXPECT_EQ(one, (std::vector<int32_t>{4, 7, 1, -100000}));
}

TEST(Valuations, PackedStatesKeepTheirEncodingAcrossWords) {
  // 32 + 32 + 1 bits: two words per state.
  StateEncoding enc({INT32_MIN, INT32_MIN, 0}, {INT32_MAX, INT32_MAX, 1});
  Valuations v(enc);
  v.reserve(2);
  std::vector<uint64_t> key(enc.words());
  const std::vector<int32_t> a{INT32_MAX, INT32_MIN, 1}, b{12345, -1, 0};
  enc.pack(a, key.data());
  v.push_packed(key.data());
  v.push_back(b);
  ASSERT_EQ(v.encoding().words(), 2u);
  for (uint32_t k = 0; k < 3; ++k) {
    EXPECT_EQ(v.value(0, k), a[k]);
    EXPECT_EQ(v.value(1, k), b[k]);
  }
  EXPECT_EQ(v.memory_bytes(), size_t{4} * sizeof(uint64_t));
  const std::vector<uint32_t> pick{1, 1, 0};
  Valuations s = v.select(pick);
  EXPECT_EQ(s.rows(), (std::vector<int32_t>{12345, -1, 0, 12345, -1, 0, INT32_MAX, INT32_MIN, 1}));
}

TEST(Valuations, NoVariables) {
  Valuations v = Valuations::from_rows(0, {});
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.num_vars(), 0u);
  EXPECT_TRUE(v.rows().empty());
}

}  // namespace
}  // namespace recur::model
