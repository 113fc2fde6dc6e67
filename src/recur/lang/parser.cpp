#include "recur/lang/parser.h"

#include <cerrno>
#include <cstdlib>
#include <set>

#include "recur/base/error.h"
#include "recur/lang/lexer.h"
#include "recur/lang/parser_impl.h"

namespace recur::lang {

namespace detail {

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

}  // namespace detail

using detail::Parser;
using detail::Recover;

ParseResult<ast::Program> parse_program(const SourceFile& file) {
  ParseResult<ast::Program> r;
  Parser p(file, r.diags);
  ast::Program prog = p.program();
  prog.long_literals = p.long_literals();
  if (!r.diags.has_errors()) r.value = std::move(prog);
  return r;
}

ParseResult<ast::PropertiesFile> parse_properties(const SourceFile& file) {
  ParseResult<ast::PropertiesFile> r;
  Parser p(file, r.diags);
  ast::PropertiesFile pf = p.properties();
  pf.long_literals = p.long_literals();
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
