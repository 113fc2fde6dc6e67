#pragma once
// Per-state values of a property sub-formula, and the solver-free operations over them.
#include <functional>
#include <string>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/base/source.h"
#include "recur/lang/ast.h"
#include "recur/logic/result.h"

namespace recur::logic {

struct Values {
  lang::ast::Type type = lang::ast::Type::Double;
  std::vector<double> v;  // bools as 0/1
  bool is_bounds = false;  // POMDP result: only at the initial state
  Bounds bounds;
  // Certified per-state bounds of a numeric v (sound solves); empty when none.
  std::vector<double> lower, upper;
};

/// Reports an error in the property at a range; never returns (throws).
using ErrorFn = std::function<void(SourceRange, const std::string&)>;

Values bool_values(const Bitset& b);
Bitset to_set(const Values& v);
Values numbers(std::vector<double> x);
/// x op bound for op in <, <=, >, >=.
bool compare(double x, lang::ast::Op op, double bound);

/// filter(op, prop, states) over n states (PRISM's filter operators).
Values apply_filter(const lang::ast::Expr& e, const Values& prop, const Bitset& states, uint32_t n,
                    const ErrorFn& error);
/// Unary, binary, ?: and function nodes applied state by state to evaluated operands.
Values combine_pointwise(const lang::ast::Expr& e, const std::vector<Values>& args, uint32_t n,
                         const ErrorFn& error);

}  // namespace recur::logic
