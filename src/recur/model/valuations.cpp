#include "recur/model/valuations.h"

#include <algorithm>

#include "recur/base/error.h"
#include "recur/base/huge_pages.h"

namespace recur::model {

Valuations Valuations::from_rows(uint32_t num_vars, std::span<const int32_t> rows) {
  RECUR_REQUIRE(num_vars == 0 ? rows.empty() : rows.size() % num_vars == 0,
                "valuation rows of uneven length");
  std::vector<int32_t> low(num_vars, 0), high(num_vars, 0);
  for (size_t k = 0; k < rows.size(); ++k) {
    const size_t var = k % num_vars;
    low[var] = k < num_vars ? rows[k] : std::min(low[var], rows[k]);
    high[var] = k < num_vars ? rows[k] : std::max(high[var], rows[k]);
  }
  Valuations v{StateEncoding(low, high)};
  if (num_vars == 0) return v;
  v.reserve(static_cast<uint32_t>(rows.size() / num_vars));
  for (size_t at = 0; at < rows.size(); at += num_vars) v.push_back(rows.subspan(at, num_vars));
  return v;
}

Valuations Valuations::from_packed(StateEncoding enc, std::vector<uint64_t> words) {
  Valuations v{std::move(enc)};
  const size_t per = v.enc_.words();
  RECUR_REQUIRE(per > 0 && words.size() % per == 0, "packed valuations of uneven length");
  v.count_ = static_cast<uint32_t>(words.size() / per);
  v.words_ = std::move(words);
  return v;
}

std::vector<int32_t> Valuations::rows() const {
  std::vector<int32_t> out(size_t{count_} * num_vars());
  for (uint32_t s = 0; s < count_; ++s)
    unpack(s, std::span<int32_t>(out).subspan(size_t{s} * num_vars(), num_vars()));
  return out;
}

void Valuations::reserve(uint32_t states) { reserve_huge(words_, size_t{states} * enc_.words()); }

void Valuations::push_packed(const uint64_t* key) {
  words_.insert(words_.end(), key, key + enc_.words());
  ++count_;
}

void Valuations::push_back(std::span<const int32_t> values) {
  const size_t at = words_.size();
  words_.resize(at + enc_.words());
  enc_.pack(values, words_.data() + at);
  ++count_;
}

Valuations Valuations::select(std::span<const uint32_t> states) const {
  Valuations out{enc_};
  out.reserve(static_cast<uint32_t>(states.size()));
  for (uint32_t s : states) out.push_packed(packed(s));
  return out;
}

}  // namespace recur::model
