#pragma once
// Hand-written lexer for PRISM model and property files. Comments are `//` to end of line.
// Keywords are lexed as identifiers; the parser gives them meaning by context, because the
// property language's operator letters (P, R, F, G, ...) are ordinary words elsewhere.
#include <string_view>
#include <vector>

#include "recur/base/source.h"
#include "recur/lang/token.h"

namespace recur::lang {

/// All tokens of `text`, ending with Tok::End. Bad characters become Tok::Error tokens and
/// a diagnostic in `diags`.
std::vector<Token> tokenize(std::string_view text, Diagnostics& diags);

}  // namespace recur::lang
