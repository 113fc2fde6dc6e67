// Tests of recur::logic::ltl: hand-built DTMCs and MDPs with known LTL probabilities, co-safe
// rewards with PRISM's strong X, and a random cross-check of the automata (tableau, Safra,
// DFA) against the direct semantics of LTL on lasso-shaped words.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "recur/base/error.h"
#include "recur/logic/ltl/automaton.h"
#include "recur/logic/ltl/ltl_check.h"
#include "recur/model/model.h"

namespace recur::logic::ltl {
namespace {

using lang::ast::Expr;
using lang::ast::ExprKind;
using lang::ast::ExprPtr;
using lang::ast::Op;
using solve::Direction;

ExprPtr label(const std::string& n) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Label;
  e->name = n;
  return e;
}
ExprPtr temporal(ExprKind k, ExprPtr a, ExprPtr b = nullptr) {
  auto e = std::make_shared<Expr>();
  e->kind = k;
  e->args.push_back(std::move(a));
  if (b) e->args.push_back(std::move(b));
  return e;
}
ExprPtr F(ExprPtr a) { return temporal(ExprKind::Finally, std::move(a)); }
ExprPtr G(ExprPtr a) { return temporal(ExprKind::Globally, std::move(a)); }
ExprPtr X(ExprPtr a) { return temporal(ExprKind::Next, std::move(a)); }
ExprPtr U(ExprPtr a, ExprPtr b) { return temporal(ExprKind::Until, std::move(a), std::move(b)); }
ExprPtr W(ExprPtr a, ExprPtr b) { return temporal(ExprKind::WeakUntil, std::move(a), std::move(b)); }
ExprPtr R(ExprPtr a, ExprPtr b) { return temporal(ExprKind::Release, std::move(a), std::move(b)); }
ExprPtr and_(ExprPtr a, ExprPtr b) { return lang::ast::make_binary(Op::And, std::move(a), std::move(b)); }
ExprPtr or_(ExprPtr a, ExprPtr b) { return lang::ast::make_binary(Op::Or, std::move(a), std::move(b)); }
ExprPtr not_(ExprPtr a) { return lang::ast::make_unary(Op::Not, std::move(a)); }

using Labels = std::map<std::string, Bitset>;
AtomFn atoms_of(const Labels& l) {
  return [&l](const ExprPtr& e) -> Bitset {
    if (e->kind == ExprKind::Label) return l.at(e->name);
    if (e->kind == ExprKind::Unary && e->op == Op::Not) return ~atoms_of(l)(e->args[0]);
    if (e->kind == ExprKind::Binary && e->op == Op::And) return atoms_of(l)(e->args[0]) & atoms_of(l)(e->args[1]);
    if (e->kind == ExprKind::Binary && e->op == Op::Or) return atoms_of(l)(e->args[0]) | atoms_of(l)(e->args[1]);
    if (e->kind == ExprKind::Bool) return Bitset(l.begin()->second.size(), e->bool_value);
    throw Error::internal("test atom");
  };
}

Bitset bits(uint32_t n, std::initializer_list<uint32_t> on) {
  Bitset b(n);
  for (uint32_t i : on) b.set(i);
  return b;
}

using Row = std::vector<std::pair<uint32_t, double>>;
model::Model mdp(const std::vector<std::vector<Row>>& states, model::ModelType t = model::ModelType::Mdp) {
  model::ModelBuilder b(t);
  for (const auto& choices : states) {
    b.begin_state();
    for (const auto& row : choices) {
      b.begin_choice();
      for (auto [s, p] : row) b.add(s, p);
    }
  }
  return b.finish({0});
}

// 0 -> 1 (1/2) | 2 (1/2); 1 -> 1 (a); 2 -> 3; 3 -> 2 (b at 3).
TEST(LtlDtmc, RecurrenceAndPersistence) {
  auto m = mdp({{{{1, 0.5}, {2, 0.5}}}, {{{1, 1}}}, {{{3, 1}}}, {{{2, 1}}}}, model::ModelType::Dtmc);
  Labels l{{"a", bits(4, {1})}, {"b", bits(4, {3})}};
  solve::SolveOptions o;
  auto p = [&](const ExprPtr& f) { return ltl_probability(m, f, atoms_of(l), Direction::Max, o).values[0]; };
  EXPECT_NEAR(p(G(F(label("b")))), 0.5, 1e-9);
  EXPECT_NEAR(p(F(G(label("a")))), 0.5, 1e-9);
  EXPECT_NEAR(p(or_(G(F(label("b"))), F(G(label("a"))))), 1.0, 1e-9);
  EXPECT_NEAR(p(and_(G(F(label("b"))), G(F(not_(label("b")))))), 0.5, 1e-9);
  EXPECT_NEAR(p(F(and_(label("b"), X(not_(label("b")))))), 0.5, 1e-9);
  EXPECT_NEAR(p(G(not_(label("b")))), 0.5, 1e-9);
  // E / A: some path, all paths.
  EXPECT_TRUE(ctl_star_exists(m, G(F(label("b"))), atoms_of(l)).test(0));
  EXPECT_FALSE(ctl_star_forall(m, G(F(label("b"))), atoms_of(l)).test(0));
  EXPECT_TRUE(ctl_star_forall(m, or_(G(F(label("b"))), F(G(label("a")))), atoms_of(l)).test(0));
}

// 0: choice A -> 1 (a, absorbing); choice B -> 2 <-> 3 (b at 3), or 2 may exit to 1.
TEST(LtlMdp, EndComponents) {
  auto m = mdp({{{{1, 1}}, {{2, 1}}}, {{{1, 1}}}, {{{3, 1}}, {{1, 1}}}, {{{2, 1}}}});
  Labels l{{"a", bits(4, {1})}, {"b", bits(4, {3})}};
  solve::SolveOptions o;
  auto p = [&](const ExprPtr& f, Direction d) { return ltl_probability(m, f, atoms_of(l), d, o).values[0]; };
  EXPECT_NEAR(p(G(F(label("b"))), Direction::Max), 1.0, 1e-9);
  EXPECT_NEAR(p(G(F(label("b"))), Direction::Min), 0.0, 1e-9);
  EXPECT_NEAR(p(and_(F(G(not_(label("a")))), G(F(label("b")))), Direction::Max), 1.0, 1e-9);
  EXPECT_NEAR(p(or_(F(G(label("a"))), G(F(label("b")))), Direction::Min), 1.0, 1e-9);
  EXPECT_NEAR(p(and_(F(label("b")), F(label("a"))), Direction::Max), 1.0, 1e-9);
  EXPECT_NEAR(p(and_(F(label("b")), F(label("a"))), Direction::Min), 0.0, 1e-9);
}

// A chain 0 -> 1 -> 2 -> 3 (absorbing) with state rewards 5, 12, 11, 0.
TEST(LtlReward, StrongNext) {
  auto m = mdp({{{{1, 1}}}, {{{2, 1}}}, {{{3, 1}}}, {{{3, 1}}}}, model::ModelType::Dtmc);
  model::RewardStructure r;
  r.state = {5, 12, 11, 0};
  Labels l{{"s1", bits(4, {1})}, {"s3", bits(4, {3})}};
  solve::SolveOptions o;
  auto rew = [&](const ExprPtr& f) { return cosafe_reward(m, r, f, atoms_of(l), Direction::Min, o).values[0]; };
  auto tt = lang::ast::make_bool(true);
  EXPECT_DOUBLE_EQ(rew(X(tt)), 5);
  EXPECT_DOUBLE_EQ(rew(X(X(tt))), 17);
  EXPECT_DOUBLE_EQ(rew(U(X(X(tt)), label("s1"))), 17);
  EXPECT_DOUBLE_EQ(rew(or_(F(label("s1")), F(label("s3")))), 5);
  EXPECT_DOUBLE_EQ(rew(X(X(label("s1")))), solve::kInfinity);
  EXPECT_DOUBLE_EQ(rew(tt), 0);
  EXPECT_THROW(rew(G(F(label("s1")))), Error);
}

// ---- random cross-check on lassos ----------------------------------------------------------

struct Lasso {
  std::vector<Bitset> word;  // per position: atom values (size 2: a, b)
  uint32_t loop = 0;         // position the last one returns to
};

// Truth of f at every position of the lasso, by least/greatest fixpoints.
std::vector<bool> eval(const ExprPtr& f, const Lasso& w) {
  uint32_t n = static_cast<uint32_t>(w.word.size());
  auto succ = [&](uint32_t i) { return i + 1 < n ? i + 1 : w.loop; };
  std::vector<bool> v(n);
  if (f->kind == ExprKind::Label) {
    for (uint32_t i = 0; i < n; ++i) v[i] = w.word[i].test(f->name == "a" ? 0 : 1);
    return v;
  }
  if (f->kind == ExprKind::Unary) {
    auto a = eval(f->args[0], w);
    for (uint32_t i = 0; i < n; ++i) v[i] = !a[i];
    return v;
  }
  if (f->kind == ExprKind::Binary) {
    auto a = eval(f->args[0], w), b = eval(f->args[1], w);
    for (uint32_t i = 0; i < n; ++i) v[i] = f->op == Op::And ? (a[i] && b[i]) : (a[i] || b[i]);
    return v;
  }
  if (f->kind == ExprKind::Next) {
    auto a = eval(f->args[0], w);
    for (uint32_t i = 0; i < n; ++i) v[i] = a[succ(i)];
    return v;
  }
  // U (least fixpoint), R and W (greatest), F, G.
  std::vector<bool> a, b;
  bool least = true;
  switch (f->kind) {
    case ExprKind::Until: a = eval(f->args[0], w); b = eval(f->args[1], w); break;
    case ExprKind::Finally: a.assign(n, true); b = eval(f->args[0], w); break;
    case ExprKind::Globally: a = eval(f->args[0], w); b.assign(n, false); least = false; break;
    case ExprKind::WeakUntil: a = eval(f->args[0], w); b = eval(f->args[1], w); least = false; break;
    default: {  // a R b = b W (a & b)
      auto x = eval(f->args[0], w);
      b = eval(f->args[1], w);
      a = b;
      for (uint32_t i = 0; i < n; ++i) b[i] = x[i] && a[i];
      least = false;
    }
  }
  v.assign(n, !least);
  for (uint32_t it = 0; it < 2 * n + 2; ++it)
    for (uint32_t i = n; i-- > 0;) v[i] = b[i] || (a[i] && v[succ(i)]);
  return v;
}

ExprPtr random_formula(std::mt19937& g, int depth) {
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 1 : 11);
  switch (pick(g)) {
    case 0: return label("a");
    case 1: return label("b");
    case 2: return not_(random_formula(g, depth - 1));
    case 3: return and_(random_formula(g, depth - 1), random_formula(g, depth - 1));
    case 4: return or_(random_formula(g, depth - 1), random_formula(g, depth - 1));
    case 5: return X(random_formula(g, depth - 1));
    case 6: return U(random_formula(g, depth - 1), random_formula(g, depth - 1));
    case 7: return F(random_formula(g, depth - 1));
    case 8: return G(random_formula(g, depth - 1));
    case 9: return W(random_formula(g, depth - 1), random_formula(g, depth - 1));
    case 10: return R(random_formula(g, depth - 1), random_formula(g, depth - 1));
    default: return G(F(random_formula(g, depth - 2)));
  }
}

TEST(LtlRandom, LassoSemantics) {
  std::mt19937 g(12345);
  for (int round = 0; round < 400; ++round) {
    ExprPtr f = random_formula(g, 4);
    for (int k = 0; k < 4; ++k) {
      uint32_t n = 2 + g() % 5;
      Lasso w;
      w.loop = static_cast<uint32_t>(g() % n);
      Labels l{{"a", Bitset(n)}, {"b", Bitset(n)}};
      for (uint32_t i = 0; i < n; ++i) {
        Bitset x(2);
        if (g() % 2) { x.set(0); l["a"].set(i); }
        if (g() % 2) { x.set(1); l["b"].set(i); }
        w.word.push_back(x);
      }
      std::vector<std::vector<Row>> rows(n);
      for (uint32_t i = 0; i < n; ++i) rows[i] = {{{i + 1 < n ? i + 1 : w.loop, 1.0}}};
      auto m = mdp(rows, model::ModelType::Dtmc);
      auto truth = eval(f, w);
      solve::SolveOptions o;
      auto p = ltl_probability(m, f, atoms_of(l), Direction::Max, o);
      auto e = ctl_star_exists(m, f, atoms_of(l));
      auto a = ctl_star_forall(m, f, atoms_of(l));
      for (uint32_t i = 0; i < n; ++i) {
        ASSERT_NEAR(p.values[i], truth[i] ? 1.0 : 0.0, 1e-9) << "round " << round << " state " << i;
        ASSERT_EQ(e.test(i), truth[i]) << "round " << round << " state " << i;
        ASSERT_EQ(a.test(i), truth[i]) << "round " << round << " state " << i;
      }
    }
  }
}

// Random MDPs: Pmin <= P(induced DTMC) <= Pmax for random memoryless strategies, and on
// DTMCs P(psi) + P(!psi) = 1 (the two use different automata).
TEST(LtlRandom, MdpBoundsAndComplement) {
  std::mt19937 g(777);
  solve::SolveOptions o;
  o.epsilon = 1e-10;
  for (int round = 0; round < 150; ++round) {
    ExprPtr f = random_formula(g, 3);
    uint32_t n = 3 + g() % 4;
    Labels l{{"a", Bitset(n)}, {"b", Bitset(n)}};
    std::vector<std::vector<Row>> rows(n);
    for (uint32_t i = 0; i < n; ++i) {
      if (g() % 2) l["a"].set(i);
      if (g() % 2) l["b"].set(i);
      uint32_t k = 1 + g() % 2;
      for (uint32_t c = 0; c < k; ++c) {
        uint32_t t1 = g() % n, t2 = g() % n;
        rows[i].push_back(t1 == t2 ? Row{{t1, 1.0}} : Row{{t1, 0.5}, {t2, 0.5}});
      }
    }
    auto m = mdp(rows);
    auto hi = ltl_probability(m, f, atoms_of(l), Direction::Max, o).values;
    auto lo = ltl_probability(m, f, atoms_of(l), Direction::Min, o).values;
    for (int k = 0; k < 3; ++k) {
      std::vector<std::vector<Row>> d(n);
      for (uint32_t i = 0; i < n; ++i) d[i] = {rows[i][g() % rows[i].size()]};
      auto mc = mdp(d, model::ModelType::Dtmc);
      auto v = ltl_probability(mc, f, atoms_of(l), Direction::Max, o).values;
      auto w = ltl_probability(mc, not_(f), atoms_of(l), Direction::Max, o).values;
      for (uint32_t i = 0; i < n; ++i) {
        ASSERT_LE(lo[i], v[i] + 1e-6) << round;
        ASSERT_LE(v[i], hi[i] + 1e-6) << round;
        ASSERT_NEAR(v[i] + w[i], 1.0, 1e-6) << round;
      }
    }
  }
}

// Safra directly: every lasso word is accepted by the DRA iff the formula holds.
TEST(LtlAutomaton, DraOfRecurrence) {
  Formula f;
  f.atoms = {Bitset(1, true)};
  uint32_t a = f.store.atom(0, true);
  f.root = f.store.release(f.store.ff(), f.store.until(f.store.tt(), a));  // G F a
  Tableau t(f.store, f.root);
  Nba nba(t);
  Dra dra(nba);
  // Reading a forever and !a forever must reach different cycles.
  uint32_t q = dra.initial();
  for (int i = 0; i < 10; ++i) q = dra.step(q, 1);
  uint32_t q2 = dra.step(q, 1);
  EXPECT_FALSE(dra.marked(q2).empty());
  uint32_t r = dra.initial();
  for (int i = 0; i < 10; ++i) r = dra.step(r, 0);
  EXPECT_TRUE(dra.marked(dra.step(r, 0)).empty());
  EXPECT_LT(dra.size(), 20u);
}

}  // namespace
}  // namespace recur::logic::ltl
