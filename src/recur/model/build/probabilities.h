#pragma once
// The probabilities of the transitions under construction. Models have few distinct
// probabilities (rabin N=4: 6 over 3.6M transitions), so while there are at most
// kMaxDistinct of them an entry is a 4-byte index into a table of the distinct values (their
// exact bits) instead of an 8-byte double; past that the column turns into plain doubles.
// This halves the largest array the builder holds while exploring and while it copies the
// rows into the final model.
#include <cstdint>
#include <cstring>
#include <vector>

#include "recur/model/build/blocks.h"

namespace recur::model::build {

class ProbabilityColumn {
 public:
  static constexpr uint32_t kMaxDistinct = 1u << 16;
  /// `compact` = false stores plain doubles from the start.
  explicit ProbabilityColumn(bool compact = true) : raw_mode_(!compact) {}
  /// See Blocks::set_fault_ahead.
  void set_fault_ahead(bool on) {
    ids_.set_fault_ahead(on);
    raw_.set_fault_ahead(on);
  }
  void drop_spare() {
    ids_.drop_spare();
    raw_.drop_spare();
  }
  void push_back(double p) {
    if (raw_mode_) {
      raw_.push_back(p);
      return;
    }
    const uint32_t id = id_of(p);
    if (raw_mode_)
      raw_.push_back(p);  // id_of just switched to plain doubles
    else
      ids_.push_back(id);
  }
  /// Appends o's entries and clears o (while both are compact, as indices: o's distinct
  /// values are looked up once each).
  void append_from(ProbabilityColumn& o) {
    if (!raw_mode_ && o.compact()) {
      std::vector<uint32_t> map(o.distinct_.size());
      for (size_t i = 0; i < map.size() && !raw_mode_; ++i) map[i] = id_of(o.distinct_[i]);
      if (!raw_mode_) {
        ids_.append_from(o.ids_, [&](uint32_t x) { return map[x]; });
        o.clear();
        return;
      }
    }
    if (raw_mode_ && !o.compact()) {
      raw_.append_from(o.raw_, [](double x) { return x; });
    } else {
      for (size_t k = 0; k < o.size(); ++k) push_back(o[k]);
    }
    o.clear();
  }
  double operator[](size_t k) const { return raw_mode_ ? raw_[k] : distinct_[ids_[k]]; }
  void prefetch(size_t k) const {
    if (raw_mode_)
      raw_.prefetch(k);
    else
      ids_.prefetch(k);
  }
  void set(size_t k, double p) {
    if (raw_mode_) {
      raw_[k] = p;
      return;
    }
    const uint32_t id = id_of(p);
    if (raw_mode_)
      raw_[k] = p;
    else
      ids_[k] = id;
  }
  size_t size() const { return raw_mode_ ? raw_.size() : ids_.size(); }
  bool compact() const { return !raw_mode_; }
  uint32_t num_distinct() const { return static_cast<uint32_t>(distinct_.size()); }
  void clear() {
    ids_.clear();
    raw_.clear();
    distinct_ = {};
    slots_ = {};
  }

 private:
  static uint64_t bits_of(double p) {
    uint64_t b = 0;
    std::memcpy(&b, &p, sizeof b);
    return b;
  }
  static size_t hash(uint64_t b) { return static_cast<size_t>((b * 0x9E3779B97F4A7C15ull) >> 40); }
  // Index of p in distinct_, added if new; past kMaxDistinct switches to raw mode instead.
  uint32_t id_of(double p) {
    const uint64_t b = bits_of(p);
    // Consecutive entries often share their probability (a state's uniform choices).
    if (last_id_ < distinct_.size() && bits_of(distinct_[last_id_]) == b) return last_id_;
    if (!slots_.empty()) {
      const size_t mask = slots_.size() - 1;
      for (size_t pos = hash(b) & mask;; pos = (pos + 1) & mask) {
        const uint32_t slot = slots_[pos];
        if (slot == 0) break;
        if (bits_of(distinct_[slot - 1]) == b) return last_id_ = slot - 1;
      }
    }
    if (distinct_.size() == kMaxDistinct) {
      to_raw();
      return 0;
    }
    distinct_.push_back(p);
    if (distinct_.size() * 2 > slots_.size()) {
      rehash(slots_.empty() ? 64 : slots_.size() * 2);
    } else {
      const size_t mask = slots_.size() - 1;
      size_t pos = hash(b) & mask;
      while (slots_[pos] != 0) pos = (pos + 1) & mask;
      slots_[pos] = static_cast<uint32_t>(distinct_.size());
    }
    return last_id_ = static_cast<uint32_t>(distinct_.size() - 1);
  }
  void rehash(size_t n) {
    slots_.assign(n, 0);
    for (size_t i = 0; i < distinct_.size(); ++i) {
      size_t pos = hash(bits_of(distinct_[i])) & (n - 1);
      while (slots_[pos] != 0) pos = (pos + 1) & (n - 1);
      slots_[pos] = static_cast<uint32_t>(i + 1);
    }
  }
  void to_raw() {
    for (size_t k = 0; k < ids_.size(); ++k) raw_.push_back(distinct_[ids_[k]]);
    ids_.clear();
    distinct_ = {};
    slots_ = {};
    raw_mode_ = true;
  }

  bool raw_mode_;
  Blocks<uint32_t> ids_;           // compact mode: index into distinct_ per entry
  Blocks<double> raw_;             // raw mode: the probability per entry
  std::vector<double> distinct_;   // compact mode: the distinct values met so far
  std::vector<uint32_t> slots_;    // open addressing over distinct_: index + 1, 0 = empty
  uint32_t last_id_ = UINT32_MAX;  // the id id_of returned last
};

}  // namespace recur::model::build
