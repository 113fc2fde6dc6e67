// From PRISM path formulas to LTL in negation normal form. The state subformulas are
// replaced by atoms the way PRISM's LTLModelChecker labels them, time bounds are unrolled
// into nested X (the bounded-until expansion a U[lo,hi] b = a & X(a U[lo-1,hi-1] b) for
// lo > 0, and b | (a & X(a U[0,hi-1] b)) otherwise), and negation is pushed to the atoms
// with the usual dualities (!X a = X !a, !(a U b) = !a R !b). The store hash-conses nodes,
// so the automata built from a formula can use ids as states' building blocks.
#include "recur/logic/ltl/formula.h"

#include <algorithm>
#include <limits>

#include "recur/base/error.h"

namespace recur::logic::ltl {

using lang::ast::Expr;
using lang::ast::ExprKind;
using lang::ast::ExprPtr;
using lang::ast::Op;

size_t FormulaStore::Hash::operator()(const Node& n) const {
  uint64_t h = static_cast<uint64_t>(n.kind);
  h = h * 0x9E3779B97F4A7C15ull + n.a;
  h = h * 0x9E3779B97F4A7C15ull + n.b;
  h = h * 0x9E3779B97F4A7C15ull + n.atom;
  return static_cast<size_t>(h ^ (h >> 29));
}

FormulaStore::FormulaStore() {
  make({Kind::True, 0, 0, 0});
  make({Kind::False, 0, 0, 0});
}

uint32_t FormulaStore::make(Node n) {
  auto it = index_.find(n);
  if (it != index_.end()) return it->second;
  uint32_t id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back(n);
  index_.emplace(n, id);
  return id;
}

uint32_t FormulaStore::atom(uint32_t p, bool positive) {
  return make({positive ? Kind::Atom : Kind::NotAtom, 0, 0, p});
}

namespace {
bool complementary(const Node& x, const Node& y) {
  return ((x.kind == Kind::Atom && y.kind == Kind::NotAtom) ||
          (x.kind == Kind::NotAtom && y.kind == Kind::Atom)) &&
         x.atom == y.atom;
}
}  // namespace

uint32_t FormulaStore::conj(uint32_t x, uint32_t y) {
  if (x == ff() || y == ff()) return ff();
  if (x == tt()) return y;
  if (y == tt() || x == y) return x;
  if (complementary(nodes_[x], nodes_[y])) return ff();
  if (x > y) std::swap(x, y);
  return make({Kind::And, x, y, 0});
}

uint32_t FormulaStore::disj(uint32_t x, uint32_t y) {
  if (x == tt() || y == tt()) return tt();
  if (x == ff()) return y;
  if (y == ff() || x == y) return x;
  if (complementary(nodes_[x], nodes_[y])) return tt();
  if (x > y) std::swap(x, y);
  return make({Kind::Or, x, y, 0});
}

uint32_t FormulaStore::next(uint32_t x) { return make({Kind::Next, x, 0, 0}); }

uint32_t FormulaStore::until(uint32_t x, uint32_t y) {
  if (y == tt() || y == ff() || x == ff() || x == y) return y;
  return make({Kind::Until, x, y, 0});
}

uint32_t FormulaStore::release(uint32_t x, uint32_t y) {
  if (y == tt() || y == ff() || x == tt() || x == y) return y;
  return make({Kind::Release, x, y, 0});
}

uint32_t FormulaStore::negate(uint32_t x) {
  auto it = neg_.find(x);
  if (it != neg_.end()) return it->second;
  Node n = nodes_[x];
  uint32_t r = 0;
  switch (n.kind) {
    case Kind::True: r = ff(); break;
    case Kind::False: r = tt(); break;
    case Kind::Atom: r = atom(n.atom, false); break;
    case Kind::NotAtom: r = atom(n.atom, true); break;
    case Kind::And: r = disj(negate(n.a), negate(n.b)); break;
    case Kind::Or: r = conj(negate(n.a), negate(n.b)); break;
    case Kind::Next: r = next(negate(n.a)); break;
    case Kind::Until: r = release(negate(n.a), negate(n.b)); break;
    case Kind::Release: r = until(negate(n.a), negate(n.b)); break;
  }
  neg_[x] = r;
  return r;
}

uint32_t FormulaStore::strengthen_next(uint32_t x, uint32_t p) {
  std::unordered_map<uint32_t, uint32_t> memo;
  std::function<uint32_t(uint32_t)> go = [&](uint32_t y) -> uint32_t {
    auto it = memo.find(y);
    if (it != memo.end()) return it->second;
    Node n = nodes_[y];
    uint32_t r = y;
    switch (n.kind) {
      case Kind::And: r = conj(go(n.a), go(n.b)); break;
      case Kind::Or: r = disj(go(n.a), go(n.b)); break;
      case Kind::Next: r = next(conj(go(n.a), p)); break;
      case Kind::Until: r = until(go(n.a), go(n.b)); break;
      case Kind::Release: r = release(go(n.a), go(n.b)); break;
      default: break;
    }
    memo[y] = r;
    return r;
  };
  return go(x);
}

bool FormulaStore::cosafe(uint32_t x) const {
  const Node& n = nodes_[x];
  switch (n.kind) {
    case Kind::Release: return false;
    case Kind::And: case Kind::Or: case Kind::Until: return cosafe(n.a) && cosafe(n.b);
    case Kind::Next: return cosafe(n.a);
    default: return true;
  }
}

std::vector<uint32_t> FormulaStore::untils(uint32_t x) const {
  std::vector<uint32_t> out, stack{x};
  std::vector<bool> seen(nodes_.size(), false);
  while (!stack.empty()) {
    uint32_t y = stack.back();
    stack.pop_back();
    if (seen[y]) continue;
    seen[y] = true;
    const Node& n = nodes_[y];
    if (n.kind == Kind::Until) out.push_back(y);
    if (n.kind == Kind::And || n.kind == Kind::Or || n.kind == Kind::Until || n.kind == Kind::Release) {
      stack.push_back(n.a);
      stack.push_back(n.b);
    } else if (n.kind == Kind::Next) {
      stack.push_back(n.a);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool has_temporal(const ExprPtr& e) {
  if (!e) return false;
  switch (e->kind) {
    case ExprKind::Next: case ExprKind::Until: case ExprKind::Finally: case ExprKind::Globally:
    case ExprKind::WeakUntil: case ExprKind::Release:
      return true;
    case ExprKind::Prob: case ExprKind::Reward: case ExprKind::Steady: case ExprKind::Exists:
    case ExprKind::Forall:
      return false;
    default:
      break;
  }
  for (const auto& a : e->args)
    if (has_temporal(a)) return true;
  return false;
}

namespace {

constexpr int64_t kInf = std::numeric_limits<int64_t>::max();

class Converter {
 public:
  Converter(Formula& f, const AtomFn& atom, const BoundFn& bound)
      : f_(f), s_(f.store), atom_(atom), bound_(bound) {}

  uint32_t conv(const ExprPtr& e) {
    if (!has_temporal(e)) return state_formula(e);
    switch (e->kind) {
      case ExprKind::Unary:
        if (e->op == Op::Not) return s_.negate(conv(e->args[0]));
        break;
      case ExprKind::Binary: {
        if (e->op != Op::And && e->op != Op::Or && e->op != Op::Implies && e->op != Op::Iff) break;
        uint32_t a = conv(e->args[0]), b = conv(e->args[1]);
        switch (e->op) {
          case Op::And: return s_.conj(a, b);
          case Op::Or: return s_.disj(a, b);
          case Op::Implies: return s_.disj(s_.negate(a), b);
          default:
            return s_.disj(s_.conj(a, b), s_.conj(s_.negate(a), s_.negate(b)));
        }
      }
      case ExprKind::Next:
        if (e->time.present()) throw Error::unsupported("time-bounded X inside LTL");
        return s_.next(conv(e->args[0]));
      case ExprKind::Finally: {
        auto [lo, hi] = window(*e);
        return bounded_until(s_.tt(), conv(e->args[0]), lo, hi);
      }
      case ExprKind::Globally: {
        auto [lo, hi] = window(*e);
        return s_.negate(bounded_until(s_.tt(), s_.negate(conv(e->args[0])), lo, hi));
      }
      case ExprKind::Until: {
        auto [lo, hi] = window(*e);
        return bounded_until(conv(e->args[0]), conv(e->args[1]), lo, hi);
      }
      case ExprKind::WeakUntil: {  // a W b = b R (a | b)
        if (e->time.present()) throw Error::unsupported("time-bounded W inside LTL");
        uint32_t a = conv(e->args[0]), b = conv(e->args[1]);
        return s_.release(b, s_.disj(a, b));
      }
      case ExprKind::Release:
        if (e->time.present()) throw Error::unsupported("time-bounded R inside LTL");
        return s_.release(conv(e->args[0]), conv(e->args[1]));
      default:
        break;
    }
    throw Error::unsupported("this operator over path formulas inside LTL");
  }

 private:
  uint32_t state_formula(const ExprPtr& e) {
    Bitset b = atom_(e);
    if (b.none()) return s_.ff();
    if (b.all()) return s_.tt();
    Bitset nb = ~b;
    for (uint32_t i = 0; i < f_.atoms.size(); ++i) {
      if (f_.atoms[i] == b) return s_.atom(i, true);
      if (f_.atoms[i] == nb) return s_.atom(i, false);
    }
    f_.atoms.push_back(std::move(b));
    return s_.atom(static_cast<uint32_t>(f_.atoms.size() - 1), true);
  }

  int64_t value(const ExprPtr& x) {
    if (x->kind == ExprKind::Int) return x->int_value;
    if (!bound_) throw Error::unsupported("non-literal time bounds inside LTL");
    return bound_(x);
  }

  // The inclusive step window [lo, hi] of a bounded operator (hi = kInf: unbounded).
  std::pair<int64_t, int64_t> window(const Expr& e) {
    // PRISM accepts time bounds only in simple path formulas (LTLModelChecker.
    // isSupportedLTLFormula), so a bounded operator inside LTL has no reference answer.
    if (e.time.present())
      throw Error::unsupported("time-bounded operators inside LTL formulas (not supported by PRISM either)");
    int64_t lo = 0, hi = kInf;
    if (e.time.lower) lo = value(e.time.lower) + (e.time.lower_strict ? 1 : 0);
    if (e.time.upper) hi = value(e.time.upper) - (e.time.upper_strict ? 1 : 0);
    if (lo < 0) lo = 0;
    if (lo > kMaxUnroll || (hi != kInf && hi > kMaxUnroll))
      throw Error::unsupported("time bounds above " + std::to_string(kMaxUnroll) + " inside LTL");
    return {lo, hi};
  }

  uint32_t bounded_until(uint32_t a, uint32_t b, int64_t lo, int64_t hi) {
    if (hi != kInf && hi < lo) return s_.ff();
    if (lo > 0) return s_.conj(a, s_.next(bounded_until(a, b, lo - 1, hi == kInf ? kInf : hi - 1)));
    if (hi == kInf) return s_.until(a, b);
    if (hi == 0) return b;
    return s_.disj(b, s_.conj(a, s_.next(bounded_until(a, b, 0, hi - 1))));
  }

  Formula& f_;
  FormulaStore& s_;
  const AtomFn& atom_;
  const BoundFn& bound_;
};

// Syntactic co-safety with polarity: `positive` is false under an odd number of negations.
bool cosafe_rec(const ExprPtr& e, bool positive) {
  if (!has_temporal(e)) return true;
  switch (e->kind) {
    case ExprKind::Unary:
      return e->op == Op::Not && cosafe_rec(e->args[0], !positive);
    case ExprKind::Binary:
      switch (e->op) {
        case Op::And: case Op::Or:
          return cosafe_rec(e->args[0], positive) && cosafe_rec(e->args[1], positive);
        case Op::Implies:
          return cosafe_rec(e->args[0], !positive) && cosafe_rec(e->args[1], positive);
        case Op::Iff:
          return cosafe_rec(e->args[0], true) && cosafe_rec(e->args[0], false) &&
                 cosafe_rec(e->args[1], true) && cosafe_rec(e->args[1], false);
        default: return false;
      }
    case ExprKind::Next:
      return cosafe_rec(e->args[0], positive);
    case ExprKind::Finally: case ExprKind::Until: case ExprKind::Globally: {
      bool eventually = e->kind != ExprKind::Globally;
      // Upper-bounded operators unroll into X; lower bounds alone do not change the kind.
      if (!e->time.upper && eventually != positive) return false;
      for (const auto& a : e->args)
        if (!cosafe_rec(a, positive)) return false;
      return true;
    }
    case ExprKind::WeakUntil: case ExprKind::Release:
      if (positive) return false;
      for (const auto& a : e->args)
        if (!cosafe_rec(a, positive)) return false;
      return true;
    default:
      return false;
  }
}

}  // namespace

Formula convert(const ExprPtr& path, const AtomFn& atom, const BoundFn& bound) {
  Formula f;
  Converter c(f, atom, bound);
  f.root = c.conv(path);
  if (f.atoms.size() > 24) throw Error::unsupported("LTL formulas with more than 24 atomic propositions");
  return f;
}

bool syntactically_cosafe(const ExprPtr& path) { return cosafe_rec(path, true); }

}  // namespace recur::logic::ltl
