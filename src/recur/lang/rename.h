#pragma once
// Pre-compilation AST passes: formula expansion and module renaming (PRISM's tidyUp order:
// formulas are expanded first, so a renamed module renames the variables inside formulas too).
#include <map>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/lang/ast.h"

namespace recur::lang {

/// Copy of `e` with every formula name replaced by its (expanded) body; reports cycles.
ast::ExprPtr expand_formulas(const ast::ExprPtr& e,
                             const std::map<std::string, ast::ExprPtr>& formulas,
                             Diagnostics& diags);

/// Expands formulas inside all formula bodies (in place), detecting cycles.
void expand_formula_bodies(std::map<std::string, ast::ExprPtr>& formulas,
                           const std::map<std::string, SourceRange>& where, Diagnostics& diags);

/// Replaces renamed modules (`module M2 = M1 [a=b] endmodule`) by renamed copies of their base.
void rename_modules(std::vector<ast::Module>& modules, Diagnostics& diags);

}  // namespace recur::lang
