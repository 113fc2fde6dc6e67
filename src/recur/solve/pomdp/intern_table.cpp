#include "recur/solve/pomdp/intern_table.h"

#include <algorithm>
#include <cstdint>

namespace recur::solve::pomdp {

uint64_t InternTable::hash(std::span<const uint32_t> key) {
  uint64_t h = 0x9E3779B97F4A7C15ull ^ key.size();
  for (uint32_t w : key) {
    h ^= w;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
  }
  h ^= h >> 32;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return h;
}

uint32_t InternTable::probe(std::span<const uint32_t> key, uint64_t h) const {
  // Returns the slot holding `key`, or the empty slot where it would go.
  size_t mask = slots_.size() - 1;
  size_t i = static_cast<size_t>(h) & mask;
  uint32_t h32 = static_cast<uint32_t>(h);
  while (true) {
    uint32_t s = slots_[i];
    if (s == 0) return static_cast<uint32_t>(i);
    uint32_t id = s - 1;
    if (hashes_[id] == h32) {
      auto k = this->key(id);
      if (k.size() == key.size() && std::equal(k.begin(), k.end(), key.begin()))
        return static_cast<uint32_t>(i);
    }
    i = (i + 1) & mask;
  }
}

void InternTable::grow() {
  size_t n = slots_.empty() ? 1024 : slots_.size() * 2;
  slots_.assign(n, 0);
  size_t mask = n - 1;
  for (uint32_t id = 0; id < size(); ++id) {
    size_t i = static_cast<size_t>(hash(key(id))) & mask;
    while (slots_[i] != 0) i = (i + 1) & mask;
    slots_[i] = id + 1;
  }
}

std::pair<uint32_t, bool> InternTable::intern(std::span<const uint32_t> key) {
  if ((size_t{size()} + 1) * 2 > slots_.size()) grow();
  uint64_t h = hash(key);
  uint32_t slot = probe(key, h);
  if (slots_[slot] != 0) return {slots_[slot] - 1, false};
  uint32_t id = size();
  words_.insert(words_.end(), key.begin(), key.end());
  start_.push_back(words_.size());
  hashes_.push_back(static_cast<uint32_t>(h));
  slots_[slot] = id + 1;
  return {id, true};
}

uint32_t InternTable::find(std::span<const uint32_t> key) const {
  if (slots_.empty()) return UINT32_MAX;
  uint32_t slot = probe(key, hash(key));
  return slots_[slot] == 0 ? UINT32_MAX : slots_[slot] - 1;
}

size_t InternTable::memory_bytes() const {
  return words_.capacity() * 4 + start_.capacity() * 8 + hashes_.capacity() * 4 +
         slots_.capacity() * 4;
}

}  // namespace recur::solve::pomdp
