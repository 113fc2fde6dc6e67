#pragma once
// Interning of short word sequences (grid points, beliefs) into dense ids, in one flat
// open-addressing hash table over a shared arena: no per-key allocation, no std::map.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace recur::solve::pomdp {

class InternTable {
 public:
  /// The id of `key`, adding it if new; second is true if it was added. Ids are 0, 1, ...
  std::pair<uint32_t, bool> intern(std::span<const uint32_t> key);
  /// The id of `key`, or UINT32_MAX if absent.
  uint32_t find(std::span<const uint32_t> key) const;
  std::span<const uint32_t> key(uint32_t id) const {
    return {words_.data() + start_[id], words_.data() + start_[id + 1]};
  }
  uint32_t size() const { return static_cast<uint32_t>(start_.size() - 1); }
  /// Bytes held by the table.
  size_t memory_bytes() const;

 private:
  static uint64_t hash(std::span<const uint32_t> key);
  uint32_t probe(std::span<const uint32_t> key, uint64_t h) const;
  void grow();

  std::vector<uint32_t> words_;
  std::vector<uint64_t> start_{0};
  std::vector<uint32_t> hashes_;  // low 32 bits of each key's hash, per id
  std::vector<uint32_t> slots_;   // id + 1, or 0 for an empty slot
};

}  // namespace recur::solve::pomdp
