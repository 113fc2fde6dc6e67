#pragma once
// Automata for LTL formulas, all explored on demand: a tableau (obligation sets and their
// one-step covers), the Büchi automaton it defines, Safra's deterministic Rabin automaton,
// and the deterministic finite automaton of a co-safe formula.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "recur/logic/ltl/formula.h"

namespace recur::logic::ltl {

/// A letter: bit i set when atom i holds.
using Letter = uint32_t;

/// Upper limit on automaton states; Error{Unsupported} beyond it.
inline constexpr uint32_t kMaxAutomatonStates = 200000;

/// The LTL tableau: states are sets of obligations (formula ids that must hold from now
/// on); a cover of a set is one way to satisfy it for one step: literals required now,
/// obligations for the next step, and the set of untils not postponed (acceptance marks).
class Tableau {
 public:
  struct Cover {
    Letter pos = 0, neg = 0;
    uint32_t next = 0;   ///< obligation set id
    uint64_t marks = 0;  ///< bit j: until j (of untils()) is fulfilled or absent
  };
  Tableau(const FormulaStore& store, uint32_t root);
  /// The set {root}.
  uint32_t initial() const { return initial_; }
  /// The covers of obligation set `set` (computed once).
  const std::vector<Cover>& covers(uint32_t set);
  /// True for the empty obligation set (every continuation is accepted).
  bool is_empty(uint32_t set) const { return sets_[set].empty(); }
  uint32_t num_untils() const { return static_cast<uint32_t>(untils_.size()); }
  uint32_t num_sets() const { return static_cast<uint32_t>(sets_.size()); }
  static bool matches(const Cover& c, Letter l) { return (c.pos & ~l) == 0 && (c.neg & l) == 0; }

 private:
  uint32_t intern(std::vector<uint32_t> set);
  void expand(std::vector<uint32_t> todo, std::vector<uint32_t> done, Cover c,
              std::vector<uint32_t> next, std::vector<Cover>& out);
  const FormulaStore& store_;
  std::vector<uint32_t> untils_;
  std::unordered_map<uint32_t, uint32_t> until_index_;
  std::vector<std::vector<uint32_t>> sets_;
  std::unordered_map<std::string, uint32_t> set_index_;
  std::vector<std::vector<Cover>> covers_;
  std::vector<bool> expanded_;
  uint32_t initial_ = 0;
};

/// The state-based Büchi automaton of the tableau after degeneralisation: states are
/// (obligation set, counter); the counter advances through the untils' marks in order and
/// a state is accepting when it has passed all of them.
class Nba {
 public:
  explicit Nba(Tableau& t);
  uint32_t initial() const { return 0; }
  /// The successors of q on letter l (sorted, computed once per pair).
  const std::vector<uint32_t>& successors(uint32_t q, Letter l);
  bool accepting(uint32_t q) const { return states_[q].second == tableau_.num_untils(); }
  uint32_t size() const { return static_cast<uint32_t>(states_.size()); }

 private:
  uint32_t intern(uint32_t set, uint32_t counter);
  Tableau& tableau_;
  std::vector<std::pair<uint32_t, uint32_t>> states_;
  std::unordered_map<uint64_t, uint32_t> index_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> succ_;
};

/// Safra's determinisation of the Büchi automaton into a deterministic Rabin automaton.
/// Pair i (a node name) accepts a run that visits trees without node i finitely often and
/// trees where node i is marked infinitely often.
class Dra {
 public:
  explicit Dra(Nba& nba);
  uint32_t initial() const { return 0; }
  uint32_t step(uint32_t q, Letter l);
  uint32_t size() const { return static_cast<uint32_t>(trees_.size()); }
  /// The names in tree q, and the marked ones (sorted).
  const std::vector<uint32_t>& names(uint32_t q) const { return names_[q]; }
  const std::vector<uint32_t>& marked(uint32_t q) const { return marked_[q]; }

 private:
  struct Node {
    uint32_t name = 0;
    bool marked = false;
    std::vector<uint32_t> label;
    std::vector<uint32_t> children;
  };
  using Tree = std::vector<Node>;  // node 0 is the root; empty: no run left
  uint32_t intern(const Tree& t);
  Nba& nba_;
  std::vector<Tree> trees_;
  std::vector<std::vector<uint32_t>> names_, marked_;
  std::unordered_map<std::string, uint32_t> index_;
  std::unordered_map<uint64_t, uint32_t> step_;
};

/// The deterministic finite automaton of a co-safe formula: the subset construction over
/// obligation sets. Accepting states are merged into one absorbing state. In `exact` mode the whole automaton is built over all letters and a state is
/// accepting iff every continuation is accepted (PRISM's LTL2WDBA.cosafeltl2dfa), so the
/// first accepting prefix is the first good prefix; otherwise a state is accepting once it
/// holds the empty obligation set, which gives the same acceptance probabilities.
class Dfa {
 public:
  Dfa(Tableau& t, uint32_t num_atoms, bool exact);
  uint32_t initial() const { return initial_; }
  uint32_t step(uint32_t d, Letter l);
  bool accepting(uint32_t d) const { return d == accept_; }
  uint32_t size() const { return static_cast<uint32_t>(sets_.size()); }

 private:
  uint32_t intern(std::vector<uint32_t> sets);
  uint32_t raw_step(uint32_t d, Letter l);
  Tableau& tableau_;
  std::vector<std::vector<uint32_t>> sets_;
  std::unordered_map<std::string, uint32_t> index_;
  std::unordered_map<uint64_t, uint32_t> step_;
  std::vector<uint32_t> redirect_;  // exact mode: universal states -> accept_
  uint32_t accept_ = 0, initial_ = 0;
  bool exact_ = false;
};

}  // namespace recur::logic::ltl
