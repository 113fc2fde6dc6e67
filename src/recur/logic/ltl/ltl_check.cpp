// LTL model checking by the automata-theoretic method (Vardi 1985; Courcoubetis and
// Yannakakis 1995; de Alfaro 1997; Baier and Katoen, "Principles of Model Checking",
// Sec. 10.3 and 10.6), as PRISM's LTLModelChecker does it:
//  - the formula becomes a deterministic automaton read along the path (the product state
//    of model state s is (s, delta(q0, L(s))), so the first letter is the initial state's);
//  - co-safe formulas use the DFA of good prefixes: reachability of accepting product states;
//    safety formulas the DFA of their negation;
//  - other formulas use Safra's Rabin automaton: on a DTMC a bottom SCC of the product is
//    accepting if for some pair i every state holds node i and some state marks it; on an
//    MDP the accepting end components are the maximal end components inside the states
//    holding node i that contain a state marking it, and Pmax is the maximal probability of
//    reaching them (Baier and Katoen, Thm. 10.127). Pmin(psi) = 1 - Pmax(!psi).
//  - co-safe reward formulas: the expected reward until the exact DFA (accepting = every
//    continuation accepted) accepts, with PRISM's strong X;
//  - E[psi]: an accepting cycle in the product with the Büchi automaton, reachable from the
//    state; A[psi] = !E[!psi].
#include "recur/logic/ltl/ltl_check.h"

#include <algorithm>
#include <unordered_map>

#include "recur/base/error.h"
#include "recur/logic/ltl/automaton.h"
#include "recur/solve/graph.h"
#include "recur/solve/reach.h"
#include "recur/solve/reward.h"
#include "recur/solve/scc.h"

namespace recur::logic::ltl {

namespace {

using solve::Direction;
using solve::Solution;

/// Largest product explored.
constexpr uint32_t kMaxProductStates = 20000000;

struct Product {
  model::Model model;
  std::vector<uint32_t> init;      // per model state: its product state
  std::vector<uint32_t> aut;       // per product state: automaton state
  std::vector<uint32_t> state_of;  // per product state: model state
  std::vector<uint32_t> row_of;    // per product row: model row
};

std::vector<Letter> letters_of(const model::Model& m, const Formula& f) {
  std::vector<Letter> l(m.num_states(), 0);
  for (uint32_t i = 0; i < f.atoms.size(); ++i)
    for (uint32_t s = f.atoms[i].first(); s < m.num_states(); s = f.atoms[i].next(s + 1))
      l[s] |= Letter{1} << i;
  return l;
}

template <class Step>
Product make_product(const model::Model& m, const std::vector<Letter>& letters, uint32_t q0, Step step) {
  Product p;
  model::ModelBuilder b(m.is_nondeterministic() ? model::ModelType::Mdp : model::ModelType::Dtmc);
  std::unordered_map<uint64_t, uint32_t> index;
  auto id = [&](uint32_t s, uint32_t q) {
    uint64_t k = (uint64_t{s} << 32) | q;
    auto [it, fresh] = index.emplace(k, static_cast<uint32_t>(p.aut.size()));
    if (fresh) {
      if (p.aut.size() >= kMaxProductStates)
        throw Error::unsupported("LTL product larger than " + std::to_string(kMaxProductStates) + " states");
      p.aut.push_back(q);
      p.state_of.push_back(s);
    }
    return it->second;
  };
  const model::SparseMatrix& mx = m.matrix;
  p.init.resize(m.num_states());
  for (uint32_t s = 0; s < m.num_states(); ++s) p.init[s] = id(s, step(q0, letters[s]));
  for (uint32_t i = 0; i < p.aut.size(); ++i) {
    uint32_t s = p.state_of[i], q = p.aut[i];
    b.begin_state();
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
      b.begin_choice(0);
      p.row_of.push_back(r);
      auto cols = mx.row_cols(r);
      auto vals = mx.row_vals(r);
      for (size_t e = 0; e < cols.size(); ++e) b.add(id(cols[e], step(q, letters[cols[e]])), vals[e]);
    }
  }
  std::vector<uint32_t> inits;
  for (uint32_t s : m.initial_states) inits.push_back(p.init[s]);
  p.model = b.finish(std::move(inits));
  return p;
}

Solution project(const Product& p, Solution s) {
  Solution out;
  out.values.resize(p.init.size());
  for (uint32_t i = 0; i < p.init.size(); ++i) out.values[i] = s.values[p.init[i]];
  for (auto [from, to] : {std::pair{&s.lower, &out.lower}, std::pair{&s.upper, &out.upper}})
    if (!from->empty())
      for (uint32_t i = 0; i < p.init.size(); ++i) to->push_back((*from)[p.init[i]]);
  out.stats = s.stats;
  return out;
}

Solution complement(Solution s) {
  for (double& v : s.values) v = 1.0 - v;
  std::swap(s.lower, s.upper);
  for (double& v : s.lower) v = 1.0 - v;
  for (double& v : s.upper) v = 1.0 - v;
  return s;
}

bool has_name(const std::vector<uint32_t>& names, uint32_t i) {
  return std::binary_search(names.begin(), names.end(), i);
}

// DTMC: bottom SCCs of the product meeting a Rabin pair.
Bitset accepting_bsccs(const Product& p, const Dra& dra) {
  uint32_t n = p.model.num_states();
  Bitset acc(n);
  for (const auto& scc : solve::bottom_sccs(p.model.matrix)) {
    std::vector<uint32_t> always = dra.names(p.aut[scc[0]]), marked;
    for (uint32_t s : scc) {
      std::vector<uint32_t> keep;
      const auto& nm = dra.names(p.aut[s]);
      std::set_intersection(always.begin(), always.end(), nm.begin(), nm.end(), std::back_inserter(keep));
      always = std::move(keep);
      const auto& mk = dra.marked(p.aut[s]);
      marked.insert(marked.end(), mk.begin(), mk.end());
    }
    bool good = false;
    for (uint32_t i : marked) good = good || has_name(always, i);
    if (good)
      for (uint32_t s : scc) acc.set(s);
  }
  return acc;
}

// MDP: for each pair, the maximal end components inside "node i present" that mark node i.
Bitset accepting_mecs(const Product& p, const Dra& dra) {
  uint32_t n = p.model.num_states();
  Bitset acc(n);
  std::vector<uint32_t> pairs;
  for (uint32_t s = 0; s < n; ++s) {
    const auto& mk = dra.marked(p.aut[s]);
    pairs.insert(pairs.end(), mk.begin(), mk.end());
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (uint32_t i : pairs) {
    Bitset within(n);
    for (uint32_t s = 0; s < n; ++s)
      if (has_name(dra.names(p.aut[s]), i)) within.set(s);
    solve::Components mecs = solve::maximal_end_components(p.model.matrix, within);
    std::vector<bool> good(mecs.count, false);
    for (uint32_t s = 0; s < n; ++s)
      if (mecs.of[s] != solve::kNoComponent && has_name(dra.marked(p.aut[s]), i)) good[mecs.of[s]] = true;
    for (uint32_t s = 0; s < n; ++s)
      if (mecs.of[s] != solve::kNoComponent && good[mecs.of[s]]) acc.set(s);
  }
  return acc;
}

Direction flip(Direction d) { return d == Direction::Min ? Direction::Max : Direction::Min; }

Solution probability(const model::Model& m, Formula& f, const std::vector<Letter>& letters,
                     uint32_t phi, Direction dir, const solve::SolveOptions& opts) {
  bool mdp = m.is_nondeterministic();
  if (!mdp) dir = Direction::Max;
  FormulaStore& st = f.store;
  if (st.cosafe(phi)) {
    Tableau t(st, phi);
    Dfa dfa(t, static_cast<uint32_t>(f.atoms.size()), false);
    Product p = make_product(m, letters, dfa.initial(), [&](uint32_t q, Letter l) { return dfa.step(q, l); });
    Bitset target(p.model.num_states());
    for (uint32_t s = 0; s < p.model.num_states(); ++s)
      if (dfa.accepting(p.aut[s])) target.set(s);
    return project(p, solve::until(p.model, Bitset(p.model.num_states(), true), target, dir, opts));
  }
  uint32_t neg = st.negate(phi);
  if (st.cosafe(neg)) return complement(probability(m, f, letters, neg, flip(dir), opts));
  if (mdp && dir == Direction::Min) return complement(probability(m, f, letters, neg, Direction::Max, opts));
  Tableau t(st, phi);
  Nba nba(t);
  Dra dra(nba);
  Product p = make_product(m, letters, dra.initial(), [&](uint32_t q, Letter l) { return dra.step(q, l); });
  Bitset acc = mdp ? accepting_mecs(p, dra) : accepting_bsccs(p, dra);
  return project(p, solve::until(p.model, Bitset(p.model.num_states(), true), acc, Direction::Max, opts));
}

bool has_next(const FormulaStore& st, uint32_t x) {
  const Node& n = st.node(x);
  switch (n.kind) {
    case Kind::Next: return true;
    case Kind::And: case Kind::Or: case Kind::Until: case Kind::Release:
      return has_next(st, n.a) || has_next(st, n.b);
    default: return false;
  }
}

Bitset exists(const model::Model& m, Formula& f, uint32_t phi) {
  std::vector<Letter> letters = letters_of(m, f);
  Tableau t(f.store, phi);
  Nba nba(t);
  std::unordered_map<uint64_t, uint32_t> index;
  std::vector<std::pair<uint32_t, uint32_t>> states;
  auto id = [&](uint32_t s, uint32_t q) {
    auto [it, fresh] = index.emplace((uint64_t{s} << 32) | q, static_cast<uint32_t>(states.size()));
    if (fresh) {
      if (states.size() >= kMaxProductStates) throw Error::unsupported("LTL product too large");
      states.push_back({s, q});
    }
    return it->second;
  };
  uint32_t n = m.num_states();
  std::vector<std::vector<uint32_t>> init(n);
  for (uint32_t s = 0; s < n; ++s)
    for (uint32_t q : nba.successors(nba.initial(), letters[s])) init[s].push_back(id(s, q));
  const model::SparseMatrix& mx = m.matrix;
  model::ModelBuilder b(model::ModelType::Mdp);
  std::vector<uint32_t> succ;
  for (uint32_t i = 0; i < states.size(); ++i) {
    auto [s, q] = states[i];
    succ.clear();
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
      for (uint32_t t2 : mx.row_cols(r))
        for (uint32_t q2 : nba.successors(q, letters[t2])) succ.push_back(id(t2, q2));
    std::sort(succ.begin(), succ.end());
    succ.erase(std::unique(succ.begin(), succ.end()), succ.end());
    b.begin_state();
    if (succ.empty()) continue;
    b.begin_choice(0);
    for (uint32_t x : succ) b.add(x, 1.0 / static_cast<double>(succ.size()));
  }
  model::Model g = b.finish({});
  uint32_t np = g.num_states();
  solve::Components scc = solve::strongly_connected(g.matrix, Bitset(np, true));
  std::vector<uint32_t> size(scc.count, 0);
  std::vector<bool> cyclic(scc.count, false), accepting(scc.count, false);
  for (uint32_t x = 0; x < np; ++x) {
    uint32_t c = scc.of[x];
    ++size[c];
    if (nba.accepting(states[x].second)) accepting[c] = true;
    for (uint32_t r = g.matrix.first_row(x); r < g.matrix.end_row(x); ++r)
      for (uint32_t y : g.matrix.row_cols(r))
        if (y == x) cyclic[c] = true;
  }
  Bitset target(np);
  for (uint32_t x = 0; x < np; ++x) {
    uint32_t c = scc.of[x];
    if (accepting[c] && (cyclic[c] || size[c] > 1)) target.set(x);
  }
  Bitset back = solve::backward_reachable(g, Bitset(np, true), target);
  Bitset out(n);
  for (uint32_t s = 0; s < n; ++s)
    for (uint32_t x : init[s])
      if (back.test(x)) out.set(s);
  return out;
}

}  // namespace

Solution ltl_probability(const model::Model& m, const lang::ast::ExprPtr& path, const AtomFn& atom,
                         Direction dir, const solve::SolveOptions& opts, const BoundFn& bound) {
  Formula f = convert(path, atom, bound);
  std::vector<Letter> letters = letters_of(m, f);
  solve::SolveOptions o = opts;
  o.produce_choices = false;
  return probability(m, f, letters, f.root, dir, o);
}

Solution cosafe_reward(const model::Model& m, const model::RewardStructure& rew,
                       const lang::ast::ExprPtr& path, const AtomFn& atom, Direction dir,
                       const solve::SolveOptions& opts, const BoundFn& bound) {
  if (!syntactically_cosafe(path))
    throw Error::input("error: R[ path ] needs a syntactically co-safe LTL formula (as in PRISM); "
                       "this one is not co-safe");
  Formula f = convert(path, atom, bound);
  uint32_t root = f.root;
  if (has_next(f.store, root)) {
    // PRISM's strong next: X f becomes X (f & step) for a fresh proposition true everywhere.
    f.atoms.push_back(Bitset(m.num_states(), true));
    root = f.store.strengthen_next(root, f.store.atom(static_cast<uint32_t>(f.atoms.size() - 1), true));
  }
  std::vector<Letter> letters = letters_of(m, f);
  Tableau t(f.store, root);
  Dfa dfa(t, static_cast<uint32_t>(f.atoms.size()), true);
  Product p = make_product(m, letters, dfa.initial(), [&](uint32_t q, Letter l) { return dfa.step(q, l); });
  uint32_t np = p.model.num_states();
  model::RewardStructure pr;
  pr.name = rew.name;
  if (rew.has_state()) {
    pr.state.resize(np);
    for (uint32_t x = 0; x < np; ++x) pr.state[x] = rew.state[p.state_of[x]];
  }
  if (rew.has_choice()) {
    pr.choice.resize(p.row_of.size());
    for (uint32_t r = 0; r < p.row_of.size(); ++r) pr.choice[r] = rew.choice[p.row_of[r]];
  }
  Bitset target(np);
  for (uint32_t x = 0; x < np; ++x)
    if (dfa.accepting(p.aut[x])) target.set(x);
  solve::SolveOptions o = opts;
  o.produce_choices = false;
  return project(p, solve::reach_reward(p.model, pr, target, dir, o));
}

Bitset ctl_star_exists(const model::Model& m, const lang::ast::ExprPtr& path, const AtomFn& atom,
                       const BoundFn& bound) {
  Formula f = convert(path, atom, bound);
  return exists(m, f, f.root);
}

Bitset ctl_star_forall(const model::Model& m, const lang::ast::ExprPtr& path, const AtomFn& atom,
                       const BoundFn& bound) {
  Formula f = convert(path, atom, bound);
  return ~exists(m, f, f.store.negate(f.root));
}

}  // namespace recur::logic::ltl
