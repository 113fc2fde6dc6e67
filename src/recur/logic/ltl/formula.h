#pragma once
// LTL formulas in negation normal form, hash-consed in a store, with the atomic propositions
// of a model: the maximal state subformulas of a PRISM path formula, each labelled by the
// set of model states satisfying it (as PRISM's LTLModelChecker.checkMaximalStateFormulas).
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/lang/ast.h"

namespace recur::logic::ltl {

/// Node kinds. Negation appears only on atoms; F b is true U b and G a is false R a.
enum class Kind : uint8_t { True, False, Atom, NotAtom, And, Or, Next, Until, Release };

/// One formula node; `a`, `b` are node ids of the operands (And/Or/Until/Release: both,
/// Next: `a`), `atom` the proposition index of Atom/NotAtom.
struct Node {
  Kind kind = Kind::True;
  uint32_t a = 0, b = 0, atom = 0;
  bool operator==(const Node&) const = default;
};

/// Hash-consed formula store: equal nodes get equal ids, so structural equality is id
/// equality. The constructors apply only rules that hold for every formula and do not
/// involve X (so that rewriting X later, as for co-safe rewards, keeps them valid).
class FormulaStore {
 public:
  FormulaStore();
  uint32_t tt() const { return 0; }
  uint32_t ff() const { return 1; }
  uint32_t atom(uint32_t p, bool positive);
  uint32_t conj(uint32_t x, uint32_t y);
  uint32_t disj(uint32_t x, uint32_t y);
  uint32_t next(uint32_t x);
  uint32_t until(uint32_t x, uint32_t y);
  uint32_t release(uint32_t x, uint32_t y);
  /// The negation normal form of !x.
  uint32_t negate(uint32_t x);
  /// Replaces every X f by X (f & p): PRISM's "strong next" for co-safe rewards, so that
  /// X true still takes one step.
  uint32_t strengthen_next(uint32_t x, uint32_t p);
  const Node& node(uint32_t id) const { return nodes_[id]; }
  uint32_t size() const { return static_cast<uint32_t>(nodes_.size()); }
  /// True if only X, U, &, | and literals occur (syntactically co-safe).
  bool cosafe(uint32_t x) const;
  /// The Until nodes reachable from x, in increasing id order.
  std::vector<uint32_t> untils(uint32_t x) const;

 private:
  uint32_t make(Node n);
  struct Hash {
    size_t operator()(const Node& n) const;
  };
  std::vector<Node> nodes_;
  std::unordered_map<Node, uint32_t, Hash> index_;
  std::unordered_map<uint32_t, uint32_t> neg_;
};

/// An LTL formula over the atoms of a model.
struct Formula {
  FormulaStore store;
  uint32_t root = 0;
  std::vector<Bitset> atoms;  ///< state set per proposition index
};

/// Evaluates a time bound expression to an integer (the checker's constant evaluation).
using BoundFn = std::function<int64_t(const lang::ast::ExprPtr&)>;
/// Evaluates a non-temporal subformula to its state set.
using AtomFn = std::function<Bitset(const lang::ast::ExprPtr&)>;

/// Converts a PRISM path formula. Maximal state subformulas become atoms, merged as PRISM
/// does: an empty set is false, a full set true, equal sets share an atom and a complement
/// set is its negation. Error{Unsupported} for time bounds (PRISM rejects them in LTL; the
/// unrolling into X is kept for when it is wanted, limited to kMaxUnroll steps) and for
/// operators other than X, U, F, G, W, R, !, &, |, =>, <=>.
Formula convert(const lang::ast::ExprPtr& path, const AtomFn& atom, const BoundFn& bound);

/// Largest step bound unrolled into nested X.
inline constexpr int64_t kMaxUnroll = 64;

/// True if the path formula has a temporal operator outside P/R/S/E/A.
bool has_temporal(const lang::ast::ExprPtr& e);

/// True if the path formula is syntactically co-safe as PRISM checks it: after pushing
/// negations inward, only X, U, F (and bounded operators) remain.
bool syntactically_cosafe(const lang::ast::ExprPtr& path);

}  // namespace recur::logic::ltl
