#pragma once
// Bit-packed states (each variable in ceil(log2(range)) bits, as Storm's VariableInformation)
// interned in an open-addressing hash table: a state costs its packed words plus one id.
#include <cstdint>
#include <span>
#include <vector>

namespace recur::model::build {

class StateEncoding {
 public:
  StateEncoding() = default;
  StateEncoding(const std::vector<int32_t>& low, const std::vector<int32_t>& high);
  uint32_t words() const { return words_; }
  uint32_t num_vars() const { return static_cast<uint32_t>(low_.size()); }
  void pack(std::span<const int32_t> vars, uint64_t* out) const;
  void unpack(const uint64_t* in, std::span<int32_t> vars) const;

 private:
  std::vector<int32_t> low_;
  std::vector<uint32_t> offset_, width_;
  uint32_t words_ = 1;
};

class StateStore {
 public:
  explicit StateStore(uint32_t words);
  /// Id of the packed state, inserting it if new; `inserted` tells which.
  uint32_t intern(const uint64_t* key, bool& inserted);
  uint32_t size() const { return count_; }
  const uint64_t* key(uint32_t id) const { return keys_.data() + size_t{id} * words_; }
  size_t memory_bytes() const { return keys_.capacity() * 8 + table_.capacity() * 4; }

 private:
  uint64_t hash(const uint64_t* key) const;
  void grow();
  uint32_t words_;
  uint32_t count_ = 0;
  std::vector<uint64_t> keys_;
  std::vector<uint32_t> table_;  // UINT32_MAX = empty
};

}  // namespace recur::model::build
