#include "pomdp_test_models.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>

namespace recur::test {

model::Model make_pomdp(const std::vector<StateSpec>& states, uint32_t init) {
  model::ModelBuilder b(model::ModelType::Pomdp);
  std::vector<std::string> names{""};
  auto action = [&](const std::string& a) {
    auto it = std::find(names.begin(), names.end(), a);
    if (it != names.end()) return static_cast<uint32_t>(it - names.begin());
    names.push_back(a);
    return static_cast<uint32_t>(names.size() - 1);
  };
  uint32_t nobs = 0;
  for (const auto& s : states) {
    b.begin_state();
    for (const auto& [a, dist] : s.choices) {
      b.begin_choice(action(a));
      for (auto [t, p] : dist) b.add(t, p);
    }
    nobs = std::max(nobs, s.obs + 1);
  }
  model::Model m = b.finish({init});
  m.action_names = names;
  for (const auto& s : states) m.observation.push_back(s.obs);
  m.num_observations = nobs;
  return m;
}

Bitset states_of(uint32_t n, const std::vector<uint32_t>& states) {
  Bitset b(n);
  for (uint32_t s : states) b.set(s);
  return b;
}

namespace {

// A state of reduced.prism: x, c, d1..d4, t (PRISM's variable order).
using RState = std::array<int, 7>;
constexpr int kT = 24, kMaxCharge = 6, kChargeRate = 2, kDischargeRate = 1, kChgThres = 6;
constexpr double kALot = 10000000, kABit = 316;
constexpr double kPr[4] = {0.1, 0.1, 0.1, 0.1};

struct RChoice {
  std::string action;
  std::vector<std::pair<RState, double>> trans;
};

std::vector<RChoice> reduced_choices(const RState& s) {
  const int x = s[0], c = s[1], t = s[6];
  const bool error_or_final = c == 0 || !(t < kT);
  std::vector<RChoice> out;
  auto add = [](RChoice& ch, const RState& st, double p) {
    for (auto& [u, q] : ch.trans)
      if (u == st) {
        q += p;
        return;
      }
    ch.trans.push_back({st, p});
  };
  for (int k = 0; k <= 4; ++k) {
    bool guard = k == 0 ? (x == 0 || x == 1) : k == 1 ? true : (x == 1 || x == k);
    if (!guard || error_or_final) continue;
    RChoice ch{"at" + std::to_string(k), {}};
    RState base = s;
    base[0] = k;
    base[1] = k == 0 ? std::min(c + kChargeRate, kMaxCharge) : std::max(c - kDischargeRate, 0);
    base[6] = std::min(t + 1, kT);
    if (k == 0) {
      add(ch, base, 1 - (kPr[0] + kPr[1] + kPr[2] + kPr[3]));
      for (int j = 0; j < 4; ++j) {
        RState n = base;
        n[2 + j] = 1;
        add(ch, n, kPr[j]);
      }
    } else {
      double sum = 0;
      bool first = true;
      for (int j = 0; j < 4; ++j)
        if (j != k - 1) {
          sum = first ? kPr[j] : sum + kPr[j];
          first = false;
        }
      RState n0 = base;
      n0[2 + k - 1] = 0;
      add(ch, n0, 1 - sum);
      for (int j = 0; j < 4; ++j)
        if (j != k - 1) {
          RState n = n0;
          n[2 + j] = 1;
          add(ch, n, kPr[j]);
        }
    }
    out.push_back(std::move(ch));
  }
  if (error_or_final) {
    RState n = s;
    n[6] = std::min(t + 1, kT);
    out.push_back({"fin", {{n, 1.0}}});
  }
  return out;
}

double reduced_reward(const RState& s) {
  const int x = s[0], c = s[1], t = s[6];
  double r = 0;
  if (c == 0) r += kALot;
  if (t == kT && (x != 0 || c < kChgThres)) r += kALot;
  for (int j = 0; j < 4; ++j)
    if (s[2 + j]) r += kABit;
  if (t < kT) r += kMaxCharge - c;
  if (x == 1 && t >= 8 && t < 10) r += kALot;
  if (x == 2 && t >= 12 && t < 14) r += kALot;
  if (x == 3 && t >= 10 && t < 12) r += kALot;
  if (x == 4 && t >= 15 && t < 16) r += kALot;
  return r;
}

}  // namespace

model::Model generate_pomdp(const std::vector<int>& init,
                            const std::function<std::vector<GenChoice>(const std::vector<int>&)>& choices,
                            const std::vector<bool>& observable, std::vector<uint32_t>& unobservation,
                            std::vector<std::vector<int>>& states) {
  using V = std::vector<int>;
  std::vector<V> found{init};
  std::map<V, uint32_t> index{{init, 0}};
  std::vector<std::vector<GenChoice>> chs;
  for (size_t i = 0; i < found.size(); ++i) {
    auto ch = choices(found[i]);
    for (auto& c : ch) {  // merge duplicate successors, keeping first-appearance order
      std::vector<std::pair<V, double>> merged;
      for (auto& [st, p] : c.trans) {
        // A named copy: capturing a structured binding in a lambda is C++20 that clang 14 lacks.
        const V& target = st;
        auto it = std::find_if(merged.begin(), merged.end(),
                               [&](auto& e) { return e.first == target; });
        if (it != merged.end())
          it->second += p;
        else
          merged.push_back({st, p});
      }
      c.trans = merged;
      for (const auto& [st, p] : c.trans)
        if (index.emplace(st, static_cast<uint32_t>(found.size())).second) found.push_back(st);
    }
    if (ch.empty()) ch.push_back({"", {{found[i], 1.0}}});
    chs.push_back(std::move(ch));
  }
  const uint32_t n = static_cast<uint32_t>(found.size());
  std::map<V, uint32_t> obs_index, unobs_index;
  std::vector<uint32_t> obs_of(n), unobs_of(n);
  for (uint32_t i = 0; i < n; ++i) {
    V o, u;
    for (size_t v = 0; v < found[i].size(); ++v) (observable[v] ? o : u).push_back(found[i][v]);
    obs_of[i] = obs_index.emplace(o, static_cast<uint32_t>(obs_index.size())).first->second;
    unobs_of[i] = unobs_index.emplace(u, static_cast<uint32_t>(unobs_index.size())).first->second;
  }
  std::vector<uint32_t> order(n);
  for (uint32_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return found[a] < found[b]; });
  std::vector<uint32_t> pos(n);
  for (uint32_t k = 0; k < n; ++k) pos[order[k]] = k;
  std::vector<StateSpec> specs(n);
  states.assign(n, {});
  unobservation.assign(n, 0);
  for (uint32_t k = 0; k < n; ++k) {
    uint32_t i = order[k];
    specs[k].obs = obs_of[i];
    states[k] = found[i];
    unobservation[k] = unobs_of[i];
    for (const auto& c : chs[i]) {
      std::vector<std::pair<uint32_t, double>> dist;
      for (const auto& [st, p] : c.trans) dist.push_back({pos[index.at(st)], p});
      std::sort(dist.begin(), dist.end());
      specs[k].choices.push_back({c.action, dist});
    }
  }
  return make_pomdp(specs, pos[0]);
}

model::Model make_reduced_case_study(std::vector<uint32_t>& unobservation) {
  auto gen = [](const std::vector<int>& v) {
    RState s;
    std::copy(v.begin(), v.end(), s.begin());
    std::vector<GenChoice> out;
    for (const auto& c : reduced_choices(s)) {
      GenChoice g{c.action, {}};
      for (const auto& [st, p] : c.trans) g.trans.push_back({std::vector<int>(st.begin(), st.end()), p});
      out.push_back(std::move(g));
    }
    return out;
  };
  std::vector<std::vector<int>> states;
  model::Model m = generate_pomdp({0, 6, 0, 0, 0, 0, 0}, gen,
                                  {true, true, false, false, false, false, true}, unobservation,
                                  states);
  const uint32_t n = m.num_states();
  m.rewards.push_back({"combined", {}, {}});
  Bitset target(n);
  for (uint32_t k = 0; k < n; ++k) {
    RState s;
    std::copy(states[k].begin(), states[k].end(), s.begin());
    m.rewards[0].state.push_back(reduced_reward(s));
    if (s[6] == kT) target.set(k);
  }
  m.labels["target"] = target;
  return m;
}

}  // namespace recur::test
