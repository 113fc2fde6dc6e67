#include "recur/model/state_encoding.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace recur::model {

StateEncoding::StateEncoding(const std::vector<int32_t>& low, const std::vector<int32_t>& high)
    : low_(low) {
  uint32_t bit = 0;  // bits used so far, counted from the top of word 0
  for (size_t i = 0; i < low.size(); ++i) {
    uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(high[i]) - low[i]);
    uint32_t w = span == 0 ? 0 : static_cast<uint32_t>(64 - std::countl_zero(span));
    // A variable never straddles two words: simpler and faster to pack.
    if (w && bit % 64 + w > 64) bit = (bit / 64 + 1) * 64;
    word_.push_back(bit / 64);
    shift_.push_back(w ? 64 - bit % 64 - w : 0);
    width_.push_back(w);
    mask_.push_back(w == 64 ? ~uint64_t{0} : (uint64_t{1} << w) - 1);
    bit += w;
  }
  words_ = std::max<uint32_t>(1, (bit + 63) / 64);
  used_.assign(words_, 0);
  for (size_t i = 0; i < low.size(); ++i)
    if (width_[i]) used_[word_[i]] = std::max(used_[word_[i]], 64 - shift_[i]);
}

void StateEncoding::pack(std::span<const int32_t> vars, uint64_t* out) const {
  std::memset(out, 0, static_cast<size_t>(words_) * 8);
  for (size_t i = 0; i < low_.size(); ++i) {
    if (!width_[i]) continue;
    uint64_t v = static_cast<uint64_t>(static_cast<int64_t>(vars[i]) - low_[i]);
    out[word_[i]] |= v << shift_[i];
  }
}

void StateEncoding::unpack(const uint64_t* in, std::span<int32_t> vars) const {
  for (uint32_t i = 0; i < low_.size(); ++i) vars[i] = read(in, i);
}

}  // namespace recur::model
