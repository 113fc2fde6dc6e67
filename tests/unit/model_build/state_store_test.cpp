// The builder's state storage: bit packing round trips and preserves lexicographic order,
// the open-addressing table keeps every state through growth and collisions (one-word and
// multi-word keys), and sorted_ids gives the valuations' lexicographic order.
#include "recur/model/build/state_store.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace recur::model::build {
namespace {

// Values within [lo, hi], and within `spread` of lo when given (so that states repeat).
std::vector<int32_t> random_state(std::mt19937& rng, const std::vector<int32_t>& lo,
                                  const std::vector<int32_t>& hi, int32_t spread = 0) {
  std::vector<int32_t> v(lo.size());
  for (size_t i = 0; i < lo.size(); ++i) {
    int32_t top = spread > 0 && hi[i] - lo[i] > spread ? lo[i] + spread : hi[i];
    v[i] = std::uniform_int_distribution<int32_t>(lo[i], top)(rng);
  }
  return v;
}

TEST(StateEncoding, RoundTripsAndNeverStraddlesWords) {
  // 3 + 0 + 31 + 32 + 1 + 20 bits: the 32-bit variable cannot share word 0 with the 31 bits.
  std::vector<int32_t> lo{-3, 5, 0, INT32_MIN, 0, -100000};
  std::vector<int32_t> hi{4, 5, INT32_MAX, -1, 1, 900000};
  StateEncoding enc(lo, hi);
  EXPECT_EQ(enc.words(), 2u);
  std::mt19937 rng(1);
  std::vector<uint64_t> key(enc.words());
  std::vector<int32_t> back(lo.size());
  for (int k = 0; k < 2000; ++k) {
    auto v = random_state(rng, lo, hi);
    if (k == 0) v = lo;
    if (k == 1) v = hi;
    enc.pack(v, key.data());
    enc.unpack(key.data(), back);
    ASSERT_EQ(back, v);
  }
}

TEST(StateEncoding, PackedOrderIsLexicographicOrder) {
  std::vector<int32_t> lo{0, -2, 0, 0, 0}, hi{2, 2, 1000, 1, 70000};
  StateEncoding enc(lo, hi);
  std::mt19937 rng(2);
  std::vector<uint64_t> a(enc.words()), b(enc.words());
  for (int k = 0; k < 5000; ++k) {
    auto u = random_state(rng, lo, hi), v = random_state(rng, lo, hi);
    if (k % 3 == 0) v = u, v[4] = std::min(v[4] + 1, hi[4]);
    enc.pack(u, a.data());
    enc.pack(v, b.data());
    ASSERT_EQ(std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end()),
              std::lexicographical_compare(u.begin(), u.end(), v.begin(), v.end()));
  }
}

void store_roundtrip(const std::vector<int32_t>& lo, const std::vector<int32_t>& hi,
                     uint32_t expect_words) {
  StateEncoding enc(lo, hi);
  ASSERT_EQ(enc.words(), expect_words);
  StateStore store(enc.words());
  std::mt19937 rng(3);
  std::vector<std::vector<int32_t>> states;  // by id
  std::vector<uint64_t> key(enc.words());
  // Far past the first table size (1024 slots): several growths, many collisions.
  for (int k = 0; k < 30000; ++k) {
    auto v = random_state(rng, lo, hi, 25);
    enc.pack(v, key.data());
    bool inserted = false;
    uint32_t id = store.intern(key.data(), inserted);
    if (inserted) {
      ASSERT_EQ(id, states.size());
      states.push_back(v);
    } else {
      ASSERT_LT(id, states.size());
      ASSERT_EQ(states[id], v);
    }
    ASSERT_EQ(store.find(key.data()), id);
  }
  ASSERT_EQ(store.size(), states.size());
  ASSERT_GT(states.size(), 1000u);
  ASSERT_LT(states.size(), 30000u);  // the ranges are small enough for repeats
  std::vector<int32_t> back(lo.size());
  for (uint32_t id = 0; id < store.size(); ++id) {
    enc.unpack(store.key(id), back);
    ASSERT_EQ(back, states[id]);
  }
  auto order = store.sorted_ids(enc);
  ASSERT_EQ(order.size(), states.size());
  for (size_t i = 1; i < order.size(); ++i) ASSERT_LT(states[order[i - 1]], states[order[i]]);
  if (expect_words == 1) {
    // The same order with the keys carried along: the sorted keys are the states' in order.
    std::vector<uint64_t> sorted;
    EXPECT_EQ(store.sorted_ids_and_keys(enc, 2, sorted), order);
    ASSERT_EQ(sorted.size(), order.size());
    for (size_t i = 0; i < order.size(); ++i) ASSERT_EQ(sorted[i], store.key(order[i])[0]);
  }
  // An absent key.
  std::vector<int32_t> absent = lo;
  while (std::find(states.begin(), states.end(), absent) != states.end()) ++absent.back();
  if (absent.back() <= hi.back()) {
    enc.pack(absent, key.data());
    EXPECT_EQ(store.find(key.data()), UINT32_MAX);
  }
}

TEST(StateStore, OneWordKeysThroughGrowth) { store_roundtrip({0, 0, 0, -5}, {15, 15, 15, 20}, 1); }

TEST(StateStore, MultiWordKeysThroughGrowth) {
  store_roundtrip({0, 0, 0, 0, 0}, {(1 << 30), 3, (1 << 30), 3, 40}, 2);
}

// Past 8 MiB of table the growths fault the new table in on another thread (base/prefault.h):
// every key must still be found under its id.
TEST(StateStore, KeysKeptWhenGrowthFaultsInAhead) {
  for (uint32_t words : {1u, 2u}) {
    StateStore store(words);
    store.set_fault_ahead(true);
    const uint32_t n = 1500000;  // one-word table: 2^21 slots of 12 bytes; two words: 4 bytes
    std::vector<uint64_t> key(words, 0);
    bool inserted = false;
    for (uint32_t i = 0; i < n; ++i) {
      key[0] = uint64_t{i} * 0x10001;
      ASSERT_EQ(store.intern(key.data(), inserted), i);
      ASSERT_TRUE(inserted);
    }
    for (uint32_t i = 0; i < n; i += 7) {
      key[0] = uint64_t{i} * 0x10001;
      ASSERT_EQ(store.find(key.data()), i);
      ASSERT_EQ(store.key(i)[0], key[0]);
    }
    EXPECT_GT(store.memory_bytes(), size_t{8} << 20);
  }
}

// From 2^18 states the one-word sort runs in two parts (threads): equal digits of the two parts
// must stay in id order, and the keys must move with their ids.
TEST(StateStore, OneWordSortWithKeysInTwoParts) {
  const StateEncoding enc({0, 0}, {1023, 1023});
  StateStore store(1);
  std::vector<int32_t> v(2);
  std::vector<uint64_t> key(1);
  std::mt19937 rng(7);
  bool inserted = false;
  while (store.size() < 400000) {
    v = {static_cast<int32_t>(rng() % 1024), static_cast<int32_t>(rng() % 1024)};
    enc.pack(v, key.data());
    store.intern(key.data(), inserted);
  }
  std::vector<uint64_t> sorted;
  const auto order = store.sorted_ids_and_keys(enc, 2, sorted);
  EXPECT_EQ(order, store.sorted_ids(enc, 1));
  ASSERT_EQ(sorted.size(), store.size());
  std::vector<int32_t> a(2), b(2);
  for (size_t i = 0; i < order.size(); ++i) {
    ASSERT_EQ(sorted[i], store.key(order[i])[0]);
    if (i == 0) continue;
    enc.unpack(&sorted[i - 1], a);
    enc.unpack(&sorted[i], b);
    ASSERT_LT(a, b);
  }
}

}  // namespace
}  // namespace recur::model::build
