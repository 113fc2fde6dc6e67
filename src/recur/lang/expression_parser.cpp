// Expressions of the PRISM language and its properties, by precedence climbing in recursive
// descent: temporal binary (U, W, R) < temporal unary (X, F, G) < ? : < => < <=> < | < & < !
// < = != < relations < + - < * / < unary minus < ^ < primaries (P, R, S, E, A, filter, calls).
#include <cerrno>
#include <cstdlib>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/lang/parser_impl.h"

namespace recur::lang::detail {


ExprPtr Parser::temporal_binary() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = temporal_unary();
  while (at_word("U") || at_word("W") || (at_word("R") && (same_line_as_previous() || !starts_reward_operator(1)))) {
    std::string w = advance().text;
    auto e = std::make_shared<ast::Expr>();
    e->kind = w == "U" ? ExprKind::Until : w == "W" ? ExprKind::WeakUntil : ExprKind::Release;
    time_bound(e->time, true);
    e->args = {lhs, temporal_unary()};
    e->range = from(b);
    lhs = node(e);
  }
  return lhs;
}

ExprPtr Parser::temporal_unary() {
  Nest n(*this);
  uint32_t b = peek().range.begin;
  if ((at_word("X") || at_word("F") || at_word("G")) &&
      !(peek(1).kind == Tok::LParen && false)) {
    // A temporal letter followed by an operator that cannot start an operand is an identifier
    // misuse; PRISM reserves these words, so treat them as operators.
    std::string w = advance().text;
    auto e = std::make_shared<ast::Expr>();
    e->kind = w == "X" ? ExprKind::Next : w == "F" ? ExprKind::Finally : ExprKind::Globally;
    time_bound(e->time, true);
    e->args = {temporal_unary()};
    e->range = from(b);
    return node(e);
  }
  return ite();
}

ExprPtr Parser::time_bound_value() {
  // PRISM accepts sums in bounds (F>N+5 phi); a bound cannot contain comparisons, so the
  // operand that follows is not swallowed.
  if (at(Tok::Int) || at(Tok::Double) || at(Tok::Ident) || at(Tok::LParen)) return additive();
  fail(peek(), "expected a time bound (a number, a constant or a parenthesised expression), "
               "found " + describe(peek()));
}

void Parser::time_bound(ast::TimeBound& tb, bool allow_range) {
  if (accept(Tok::Le)) {
    tb.upper = time_bound_value();
  } else if (accept(Tok::Lt)) {
    tb.upper = time_bound_value();
    tb.upper_strict = true;
  } else if (accept(Tok::Ge)) {
    tb.lower = time_bound_value();
  } else if (accept(Tok::Gt)) {
    tb.lower = time_bound_value();
    tb.lower_strict = true;
  } else if (accept(Tok::Eq)) {
    tb.lower = time_bound_value();
    tb.upper = tb.lower;
  } else if (allow_range && at(Tok::LBrack)) {
    advance();
    tb.lower = expr();
    expect(Tok::Comma, "in a time interval [a,b]");
    tb.upper = expr();
    expect(Tok::RBrack, "to close a time interval");
  }
}

ExprPtr Parser::ite() {
  Nest n(*this);
  uint32_t b = peek().range.begin;
  ExprPtr c = implies();
  if (accept(Tok::Question)) {
    ExprPtr t = ite();
    expect(Tok::Colon, "in a conditional expression c ? a : b");
    ExprPtr f = ite();
    auto e = std::make_shared<ast::Expr>();
    e->kind = ExprKind::Ite;
    e->args = {c, t, f};
    e->range = from(b);
    return node(e);
  }
  return c;
}

ExprPtr Parser::implies() {
  Nest n(*this);
  uint32_t b = peek().range.begin;
  ExprPtr lhs = iff();
  if (accept(Tok::Implies)) return binary(Op::Implies, lhs, implies(), b);
  return lhs;
}

ExprPtr Parser::iff() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = or_expr();
  while (accept(Tok::Iff)) lhs = binary(Op::Iff, lhs, or_expr(), b);
  return lhs;
}

ExprPtr Parser::or_expr() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = and_expr();
  while (accept(Tok::Or)) lhs = binary(Op::Or, lhs, and_expr(), b);
  return lhs;
}

ExprPtr Parser::and_expr() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = not_expr();
  while (accept(Tok::And)) lhs = binary(Op::And, lhs, not_expr(), b);
  return lhs;
}

ExprPtr Parser::not_expr() {
  Nest n(*this);
  uint32_t b = peek().range.begin;
  if (accept(Tok::Not)) return unary(Op::Not, not_expr(), b);
  return equality();
}

ExprPtr Parser::equality() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = relational();
  while (at(Tok::Eq) || at(Tok::Neq)) {
    Op op = advance().kind == Tok::Eq ? Op::Eq : Op::Neq;
    lhs = binary(op, lhs, relational(), b);
  }
  return lhs;
}

ExprPtr Parser::relational() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = additive();
  while (at(Tok::Lt) || at(Tok::Le) || at(Tok::Gt) || at(Tok::Ge)) {
    Tok k = advance().kind;
    Op op = k == Tok::Lt ? Op::Lt : k == Tok::Le ? Op::Le : k == Tok::Gt ? Op::Gt : Op::Ge;
    lhs = binary(op, lhs, additive(), b);
  }
  return lhs;
}

ExprPtr Parser::additive() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = multiplicative();
  while (at(Tok::Plus) || at(Tok::Minus)) {
    // In a command, "p : u + q : v" separates updates; the caller stops at '+' followed by an
    // update. An update starts with "(x'" or "true", which an operand cannot, so look ahead.
    if (peek(1).kind == Tok::LParen && peek(2).kind == Tok::Ident && peek(3).kind == Tok::Prime)
      break;
    Op op = advance().kind == Tok::Plus ? Op::Add : Op::Sub;
    lhs = binary(op, lhs, multiplicative(), b);
  }
  return lhs;
}

ExprPtr Parser::multiplicative() {
  uint32_t b = peek().range.begin;
  ExprPtr lhs = unary_minus();
  while (at(Tok::Star) || at(Tok::Slash)) {
    Op op = advance().kind == Tok::Star ? Op::Mul : Op::Div;
    lhs = binary(op, lhs, unary_minus(), b);
  }
  return lhs;
}

// The power level: a^b is pow(a, b), right-associative. As in PRISM's grammar
// (ExpressionPower over ExpressionUnaryMinus), a leading minus binds tighter: -2^2 is 4.
ExprPtr Parser::unary_minus() {
  Nest n(*this);
  uint32_t b = peek().range.begin;
  ExprPtr base = negation();
  if (accept(Tok::Caret)) {
    auto e = std::make_shared<ast::Expr>();
    e->kind = ExprKind::Call;
    e->name = "pow";
    e->args = {base, unary_minus()};
    e->range = from(b);
    return node(e);
  }
  return base;
}

ExprPtr Parser::negation() {
  Nest n(*this);
  uint32_t b = peek().range.begin;
  if (accept(Tok::Minus)) return unary(Op::Neg, negation(), b);
  return primary();
}

ExprPtr Parser::prob_like(const Token& head) {
  uint32_t b = head.range.begin;
  auto e = std::make_shared<ast::Expr>();
  std::string w = head.text;
  if (w == "P" || w == "Pmin" || w == "Pmax") e->kind = ExprKind::Prob;
  else if (w == "R" || w == "Rmin" || w == "Rmax") e->kind = ExprKind::Reward;
  else if (w == "S") e->kind = ExprKind::Steady;
  else if (w == "E") e->kind = ExprKind::Exists;
  else e->kind = ExprKind::Forall;
  if (w.size() == 4) e->minmax = w.substr(1) == "min" ? ast::MinMax::Min : ast::MinMax::Max;
  if (e->kind == ExprKind::Reward && accept(Tok::LBrace)) {
    if (at(Tok::String)) {
      e->name = advance().text;
    } else {
      e->reward_index = expr();
    }
    expect(Tok::RBrace, "after the reward structure name");
  }
  if (e->kind == ExprKind::Prob || e->kind == ExprKind::Reward || e->kind == ExprKind::Steady) {
    if (e->minmax == ast::MinMax::None && at(Tok::Ident) &&
        (peek().text == "min" || peek().text == "max")) {
      e->minmax = advance().text == "min" ? ast::MinMax::Min : ast::MinMax::Max;
    }
    if (at(Tok::Eq) && peek(1).kind == Tok::Question) {
      advance();
      advance();
      e->query = true;
    } else if (at(Tok::Lt) || at(Tok::Le) || at(Tok::Gt) || at(Tok::Ge)) {
      Tok k = advance().kind;
      e->relop = k == Tok::Lt ? Op::Lt : k == Tok::Le ? Op::Le : k == Tok::Gt ? Op::Gt : Op::Ge;
      e->bound = additive();
    } else {
      fail(peek(), "expected '=?' or a bound (<, <=, >, >=) after '" + w + "', found " +
                       describe(peek()));
    }
  }
  expect(Tok::LBrack, ("after '" + w + "'").c_str());
  ExprPtr inner;
  if (e->kind == ExprKind::Reward && (at_word("C") || at_word("I") || at_word("S")) &&
      !(peek(1).kind == Tok::Eq && peek().text == "S")) {
    uint32_t pb = peek().range.begin;
    std::string op = advance().text;
    inner = std::make_shared<ast::Expr>();
    inner->kind = op == "C" ? ExprKind::Cumul : op == "I" ? ExprKind::Inst : ExprKind::SteadyRew;
    if (op == "C" && accept(Tok::Le)) {
      inner->time.upper = time_bound_value();
    } else if (op == "C" && accept(Tok::Lt)) {
      inner->time.upper = time_bound_value();
      inner->time.upper_strict = true;
    } else if (op == "I") {
      expect(Tok::Eq, "after 'I' (instantaneous reward I=k)");
      inner->time.upper = time_bound_value();
    }
    inner->range = from(pb);
    inner = node(inner);
  } else {
    inner = expr();
  }
  e->args = {inner};
  // Old-style filter inside the brackets: [ ... {states}{min} ].
  if (accept(Tok::LBrace)) {
    ExprPtr states = expr();
    expect(Tok::RBrace, "after a state filter");
    std::string fop = "first";
    if (accept(Tok::LBrace)) {
      if (!at_word("min") && !at_word("max")) fail(peek(), "expected {min} or {max}, found " + describe(peek()));
      std::string m = advance().text;
      fop = m;
      expect(Tok::RBrace, "after {min}/{max}");
      if (accept(Tok::LBrace)) {
        if (!at_word("min") && !at_word("max")) fail(peek(), "expected {min} or {max}, found " + describe(peek()));
        advance();
        expect(Tok::RBrace, "after {min}/{max}");
        fop = "range";
      }
    }
    expect(Tok::RBrack, ("to close '" + w + "[ ... ]'").c_str());
    e->range = from(b);
    auto f = std::make_shared<ast::Expr>();
    f->kind = ExprKind::Filter;
    f->name = fop;
    f->args = {node(e), states};
    f->range = from(b);
    return node(f);
  }
  expect(Tok::RBrack, ("to close '" + w + "[ ... ]'").c_str());
  e->range = from(b);
  return node(e);
}

ExprPtr Parser::primary() {
  const Token& t = peek();
  uint32_t b = t.range.begin;
  switch (t.kind) {
    case Tok::Int: {
      advance();
      errno = 0;
      long long v = std::strtoll(t.text.c_str(), nullptr, 10);
      if (errno == ERANGE || v > 2147483647LL)
        fail(t, "integer literal " + t.text + " is too large (PRISM integers are 32-bit)");
      return ast::make_int(v, t.range);
    }
    case Tok::Double: {
      advance();
      // Such a literal changes the model when rounded to a double; the caller decides (exact
      // mode keeps it, double mode exits 3).
      if (ast::literal_exceeds_double(t.text)) long_literals_.push_back(t.range);
      {
        auto d = ast::make_double(std::strtod(t.text.c_str(), nullptr), t.range);
        d->name = t.text;
        return d;
      }
    }
    case Tok::String: {
      advance();
      auto e = std::make_shared<ast::Expr>();
      e->kind = ExprKind::Label;
      e->name = t.text;
      e->range = t.range;
      return e;
    }
    case Tok::LParen: {
      advance();
      ExprPtr e = expr();
      expect(Tok::RParen, "to close '('");
      return e;
    }
    case Tok::Ident: {
      const std::string& w = t.text;
      if (w == "true" || w == "false") {
        advance();
        return ast::make_bool(w == "true", t.range);
      }
      if ((w == "P" || w == "Pmin" || w == "Pmax" || w == "R" || w == "Rmin" || w == "Rmax" ||
           w == "S" || w == "E" || w == "A") &&
          (peek(1).kind == Tok::LBrack || peek(1).kind == Tok::Eq || peek(1).kind == Tok::Lt ||
           peek(1).kind == Tok::Le || peek(1).kind == Tok::Gt || peek(1).kind == Tok::Ge ||
           peek(1).kind == Tok::LBrace)) {
        const Token& head = advance();
        return prob_like(head);
      }
      if (w == "filter") {
        advance();
        expect(Tok::LParen, "after 'filter'");
        auto e = std::make_shared<ast::Expr>();
        e->kind = ExprKind::Filter;
        if (!at(Tok::Ident)) fail(peek(), "expected a filter operator (min, max, forall, ...)");
        e->name = advance().text;
        if (e->name == "+" ) e->name = "sum";
        expect(Tok::Comma, "after the filter operator");
        e->args.push_back(expr());
        if (accept(Tok::Comma)) e->args.push_back(expr());
        expect(Tok::RParen, "to close 'filter('");
        e->range = from(b);
        return node(e);
      }
      if (w == "min" || w == "max" || w == "floor" || w == "ceil" || w == "round" ||
          w == "pow" || w == "mod" || w == "log" || w == "func" ||
          (w == "multi" && peek(1).kind == Tok::LParen)) {
        advance();
        auto e = std::make_shared<ast::Expr>();
        e->kind = ExprKind::Call;
        e->name = w;
        expect(Tok::LParen, ("after '" + w + "'").c_str());
        if (w == "func") {
          if (!at(Tok::Ident)) fail(peek(), "expected a function name after 'func('");
          e->name = advance().text;
          expect(Tok::Comma, "after the function name");
        }
        do {
          e->args.push_back(expr());
        } while (accept(Tok::Comma));
        expect(Tok::RParen, ("to close '" + w + "('").c_str());
        e->range = from(b);
        return node(e);
      }
      if (reserved().count(w))
        fail(t, "unexpected keyword '" + w + "' in an expression");
      if (peek(1).kind == Tok::LParen)
        fail(t, "unknown function '" + w + "'" +
                    did_you_mean(w, {"min", "max", "floor", "ceil", "round", "pow", "mod", "log"}));
      advance();
      return ast::make_ident(w, t.range);
    }
    default:
      fail(t, "expected an expression, found " + describe(t));
  }
}

}  // namespace recur::lang::detail
