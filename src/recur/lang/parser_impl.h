#pragma once
// The parser's internals, shared by its two source files (declarations in parser.cpp,
// expressions in expression_parser.cpp). Not part of the lang layer's interface.
#include <set>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/lang/ast.h"
#include "recur/lang/lexer.h"
#include "recur/lang/token.h"

namespace recur::lang::detail {

using ast::ExprKind;
using ast::ExprPtr;
using ast::Op;

// Words that cannot be identifiers (PRISM's reserved keywords).
/// PRISM's reserved keywords: never identifiers.
const std::set<std::string>& reserved();

struct Recover {};  // thrown inside the parser only, caught at the next resync point

class Parser {
 public:
  const std::vector<SourceRange>& long_literals() const { return long_literals_; }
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
  std::vector<SourceRange> long_literals_;  // decimal literals a double cannot hold
  std::vector<Token> toks_;
  size_t pos_ = 0;
  uint32_t nesting_ = 0;
};


}  // namespace recur::lang::detail
