#pragma once
// Recursive-descent parser for PRISM model files, properties files and single expressions.
// It never throws on bad input: errors go to the Diagnostics and the parser resynchronises
// at ';', 'endmodule' and 'endrewards', so one run reports several errors.
#include <optional>

#include "recur/base/source.h"
#include "recur/lang/ast.h"

namespace recur::lang {

template <typename T>
struct ParseResult {
  std::optional<T> value;  // empty when there were errors
  Diagnostics diags;
};

ParseResult<ast::Program> parse_program(const SourceFile& file);
ParseResult<ast::PropertiesFile> parse_properties(const SourceFile& file);
/// One expression (property syntax allowed), e.g. a --prop argument.
ParseResult<ast::ExprPtr> parse_expression(const SourceFile& file);

}  // namespace recur::lang
