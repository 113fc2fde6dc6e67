#pragma once
// Bit-packed valuations: each variable in ceil(log2(range)) bits, as Storm's
// VariableInformation. The builder interns states in this form and the model keeps them so
// (model::Valuations): a state of rabin N=5's 23 variables is one 64-bit word, not 92 bytes.
//
// The packing preserves order: the first variable sits in the highest bits of the first word,
// so comparing two packed states word by word as unsigned numbers compares their valuations
// lexicographically (PRISM's state order), and sorting the states needs no unpacking.
#include <cstdint>
#include <span>
#include <vector>

namespace recur::model {

class StateEncoding {
 public:
  StateEncoding() = default;
  StateEncoding(const std::vector<int32_t>& low, const std::vector<int32_t>& high);
  uint32_t words() const { return words_; }
  uint32_t num_vars() const { return static_cast<uint32_t>(low_.size()); }
  /// Bits used in word w (the others are always zero).
  uint32_t bits_in_word(uint32_t w) const { return used_[w]; }
  /// Values must lie within [low, high] of their variable.
  void pack(std::span<const int32_t> vars, uint64_t* out) const;
  void unpack(const uint64_t* in, std::span<int32_t> vars) const;
  /// The value of variable `var` in the packed state `in`.
  int32_t read(const uint64_t* in, uint32_t var) const {
    const uint64_t v = (in[word_[var]] >> shift_[var]) & mask_[var];
    return static_cast<int32_t>(static_cast<int64_t>(v) + low_[var]);
  }
  /// Where variable `var` holding `value` sits in a packed state: word `word` with the bits
  /// under `mask` replaced by `bits`. Successors are made from their source's packed words by
  /// such writes, without unpacking and repacking.
  struct Write {
    uint32_t word;
    uint64_t mask, bits;
    void apply(uint64_t* key) const { key[word] = (key[word] & ~mask) | bits; }
  };
  Write write(uint32_t var, int32_t value) const {
    const uint32_t w = width_[var];
    const uint64_t ones = mask_[var];
    const uint64_t v = static_cast<uint64_t>(static_cast<int64_t>(value) - low_[var]);
    if (w == 0) return {0, 0, 0};  // a constant variable is not stored
    return {word_[var], ones << shift_[var], (v & ones) << shift_[var]};
  }

 private:
  std::vector<int32_t> low_;
  std::vector<uint32_t> word_, shift_, width_;
  std::vector<uint64_t> mask_;  // per variable: width_ ones (none for a constant)
  std::vector<uint32_t> used_;  // per word: bits used, counted from the top
  uint32_t words_ = 1;
};

}  // namespace recur::model
