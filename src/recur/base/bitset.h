#pragma once
// A dynamic bitset over state (or choice) ids, with set-bit iteration.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace recur {

class Bitset {
 public:
  Bitset() = default;
  explicit Bitset(uint32_t size, bool value = false);

  uint32_t size() const { return size_; }
  bool test(uint32_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  bool operator[](uint32_t i) const { return test(i); }
  void set(uint32_t i, bool v = true) {
    if (v)
      words_[i >> 6] |= (uint64_t{1} << (i & 63));
    else
      words_[i >> 6] &= ~(uint64_t{1} << (i & 63));
  }
  void reset(uint32_t i) { set(i, false); }
  uint32_t count() const;
  bool none() const { return count() == 0; }
  bool any() const { return !none(); }
  bool all() const { return count() == size_; }
  /// Index of the first set bit at or after `from`, or size() if none.
  uint32_t next(uint32_t from) const;
  uint32_t first() const { return next(0); }

  Bitset operator~() const;
  Bitset& operator&=(const Bitset& o);
  Bitset& operator|=(const Bitset& o);
  Bitset& operator-=(const Bitset& o);  // set difference
  friend Bitset operator&(Bitset a, const Bitset& b) { return a &= b; }
  friend Bitset operator|(Bitset a, const Bitset& b) { return a |= b; }
  friend Bitset operator-(Bitset a, const Bitset& b) { return a -= b; }
  bool operator==(const Bitset& o) const { return size_ == o.size_ && words_ == o.words_; }
  bool subset_of(const Bitset& o) const;

  /// The set bits in increasing order.
  std::vector<uint32_t> indices() const;

 private:
  void clear_tail();
  uint32_t size_ = 0;
  std::vector<uint64_t> words_;
};

}  // namespace recur
