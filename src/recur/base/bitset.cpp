#include "recur/base/bitset.h"

#include <bit>

namespace recur {

Bitset::Bitset(uint32_t size, bool value)
    : size_(size), words_((size + 63) / 64, value ? ~uint64_t{0} : 0) {
  clear_tail();
}

void Bitset::clear_tail() {
  if (size_ % 64 != 0 && !words_.empty()) words_.back() &= (uint64_t{1} << (size_ % 64)) - 1;
}

uint32_t Bitset::count() const {
  uint32_t n = 0;
  for (uint64_t w : words_) n += static_cast<uint32_t>(std::popcount(w));
  return n;
}

uint32_t Bitset::next(uint32_t from) const {
  if (from >= size_) return size_;
  size_t wi = from >> 6;
  uint64_t w = words_[wi] & (~uint64_t{0} << (from & 63));
  while (true) {
    if (w != 0) return static_cast<uint32_t>(wi * 64 + std::countr_zero(w));
    if (++wi >= words_.size()) return size_;
    w = words_[wi];
  }
}

Bitset Bitset::operator~() const {
  Bitset r = *this;
  for (auto& w : r.words_) w = ~w;
  r.clear_tail();
  return r;
}
Bitset& Bitset::operator&=(const Bitset& o) {
  for (size_t i = 0; i < words_.size(); ++i) words_[i] &= o.words_[i];
  return *this;
}
Bitset& Bitset::operator|=(const Bitset& o) {
  for (size_t i = 0; i < words_.size(); ++i) words_[i] |= o.words_[i];
  return *this;
}
Bitset& Bitset::operator-=(const Bitset& o) {
  for (size_t i = 0; i < words_.size(); ++i) words_[i] &= ~o.words_[i];
  return *this;
}
bool Bitset::subset_of(const Bitset& o) const {
  for (size_t i = 0; i < words_.size(); ++i)
    if (words_[i] & ~o.words_[i]) return false;
  return true;
}
std::vector<uint32_t> Bitset::indices() const {
  std::vector<uint32_t> out;
  for (uint32_t i = first(); i < size_; i = next(i + 1)) out.push_back(i);
  return out;
}

}  // namespace recur
