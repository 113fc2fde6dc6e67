#pragma once
// The variables' values of every state of a model, bit-packed in the builder's layout
// (StateEncoding): rabin N=5's 27M states of 23 variables take 219 MB, not 2.5 GB as one
// int32 per variable would.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "recur/model/state_encoding.h"

namespace recur::model {

class Valuations {
 public:
  Valuations() = default;
  explicit Valuations(StateEncoding enc) : enc_(std::move(enc)) {}
  /// From values given row by row (`num_vars` per state), each variable packed in the range
  /// its values span: for models made by hand (tests, transformations).
  static Valuations from_rows(uint32_t num_vars, std::span<const int32_t> rows);
  /// From packed words already in this encoding (`enc.words()` per state, state by state):
  /// the builder's sorted keys, taken over without a copy.
  static Valuations from_packed(StateEncoding enc, std::vector<uint64_t> words);

  uint32_t num_states() const { return count_; }
  uint32_t num_vars() const { return enc_.num_vars(); }
  bool empty() const { return count_ == 0; }
  const StateEncoding& encoding() const { return enc_; }

  int32_t value(uint32_t state, uint32_t var) const { return enc_.read(packed(state), var); }
  /// All variables of `state` into `out` (num_vars() values).
  void unpack(uint32_t state, std::span<int32_t> out) const {
    if (num_vars() > 0) enc_.unpack(packed(state), out);
  }
  /// All states' values, row by row (for tests and small models).
  std::vector<int32_t> rows() const;
  /// The packed words of `state` (encoding().words() of them).
  const uint64_t* packed(uint32_t state) const {
    return words_.data() + static_cast<size_t>(state) * enc_.words();
  }

  void reserve(uint32_t states);
  /// Appends a state given in this encoding's packed form.
  void push_packed(const uint64_t* key);
  /// Appends a state given by its values (within the encoding's ranges).
  void push_back(std::span<const int32_t> values);
  /// The states `states`, in that order, in the same encoding.
  Valuations select(std::span<const uint32_t> states) const;
  size_t memory_bytes() const { return words_.capacity() * sizeof(uint64_t); }

 private:
  StateEncoding enc_;
  std::vector<uint64_t> words_;
  uint32_t count_ = 0;
};

}  // namespace recur::model
