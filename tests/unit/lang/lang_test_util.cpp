#include "lang_test_util.h"

#include <gtest/gtest.h>

#include "recur/lang/compile.h"
#include "recur/lang/parser.h"

namespace recur::lang::test {

std::string model_errors(const std::string& text, const ConstantOverrides& consts) {
  SourceFile f{"m.prism", text};
  auto p = parse_program(f);
  if (!p.value) return p.diags.render_all(f);
  auto c = check_program(*p.value, f, consts);
  return c.diags.render_all(f);
}

std::string parse_errors(const std::string& text) {
  SourceFile f{"m.prism", text};
  return parse_program(f).diags.render_all(f);
}

std::shared_ptr<const CheckedProgram> checked(const std::string& text,
                                              const ConstantOverrides& consts) {
  SourceFile f{"m.prism", text};
  auto p = parse_program(f);
  EXPECT_TRUE(p.value) << p.diags.render_all(f);
  if (!p.value) return nullptr;
  auto c = check_program(*p.value, f, consts);
  EXPECT_TRUE(c.value) << c.diags.render_all(f);
  return c.value;
}

std::optional<Value> eval_text(const std::string& expr, std::string* error) {
  SourceFile f{"e", expr};
  auto p = parse_expression(f);
  if (!p.value) {
    if (error) *error = p.diags.render_all(f);
    return std::nullopt;
  }
  std::map<std::string, Value> consts;
  Scope s;
  s.constants = &consts;
  Diagnostics d;
  auto v = evaluate_constant(*p.value, s, d);
  if (error) *error = d.render_all(f);
  return v;
}

std::string type_of(const std::string& expr) {
  SourceFile f{"e", expr};
  auto p = parse_expression(f);
  if (!p.value) return p.diags.render_all(f);
  std::map<std::string, VariableRef> vars{{"i", {0, ast::Type::Int}}, {"b", {1, ast::Type::Bool}}};
  Scope s;
  s.variables = &vars;
  Diagnostics d;
  auto c = compile(*p.value, s, d);
  if (!c) return d.render_all(f);
  return ast::type_name(c->type());
}

}  // namespace recur::lang::test
