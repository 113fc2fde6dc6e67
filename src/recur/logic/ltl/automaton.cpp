// Automata for LTL, built lazily letter by letter.
//
// Tableau: the declarative expansion of Gerth, Peled, Vardi and Wolper ("Simple on-the-fly
// automatic verification of linear temporal logic", 1995) in its transition-based form (as
// in Couvreur 1999): a set of NNF obligations is split into covers using
// a U b = b | (a & X(a U b)) and a R b = b & (a | X(a R b)); a cover postponing a U b does
// not carry that until's mark, and a run is accepting iff it carries every mark infinitely
// often. Degeneralisation with a counter gives a state-based Büchi automaton.
//
// Safra's construction ("On the complexity of omega-automata", FOCS 1988), in the form of
// Klein's ltl2dstar thesis: a Safra tree step unmarks all nodes, gives every node with
// accepting states a new youngest child holding them, applies the powerset step to every
// label, removes states already held by an older sibling, deletes empty nodes, and collapses
// (and marks) every node whose children's labels cover its own. Rabin pair i accepts when
// node i is marked infinitely often and absent finitely often.
//
// The co-safe DFA is the subset construction over obligation sets: a word is accepted once
// some run has discharged all obligations. For rewards the DFA is completed over all letters
// and its accepting states are those that cannot avoid acceptance (every continuation is
// accepted), which is the automaton PRISM's LTL2WDBA.cosafeltl2dfa builds.
#include "recur/logic/ltl/automaton.h"

#include <algorithm>
#include <functional>

#include "recur/base/error.h"

namespace recur::logic::ltl {

namespace {

std::string key_of(const std::vector<uint32_t>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(uint32_t));
}

void check_size(size_t n) {
  if (n > kMaxAutomatonStates)
    throw Error::unsupported("LTL automaton larger than " + std::to_string(kMaxAutomatonStates) +
                             " states");
}

std::vector<uint32_t> set_union(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  std::vector<uint32_t> r;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r));
  return r;
}

std::vector<uint32_t> set_minus(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  std::vector<uint32_t> r;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r));
  return r;
}

}  // namespace

// ---- Tableau ----------------------------------------------------------------------------

Tableau::Tableau(const FormulaStore& store, uint32_t root) : store_(store) {
  untils_ = store.untils(root);
  if (untils_.size() > 64) throw Error::unsupported("LTL formulas with more than 64 until operators");
  for (uint32_t i = 0; i < untils_.size(); ++i) until_index_[untils_[i]] = i;
  initial_ = intern(root == store.tt() ? std::vector<uint32_t>{} : std::vector<uint32_t>{root});
}

uint32_t Tableau::intern(std::vector<uint32_t> set) {
  std::sort(set.begin(), set.end());
  set.erase(std::unique(set.begin(), set.end()), set.end());
  std::string k = key_of(set);
  auto it = set_index_.find(k);
  if (it != set_index_.end()) return it->second;
  uint32_t id = static_cast<uint32_t>(sets_.size());
  check_size(id);
  sets_.push_back(std::move(set));
  covers_.emplace_back();
  expanded_.push_back(false);
  set_index_.emplace(std::move(k), id);
  return id;
}

const std::vector<Tableau::Cover>& Tableau::covers(uint32_t set) {
  if (!expanded_[set]) {
    std::vector<Cover> out;
    Cover c;
    c.marks = untils_.size() == 64 ? ~uint64_t{0} : (uint64_t{1} << untils_.size()) - 1;
    expand(sets_[set], {}, c, {}, out);
    covers_[set] = std::move(out);
    expanded_[set] = true;
  }
  return covers_[set];
}

void Tableau::expand(std::vector<uint32_t> todo, std::vector<uint32_t> done, Cover c,
                     std::vector<uint32_t> next, std::vector<Cover>& out) {
  while (!todo.empty()) {
    uint32_t f = todo.back();
    todo.pop_back();
    if (std::find(done.begin(), done.end(), f) != done.end()) continue;
    done.push_back(f);
    const Node& n = store_.node(f);
    switch (n.kind) {
      case Kind::True:
        break;
      case Kind::False:
        return;
      case Kind::Atom:
        c.pos |= Letter{1} << n.atom;
        if (c.pos & c.neg) return;
        break;
      case Kind::NotAtom:
        c.neg |= Letter{1} << n.atom;
        if (c.pos & c.neg) return;
        break;
      case Kind::And:
        todo.push_back(n.a);
        todo.push_back(n.b);
        break;
      case Kind::Or: {
        std::vector<uint32_t> other = todo;
        other.push_back(n.b);
        expand(std::move(other), done, c, next, out);
        todo.push_back(n.a);
        break;
      }
      case Kind::Next:
        next.push_back(n.a);
        break;
      case Kind::Until: {  // b now, or a now and the until again next (postponed)
        std::vector<uint32_t> other = todo;
        other.push_back(n.b);
        expand(std::move(other), done, c, next, out);
        todo.push_back(n.a);
        next.push_back(f);
        c.marks &= ~(uint64_t{1} << until_index_.at(f));
        break;
      }
      case Kind::Release: {  // a and b now, or b now and the release again next
        std::vector<uint32_t> other = todo;
        other.push_back(n.a);
        other.push_back(n.b);
        expand(std::move(other), done, c, next, out);
        todo.push_back(n.b);
        next.push_back(f);
        break;
      }
    }
  }
  next.erase(std::remove(next.begin(), next.end(), store_.tt()), next.end());
  c.next = intern(std::move(next));
  for (const Cover& o : out)
    if (o.pos == c.pos && o.neg == c.neg && o.next == c.next && o.marks == c.marks) return;
  out.push_back(c);
}

// ---- Nba --------------------------------------------------------------------------------

Nba::Nba(Tableau& t) : tableau_(t) { intern(t.initial(), 0); }

uint32_t Nba::intern(uint32_t set, uint32_t counter) {
  uint64_t k = (uint64_t{set} << 8) | counter;
  auto it = index_.find(k);
  if (it != index_.end()) return it->second;
  uint32_t id = static_cast<uint32_t>(states_.size());
  check_size(id);
  states_.push_back({set, counter});
  index_.emplace(k, id);
  return id;
}

const std::vector<uint32_t>& Nba::successors(uint32_t q, Letter l) {
  uint64_t k = (uint64_t{q} << 32) | l;
  auto it = succ_.find(k);
  if (it != succ_.end()) return it->second;
  auto [set, j] = states_[q];
  uint32_t n = tableau_.num_untils();
  uint32_t j0 = j == n ? 0 : j;
  std::vector<uint32_t> out;
  // Copy: interning below may add sets and reallocate the cover table.
  std::vector<Tableau::Cover> covers = tableau_.covers(set);
  for (const auto& c : covers) {
    if (!Tableau::matches(c, l)) continue;
    uint32_t jj = j0;
    while (jj < n && ((c.marks >> jj) & 1)) ++jj;
    out.push_back(intern(c.next, jj));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return succ_.emplace(k, std::move(out)).first->second;
}

// ---- Dra (Safra) ------------------------------------------------------------------------

Dra::Dra(Nba& nba) : nba_(nba) {
  Tree t(1);
  t[0].name = 1;
  t[0].label = {nba.initial()};
  intern(t);
}

uint32_t Dra::intern(const Tree& t) {
  std::vector<uint32_t> key;
  for (const Node& n : t) {
    key.push_back(n.name);
    key.push_back(n.marked);
    key.push_back(static_cast<uint32_t>(n.children.size()));
    key.push_back(static_cast<uint32_t>(n.label.size()));
    key.insert(key.end(), n.label.begin(), n.label.end());
  }
  std::string k = key_of(key);
  auto it = index_.find(k);
  if (it != index_.end()) return it->second;
  uint32_t id = static_cast<uint32_t>(trees_.size());
  check_size(id);
  trees_.push_back(t);
  std::vector<uint32_t> names, marked;
  for (const Node& n : t) {
    names.push_back(n.name);
    if (n.marked) marked.push_back(n.name);
  }
  std::sort(names.begin(), names.end());
  std::sort(marked.begin(), marked.end());
  names_.push_back(std::move(names));
  marked_.push_back(std::move(marked));
  index_.emplace(std::move(k), id);
  return id;
}

uint32_t Dra::step(uint32_t q, Letter l) {
  uint64_t k = (uint64_t{q} << 32) | l;
  auto it = step_.find(k);
  if (it != step_.end()) return it->second;
  Tree t = trees_[q];
  if (t.empty()) return step_[k] = q;
  // 1-2. Unmark; every node holding accepting states gets a new youngest child with them.
  std::vector<uint32_t> used;
  for (Node& n : t) {
    n.marked = false;
    used.push_back(n.name);
  }
  size_t original = t.size();
  for (size_t v = 0; v < original; ++v) {
    std::vector<uint32_t> acc;
    for (uint32_t s : t[v].label)
      if (nba_.accepting(s)) acc.push_back(s);
    if (acc.empty()) continue;
    uint32_t name = 1;
    while (std::find(used.begin(), used.end(), name) != used.end()) ++name;
    used.push_back(name);
    Node c;
    c.name = name;
    c.label = std::move(acc);
    t[v].children.push_back(static_cast<uint32_t>(t.size()));
    t.push_back(std::move(c));
  }
  // 3. Powerset step on every label.
  for (Node& n : t) {
    std::vector<uint32_t> next;
    for (uint32_t s : n.label) {
      const auto& succ = nba_.successors(s, l);
      next.insert(next.end(), succ.begin(), succ.end());
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    n.label = std::move(next);
  }
  // 4. Horizontal merge: a state stays only in the oldest branch holding it.
  std::function<void(uint32_t, const std::vector<uint32_t>&)> hmerge =
      [&](uint32_t v, const std::vector<uint32_t>& forbidden) {
        if (!forbidden.empty()) t[v].label = set_minus(t[v].label, forbidden);
        std::vector<uint32_t> local = forbidden;
        for (uint32_t c : t[v].children) {
          hmerge(c, local);
          local = set_union(local, t[c].label);
        }
      };
  hmerge(0, {});
  // 5-6. Drop empty nodes; collapse and mark nodes covered by their children; renumber the
  // nodes in preorder (children oldest first), which makes the tree canonical.
  Tree out;
  std::function<void(uint32_t)> build = [&](uint32_t v) {
    if (t[v].label.empty()) return;
    uint32_t idx = static_cast<uint32_t>(out.size());
    Node n;
    n.name = t[v].name;
    n.label = t[v].label;
    out.push_back(std::move(n));
    std::vector<uint32_t> covered;
    bool any = false;
    for (uint32_t c : t[v].children)
      if (!t[c].label.empty()) {
        covered = set_union(covered, t[c].label);
        any = true;
      }
    if (any && covered == t[v].label) {
      out[idx].marked = true;
      return;
    }
    for (uint32_t c : t[v].children) {
      if (t[c].label.empty()) continue;
      out[idx].children.push_back(static_cast<uint32_t>(out.size()));
      build(c);
    }
  };
  build(0);
  uint32_t r = intern(out);
  step_[k] = r;
  return r;
}

// ---- Dfa --------------------------------------------------------------------------------

Dfa::Dfa(Tableau& t, uint32_t num_atoms, bool exact) : tableau_(t), exact_(exact) {
  sets_.push_back({});  // state 0: the merged accepting state
  accept_ = 0;
  initial_ = intern({t.initial()});
  if (!exact) return;
  if (num_atoms > 16) throw Error::unsupported("co-safe LTL reward formulas with more than 16 atoms");
  uint64_t letters = uint64_t{1} << num_atoms;
  // Build the complete automaton, breadth first.
  for (uint32_t d = 0; d < sets_.size(); ++d) {
    if (uint64_t{sets_.size()} * letters > 4000000)
      throw Error::unsupported("co-safe LTL automaton too large");
    for (uint64_t l = 0; l < letters; ++l) raw_step(d, static_cast<Letter>(l));
  }
  // States that can avoid acceptance forever (E G !accept, a greatest fixpoint).
  uint32_t n = size();
  std::vector<bool> avoid(n, true);
  avoid[accept_] = false;
  for (bool changed = true; changed;) {
    changed = false;
    for (uint32_t d = 0; d < n; ++d) {
      if (!avoid[d]) continue;
      bool stay = false;
      for (uint64_t l = 0; l < letters && !stay; ++l)
        stay = avoid[step_.at((uint64_t{d} << 32) | l)];
      if (!stay) {
        avoid[d] = false;
        changed = true;
      }
    }
  }
  redirect_.resize(n);
  for (uint32_t d = 0; d < n; ++d) redirect_[d] = avoid[d] ? d : accept_;
  initial_ = redirect_[initial_];
}

uint32_t Dfa::intern(std::vector<uint32_t> sets) {
  std::sort(sets.begin(), sets.end());
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  for (uint32_t s : sets)
    if (tableau_.is_empty(s)) return accept_;
  std::string k = key_of(sets);
  auto it = index_.find(k);
  if (it != index_.end()) return it->second;
  uint32_t id = static_cast<uint32_t>(sets_.size());
  check_size(id);
  sets_.push_back(std::move(sets));
  index_.emplace(std::move(k), id);
  return id;
}

uint32_t Dfa::raw_step(uint32_t d, Letter l) {
  uint64_t k = (uint64_t{d} << 32) | l;
  auto it = step_.find(k);
  if (it != step_.end()) return it->second;
  uint32_t r = accept_;
  if (d != accept_) {
    std::vector<uint32_t> next;
    std::vector<uint32_t> sets = sets_[d];
    for (uint32_t s : sets) {
      std::vector<Tableau::Cover> covers = tableau_.covers(s);
      for (const auto& c : covers)
        if (Tableau::matches(c, l)) next.push_back(c.next);
    }
    r = intern(std::move(next));
  }
  step_[k] = r;
  return r;
}

uint32_t Dfa::step(uint32_t d, Letter l) {
  uint32_t r = raw_step(d, l);
  return exact_ ? redirect_[r] : r;
}

}  // namespace recur::logic::ltl
