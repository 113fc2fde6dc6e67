#pragma once
// Helpers for the lang tests: inline PRISM text in, rendered diagnostics or values out.
#include <optional>
#include <string>

#include "recur/lang/compiled_expr.h"
#include "recur/lang/program.h"

namespace recur::lang::test {

/// Parses and checks `text` as "m.prism"; returns every rendered diagnostic ("" if none).
std::string model_errors(const std::string& text, const ConstantOverrides& consts = {});

/// Parses only; returns the rendered parse diagnostics.
std::string parse_errors(const std::string& text);

/// Parses and checks `text`; fails the test if there is an error.
std::shared_ptr<const CheckedProgram> checked(const std::string& text,
                                              const ConstantOverrides& consts = {});

/// Evaluates a closed expression; on error returns the rendered diagnostic in `error`.
std::optional<Value> eval_text(const std::string& expr, std::string* error = nullptr);

/// The type of an expression over variables i (int) and b (bool), or the error text.
std::string type_of(const std::string& expr);

}  // namespace recur::lang::test
