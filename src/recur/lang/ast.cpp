#include "recur/lang/ast.h"

namespace recur::lang::ast {

const char* type_name(Type t) {
  switch (t) {
    case Type::Unknown: return "unknown";
    case Type::Bool: return "bool";
    case Type::Int: return "int";
    case Type::Double: return "double";
  }
  return "?";
}

const char* op_text(Op op) {
  switch (op) {
    case Op::Not: return "!";
    case Op::Neg: return "-";
    case Op::And: return "&";
    case Op::Or: return "|";
    case Op::Implies: return "=>";
    case Op::Iff: return "<=>";
    case Op::Eq: return "=";
    case Op::Neq: return "!=";
    case Op::Lt: return "<";
    case Op::Le: return "<=";
    case Op::Gt: return ">";
    case Op::Ge: return ">=";
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
  }
  return "?";
}

ExprPtr make_bool(bool v, SourceRange r) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Bool;
  e->bool_value = v;
  e->range = r;
  return e;
}
ExprPtr make_int(int64_t v, SourceRange r) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Int;
  e->int_value = v;
  e->range = r;
  return e;
}
ExprPtr make_double(double v, SourceRange r) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Double;
  e->double_value = v;
  e->range = r;
  return e;
}
bool literal_exceeds_double(const std::string& text) {
  // Significant digits of the mantissa: leading zeros and trailing zeros after the point do
  // not count. A double holds 15 to 17; more than 17 may be changed by rounding.
  std::string mant = text.substr(0, text.find_first_of("eE"));
  if (mant.find('.') != std::string::npos)
    while (!mant.empty() && mant.back() == '0') mant.pop_back();
  size_t digits = 0;
  bool leading = true;
  for (char ch : mant) {
    if (ch < '0' || ch > '9') continue;
    if (leading && ch == '0') continue;
    leading = false;
    ++digits;
  }
  return digits > 17;
}

ExprPtr make_ident(std::string name, SourceRange r) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Ident;
  e->name = std::move(name);
  e->range = r;
  return e;
}
ExprPtr make_unary(Op op, ExprPtr a, SourceRange r) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Unary;
  e->op = op;
  e->args = {std::move(a)};
  e->range = r;
  return e;
}
ExprPtr make_binary(Op op, ExprPtr a, ExprPtr b, SourceRange r) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Binary;
  e->op = op;
  e->args = {std::move(a), std::move(b)};
  e->range = r;
  return e;
}

ExprPtr clone(const ExprPtr& e) {
  if (!e) return nullptr;
  auto c = std::make_shared<Expr>(*e);
  for (auto& a : c->args) a = clone(a);
  c->bound = clone(e->bound);
  c->reward_index = clone(e->reward_index);
  c->time.lower = clone(e->time.lower);
  c->time.upper = clone(e->time.upper);
  return c;
}

}  // namespace recur::lang::ast
