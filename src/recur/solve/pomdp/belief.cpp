#include "recur/solve/pomdp/belief.h"

#include <algorithm>
#include <numeric>

namespace recur::solve::pomdp {

ObservationLayout::ObservationLayout(const model::Model& m, std::span<const uint32_t> unobs) {
  uint32_t n = m.num_states();
  uint32_t nobs = m.num_observations;
  start_.assign(nobs + 1, 0);
  for (uint32_t s = 0; s < n; ++s) ++start_[m.observation[s] + 1];
  for (uint32_t o = 0; o < nobs; ++o) start_[o + 1] += start_[o];
  states_.assign(n, 0);
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (uint32_t s = 0; s < n; ++s) states_[fill[m.observation[s]]++] = s;
  local_.assign(n, 0);
  for (uint32_t o = 0; o < nobs; ++o) {
    auto first = states_.begin() + start_[o], last = states_.begin() + start_[o + 1];
    if (!unobs.empty())
      std::stable_sort(first, last, [&](uint32_t a, uint32_t b) { return unobs[a] < unobs[b]; });
    for (uint32_t i = start_[o]; i < start_[o + 1]; ++i) local_[states_[i]] = i - start_[o];
  }
}

BeliefUpdater::BeliefUpdater(const model::Model& m, const ObservationLayout& layout)
    : m_(m), layout_(layout), mass_(m.num_states(), 0.0), mark_(m.num_states(), 0), obs_slot_(m.num_observations, 0) {}

void BeliefUpdater::update(uint32_t obs, std::span<const BeliefEntry> b, uint32_t choice,
                           std::vector<Successor>& out, std::vector<BeliefEntry>& entries) {
  out.clear();
  const auto& mx = m_.matrix;
  for (const BeliefEntry& e : b) {
    if (!(e.prob >= 1.0e-6)) continue;
    uint32_t s = layout_.state(obs, e.local);
    uint32_t row = mx.first_row(s) + choice;
    auto cols = mx.row_cols(row);
    auto vals = mx.row_vals(row);
    for (size_t k = 0; k < cols.size(); ++k) {
      uint32_t t = cols[k];
      if (!mark_[t]) {
        mark_[t] = 1;
        touched_.push_back(t);
      }
      mass_[t] += e.prob * vals[k];
    }
  }
  // Group touched states by observation.
  for (uint32_t t : touched_) {
    uint32_t o = m_.observation[t];
    if (obs_slot_[o] == 0) {
      obs_ids_.push_back(o);
      obs_slot_[o] = static_cast<uint32_t>(obs_ids_.size());
      if (obs_states_.size() < obs_ids_.size()) obs_states_.emplace_back();
    }
    uint32_t k = obs_slot_[o] - 1;
    obs_states_[k].push_back(t);
  }
  for (size_t k = 0; k < obs_ids_.size(); ++k) {
    auto& sts = obs_states_[k];
    // PRISM sums in state order.
    std::sort(sts.begin(), sts.end());
    double seen = 0, total = 0;
    for (uint32_t t : sts) {
      double p = mass_[t];
      if (p > 1e-6) seen += p;
      total += p;
    }
    if (seen > 0) {
      uint32_t begin = static_cast<uint32_t>(entries.size());
      for (uint32_t t : sts)
        if (mass_[t] != 0.0) entries.push_back({layout_.local(t), mass_[t] / total});
      std::sort(entries.begin() + begin, entries.end(),
                [](const BeliefEntry& x, const BeliefEntry& y) { return x.local < y.local; });
      out.push_back({obs_ids_[k], seen, begin, static_cast<uint32_t>(entries.size())});
    }
    obs_slot_[obs_ids_[k]] = 0;
    sts.clear();
  }
  obs_ids_.clear();
  for (uint32_t t : touched_) {
    mass_[t] = 0.0;
    mark_[t] = 0;
  }
  touched_.clear();
}

void normalise(std::vector<BeliefEntry>& b) {
  double sum = 0;
  for (const auto& e : b) sum += e.prob;
  for (auto& e : b) e.prob /= sum;
}

}  // namespace recur::solve::pomdp
