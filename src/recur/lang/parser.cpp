#include "recur/lang/parser.h"

#include <cerrno>
#include <cstdlib>
#include <set>

#include "recur/base/error.h"
#include "recur/lang/lexer.h"

namespace recur::lang {

namespace {

using ast::ExprKind;
using ast::ExprPtr;
using ast::Op;

// Words that cannot be identifiers (PRISM's reserved keywords).
const std::set<std::string>& reserved() {
  static const std::set<std::string> words = {
      "A", "bool", "clock", "const", "ctmc", "C", "double", "dtmc", "E", "endinit",
      "endinvariant", "endmodule", "endobservables", "endrewards", "endsystem", "false",
      "formula", "filter", "func", "F", "global", "G", "init", "invariant", "I", "int", "label",
      "max", "mdp", "min", "module", "X", "nondeterministic", "observable", "observables", "of",
      "Pmax", "Pmin", "P", "pomdp", "popta", "probabilistic", "prob", "pta", "rate", "rewards",
      "Rmax", "Rmin", "R", "S", "stochastic", "system", "true", "U", "W"};
  return words;
}

struct Recover {};  // thrown inside the parser only, caught at the next resync point

class Parser {
 public:
  Parser(const SourceFile& f, Diagnostics& d) : file_(f), diags_(d) {
    toks_ = tokenize(f.text, diags_);
  }

  ast::Program program();
  ast::PropertiesFile properties();
  ExprPtr single_expression();

 private:
  const Token& peek(size_t k = 0) const { return toks_[std::min(pos_ + k, toks_.size() - 1)]; }
  bool at(Tok k) const { return peek().kind == k; }
  bool at_word(const char* w, size_t k = 0) const {
    return peek(k).kind == Tok::Ident && peek(k).text == w;
  }
  const Token& advance() {
    const Token& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool accept(Tok k) {
    if (!at(k)) return false;
    advance();
    return true;
  }
  bool accept_word(const char* w) {
    if (!at_word(w)) return false;
    advance();
    return true;
  }
  [[noreturn]] void fail(const Token& t, const std::string& msg) {
    diags_.error(t.range.end > t.range.begin ? t.range : SourceRange{t.range.begin, t.range.begin + 1},
                 msg);
    throw Recover{};
  }
  std::string describe(const Token& t) const {
    if (t.kind == Tok::End) return "end of file";
    if (t.kind == Tok::Ident) return "'" + t.text + "'";
    return tok_name(t.kind) == std::string("invalid character") ? "invalid input"
                                                                 : std::string(tok_name(t.kind));
  }
  const Token& expect(Tok k, const char* context) {
    if (!at(k))
      fail(peek(), std::string("expected ") + tok_name(k) + " " + context + ", found " +
                       describe(peek()));
    return advance();
  }
  void expect_word(const char* w, const char* context) {
    if (!at_word(w))
      fail(peek(), std::string("expected '") + w + "' " + context + ", found " + describe(peek()));
    advance();
  }
  std::string identifier(const char* what) {
    if (!at(Tok::Ident)) fail(peek(), std::string("expected ") + what + ", found " + describe(peek()));
    if (reserved().count(peek().text))
      fail(peek(), "'" + peek().text + "' is a reserved word and cannot be used as " + what);
    return advance().text;
  }
  SourceRange from(uint32_t begin) const {
    uint32_t end = pos_ > 0 ? toks_[pos_ - 1].range.end : begin;
    return {begin, std::max(begin, end)};
  }
  // Skip to just after the next ';' (or stop before a block keyword).
  void resync(std::initializer_list<const char*> stops) {
    while (!at(Tok::End)) {
      if (accept(Tok::Semi)) return;
      for (const char* s : stops)
        if (at_word(s)) return;
      advance();
    }
  }

  // Deeply nested input (((((... or a chain of 10^5 '+') would overflow the stack of every
  // recursive pass after the parser (and of the AST's destructor), so both the parser's own
  // recursion and the depth of the tree it builds are limited.
  // A parenthesis level passes about 7 guarded calls (expr, temporal_unary, ite, implies,
  // not_expr, unary_minus, negation), so 4000 guarded calls allow some 570 open parentheses.
  static constexpr uint32_t kMaxDepth = 1000;
  static constexpr uint32_t kMaxNesting = 4000;
  struct Nest {
    Parser& p;
    explicit Nest(Parser& parser) : p(parser) {
      if (++p.nesting_ > kMaxNesting) {
        --p.nesting_;
        p.fail(p.peek(), "expression nested too deeply");
      }
    }
    ~Nest() { --p.nesting_; }
  };
  // Sets the depth of a new composite node from its children and enforces the limit.
  ExprPtr node(ExprPtr e) {
    uint32_t d = 0;
    for (const auto& a : e->args) if (a) d = std::max(d, a->depth);
    for (const auto* c : {&e->time.lower, &e->time.upper, &e->bound, &e->reward_index})
      if (*c) d = std::max(d, (*c)->depth);
    e->depth = d + 1;
    if (e->depth > kMaxDepth) {
      diags_.error(e->range, "expression nested more than " + std::to_string(kMaxDepth) +
                                 " levels deep");
      throw Recover{};
    }
    return e;
  }
  // The range is taken here, after the operands are parsed: as an argument next to them,
  // from(begin) may be evaluated first and end the range at the operator.
  ExprPtr binary(Op op, ExprPtr a, ExprPtr b, uint32_t begin) {
    return node(ast::make_binary(op, std::move(a), std::move(b), from(begin)));
  }
  ExprPtr unary(Op op, ExprPtr a, uint32_t begin) {
    return node(ast::make_unary(op, std::move(a), from(begin)));
  }

  // "R" followed by =?, a bound, {"name"}, [ or min/max is the reward operator, not release.
  bool starts_reward_operator(size_t k) const {
    Tok t = peek(k).kind;
    return t == Tok::Eq || t == Tok::Lt || t == Tok::Le || t == Tok::Gt || t == Tok::Ge ||
           t == Tok::LBrace || t == Tok::LBrack ||
           (t == Tok::Ident && (peek(k).text == "min" || peek(k).text == "max"));
  }

  // True if the current token is on the line where the previous one ends (properties may be
  // separated by new lines alone, so "]\nR=? [..]" starts a new property).
  bool same_line_as_previous() const {
    if (pos_ == 0) return true;
    uint32_t a = toks_[pos_ - 1].range.end, b = peek().range.begin;
    return file_.text.find('\n', a) >= b;
  }

  // Declarations.
  ast::Type type_keyword();
  void constant(std::vector<ast::ConstDecl>& out);
  ast::VarDecl variable();
  ast::Module module();
  ast::Command command();
  ast::Update update();
  ast::RewardStruct reward_struct();

  // Expressions, lowest precedence first.
  ExprPtr expr() {
    Nest n(*this);
    return temporal_binary();
  }
  ExprPtr temporal_binary();
  ExprPtr temporal_unary();
  ExprPtr ite();
  ExprPtr implies();
  ExprPtr iff();
  ExprPtr or_expr();
  ExprPtr and_expr();
  ExprPtr not_expr();
  ExprPtr equality();
  ExprPtr relational();
  ExprPtr additive();
  ExprPtr multiplicative();
  ExprPtr unary_minus();
  ExprPtr negation();
  ExprPtr primary();
  ExprPtr prob_like(const Token& head);
  ExprPtr time_bound_value();
  void time_bound(ast::TimeBound& tb, bool allow_range);

  const SourceFile& file_;
  Diagnostics& diags_;
  std::vector<Token> toks_;
  size_t pos_ = 0;
  uint32_t nesting_ = 0;
};

ast::Type Parser::type_keyword() {
  if (accept_word("int")) return ast::Type::Int;
  if (accept_word("double")) return ast::Type::Double;
  if (accept_word("bool")) return ast::Type::Bool;
  return ast::Type::Int;
}

void Parser::constant(std::vector<ast::ConstDecl>& out) {
  uint32_t b = peek().range.begin;
  expect_word("const", "");
  ast::ConstDecl c;
  c.type = type_keyword();
  c.name = identifier("a constant name");
  if (accept(Tok::Eq)) c.value = expr();
  expect(Tok::Semi, "after a constant declaration");
  c.range = from(b);
  out.push_back(std::move(c));
}

ast::VarDecl Parser::variable() {
  uint32_t b = peek().range.begin;
  ast::VarDecl v;
  v.name = identifier("a variable name");
  expect(Tok::Colon, "after the variable name");
  if (accept(Tok::LBrack)) {
    v.type = ast::Type::Int;
    v.low = expr();
    expect(Tok::DotDot, "in a variable range [low..high]");
    v.high = expr();
    expect(Tok::RBrack, "to close the variable range");
  } else if (accept_word("bool")) {
    v.type = ast::Type::Bool;
  } else if (accept_word("int")) {
    v.type = ast::Type::Int;
    v.unbounded = true;
  } else if (accept_word("clock")) {
    v.clock = true;
  } else {
    fail(peek(), "expected a variable type ('[low..high]' or 'bool'), found " + describe(peek()));
  }
  if (accept_word("init")) v.init = expr();
  expect(Tok::Semi, "after a variable declaration");
  v.range = from(b);
  return v;
}

ast::Update Parser::update() {
  uint32_t b = peek().range.begin;
  ast::Update u;
  if (at_word("true")) {
    advance();
    u.range = from(b);
    return u;
  }
  do {
    uint32_t ab = peek().range.begin;
    expect(Tok::LParen, "before an assignment (x'=...)");
    ast::Assignment a;
    a.var = identifier("a variable name");
    expect(Tok::Prime, "after the updated variable");
    expect(Tok::Eq, "in an assignment");
    a.value = expr();
    expect(Tok::RParen, "after an assignment");
    a.range = from(ab);
    u.assignments.push_back(std::move(a));
  } while (accept(Tok::And));
  u.range = from(b);
  return u;
}

ast::Command Parser::command() {
  uint32_t b = peek().range.begin;
  ast::Command c;
  expect(Tok::LBrack, "to start a command");
  if (at(Tok::Ident)) {
    c.action_range = peek().range;
    c.action = identifier("an action name");
  }
  expect(Tok::RBrack, "after the action label");
  c.guard = expr();
  expect(Tok::Arrow, "after the guard");
  // Either a single update with probability 1, or `p : u + q : v ...`.
  do {
    size_t save = pos_;
    size_t ndiags = diags_.all().size();
    ast::Update u;
    bool has_prob = false;
    if (!(at(Tok::LParen) && peek(1).kind == Tok::Ident && peek(2).kind == Tok::Prime) &&
        !(at_word("true") && (peek(1).kind == Tok::Semi || peek(1).kind == Tok::Plus))) {
      ExprPtr p = expr();
      if (accept(Tok::Colon)) {
        has_prob = true;
        u = update();
        u.prob = p;
      } else {
        (void)save;
        (void)ndiags;
        fail(peek(), "expected ':' after an update probability, found " + describe(peek()));
      }
    }
    if (!has_prob) u = update();
    c.updates.push_back(std::move(u));
  } while (accept(Tok::Plus));
  expect(Tok::Semi, "after a command");
  c.range = from(b);
  return c;
}

ast::Module Parser::module() {
  uint32_t b = peek().range.begin;
  expect_word("module", "");
  ast::Module m;
  m.name = identifier("a module name");
  if (accept(Tok::Eq)) {
    m.rename_of = identifier("the name of the module to rename");
    expect(Tok::LBrack, "to start the renaming list");
    do {
      uint32_t rb = peek().range.begin;
      std::string a = identifier("a name to rename");
      expect(Tok::Eq, "in a renaming a=b");
      std::string bname = identifier("the new name");
      m.renames.emplace_back(a, bname);
      m.rename_ranges.push_back(from(rb));
    } while (accept(Tok::Comma));
    expect(Tok::RBrack, "to close the renaming list");
    expect_word("endmodule", "to close the renamed module");
    m.range = from(b);
    return m;
  }
  while (!at_word("endmodule")) {
    if (at(Tok::End)) fail(peek(), "module '" + m.name + "' is not closed: expected 'endmodule'");
    if (at_word("module") || at_word("rewards") || at_word("endrewards"))
      fail(peek(), "module '" + m.name + "' is not closed: expected 'endmodule' before '" +
                       peek().text + "'");
    try {
      if (at(Tok::LBrack))
        m.commands.push_back(command());
      else
        m.vars.push_back(variable());
    } catch (Recover&) {
      resync({"endmodule", "module", "rewards"});
    }
  }
  expect_word("endmodule", "");
  m.range = from(b);
  return m;
}

ast::RewardStruct Parser::reward_struct() {
  uint32_t b = peek().range.begin;
  expect_word("rewards", "");
  ast::RewardStruct r;
  if (at(Tok::String)) r.name = advance().text;
  while (!at_word("endrewards")) {
    if (at(Tok::End) || at_word("module") || at_word("rewards"))
      fail(peek(), "reward structure is not closed: expected 'endrewards'");
    try {
      uint32_t ib = peek().range.begin;
      ast::RewardItem item;
      if (accept(Tok::LBrack)) {
        item.transition = true;
        if (at(Tok::Ident)) item.action = identifier("an action name");
        expect(Tok::RBrack, "after the action of a transition reward");
      }
      item.guard = expr();
      expect(Tok::Colon, "between the guard and the reward");
      item.value = expr();
      expect(Tok::Semi, "after a reward item");
      item.range = from(ib);
      r.items.push_back(std::move(item));
    } catch (Recover&) {
      resync({"endrewards", "module", "rewards"});
    }
  }
  expect_word("endrewards", "");
  r.range = from(b);
  return r;
}

ast::Program Parser::program() {
  ast::Program p;
  while (!at(Tok::End)) {
    size_t start = pos_;
    try {
      const Token& t = peek();
      if (t.kind != Tok::Ident) fail(t, "expected a declaration, found " + describe(t));
      const std::string& w = t.text;
      if (w == "dtmc" || w == "probabilistic" || w == "mdp" || w == "nondeterministic" ||
          w == "pomdp" || w == "ctmc" || w == "stochastic" || w == "pta" || w == "popta" ||
          w == "ipomdp" || w == "imdp" || w == "idtmc") {
        if (p.type != ast::ModelType::Unspecified) fail(t, "the model type is given twice");
        p.type_range = t.range;
        if (w == "dtmc" || w == "probabilistic") p.type = ast::ModelType::Dtmc;
        else if (w == "mdp" || w == "nondeterministic") p.type = ast::ModelType::Mdp;
        else if (w == "pomdp") p.type = ast::ModelType::Pomdp;
        else if (w == "ctmc" || w == "stochastic") p.type = ast::ModelType::Ctmc;
        else p.type = ast::ModelType::Pta;
        advance();
      } else if (w == "const") {
        constant(p.constants);
      } else if (w == "formula") {
        uint32_t b = t.range.begin;
        advance();
        ast::FormulaDecl f;
        f.name = identifier("a formula name");
        expect(Tok::Eq, "after the formula name");
        f.value = expr();
        expect(Tok::Semi, "after a formula");
        f.range = from(b);
        p.formulas.push_back(std::move(f));
      } else if (w == "label") {
        uint32_t b = t.range.begin;
        advance();
        ast::LabelDecl l;
        l.name = expect(Tok::String, "after 'label'").text;
        expect(Tok::Eq, "after the label name");
        l.value = expr();
        expect(Tok::Semi, "after a label");
        l.range = from(b);
        p.labels.push_back(std::move(l));
      } else if (w == "global") {
        advance();
        p.globals.push_back(variable());
      } else if (w == "module") {
        p.modules.push_back(module());
      } else if (w == "rewards") {
        p.rewards.push_back(reward_struct());
      } else if (w == "init") {
        uint32_t b = t.range.begin;
        advance();
        if (p.init) fail(t, "a second 'init ... endinit' block");
        p.init = expr();
        expect_word("endinit", "to close the init block");
        p.init_range = from(b);
      } else if (w == "observables") {
        advance();
        p.has_observables = true;
        do {
          ast::Observable o;
          o.range = peek().range;
          o.name = identifier("an observable variable");
          p.observables.push_back(std::move(o));
        } while (accept(Tok::Comma));
        expect_word("endobservables", "to close the observables list");
      } else if (w == "observable") {
        uint32_t b = t.range.begin;
        advance();
        p.has_observables = true;
        ast::Observable o;
        o.name = expect(Tok::String, "after 'observable'").text;
        expect(Tok::Eq, "after the observable name");
        o.value = expr();
        expect(Tok::Semi, "after an observable");
        o.range = from(b);
        p.observables.push_back(std::move(o));
      } else if (w == "system") {
        p.has_system = true;
        uint32_t b = t.range.begin;
        while (!at(Tok::End) && !at_word("endsystem")) advance();
        expect_word("endsystem", "to close the system block");
        p.system_range = from(b);
      } else {
        fail(t, "expected a declaration (module, const, formula, label, rewards, init, ...), "
                "found " + describe(t));
      }
    } catch (Recover&) {
      // An error at a declaration keyword itself (a second "mdp") would otherwise resync to
      // that same keyword forever.
      if (pos_ == start) advance();
      resync({"module", "const", "formula", "label", "rewards", "global", "init", "dtmc", "mdp",
              "pomdp", "observables"});
    }
  }
  return p;
}

// ---------------------------------------------------------------- expressions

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
      {
        // recur computes in doubles; rounding a literal that needs more digits would silently
        // change the model (PRISM's -exact mode keeps it as a rational).
        size_t digits = 0;
        bool leading = true;
        for (char ch : t.text) {
          if (ch == 'e' || ch == 'E') break;
          if (ch < '0' || ch > '9') continue;
          if (leading && ch == '0') continue;
          leading = false;
          ++digits;
        }
        std::string mant = t.text.substr(0, t.text.find_first_of("eE"));
        while (mant.size() > 1 && mant.back() == '0' && mant.find('.') != std::string::npos) {
          mant.pop_back();
          if (digits) --digits;
        }
        if (digits > 17)
          throw Error::unsupported("the decimal literal " + t.text +
                                   " has more digits than a double holds (exact arithmetic, "
                                   "PRISM's -exact mode)");
      }
      return ast::make_double(std::strtod(t.text.c_str(), nullptr), t.range);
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
      advance();
      return ast::make_ident(w, t.range);
    }
    default:
      fail(t, "expected an expression, found " + describe(t));
  }
}

ast::PropertiesFile Parser::properties() {
  ast::PropertiesFile pf;
  while (!at(Tok::End)) {
    try {
      if (accept(Tok::Semi)) continue;
      if (at_word("const")) {
        constant(pf.constants);
        continue;
      }
      if (at_word("label")) {
        uint32_t b = peek().range.begin;
        advance();
        ast::LabelDecl l;
        l.name = expect(Tok::String, "after 'label'").text;
        expect(Tok::Eq, "after the label name");
        l.value = expr();
        accept(Tok::Semi);
        l.range = from(b);
        pf.labels.push_back(std::move(l));
        continue;
      }
      if (at_word("formula")) {
        uint32_t b = peek().range.begin;
        advance();
        ast::FormulaDecl f;
        f.name = identifier("a formula name");
        expect(Tok::Eq, "after the formula name");
        f.value = expr();
        accept(Tok::Semi);
        f.range = from(b);
        pf.formulas.push_back(std::move(f));
        continue;
      }
      uint32_t b = peek().range.begin;
      ast::Property p;
      uint32_t text_begin = b;
      if (at(Tok::String) && peek(1).kind == Tok::Colon) {
        p.name = advance().text;
        advance();
        text_begin = peek().range.begin;  // the text is the formula alone, without "name":
      }
      p.expr = expr();
      p.range = from(b);
      p.text = file_.text.substr(text_begin, p.range.end - std::min(text_begin, p.range.end));
      if (!at(Tok::End) && !accept(Tok::Semi)) {
        // Properties may be separated by newlines alone; the next one must start on a new line.
        uint32_t prev_end = toks_[pos_ - 1].range.end;
        bool newline = file_.text.find('\n', prev_end) < peek().range.begin;
        if (!newline) fail(peek(), "expected ';' or a new line after a property, found " + describe(peek()));
      }
      pf.properties.push_back(std::move(p));
    } catch (Recover&) {
      resync({});
    }
  }
  return pf;
}

ExprPtr Parser::single_expression() {
  ExprPtr e = expr();
  accept(Tok::Semi);
  if (!at(Tok::End)) fail(peek(), "unexpected " + describe(peek()) + " after the expression");
  return e;
}

}  // namespace

ParseResult<ast::Program> parse_program(const SourceFile& file) {
  ParseResult<ast::Program> r;
  Parser p(file, r.diags);
  ast::Program prog = p.program();
  if (!r.diags.has_errors()) r.value = std::move(prog);
  return r;
}

ParseResult<ast::PropertiesFile> parse_properties(const SourceFile& file) {
  ParseResult<ast::PropertiesFile> r;
  Parser p(file, r.diags);
  ast::PropertiesFile pf = p.properties();
  if (!r.diags.has_errors()) r.value = std::move(pf);
  return r;
}

ParseResult<ast::ExprPtr> parse_expression(const SourceFile& file) {
  ParseResult<ast::ExprPtr> r;
  Parser p(file, r.diags);
  try {
    ast::ExprPtr e = p.single_expression();
    if (!r.diags.has_errors()) r.value = e;
  } catch (Recover&) {
  }
  return r;
}

}  // namespace recur::lang
