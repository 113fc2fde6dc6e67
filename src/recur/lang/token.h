#pragma once
// Tokens of the PRISM language (models and properties share one lexer).
#include <cstdint>
#include <string>

#include "recur/base/source.h"

namespace recur::lang {

enum class Tok : uint8_t {
  End,
  Error,
  Ident,
  Int,
  Double,
  String,  // "name" (labels, reward structure names, property names)
  // punctuation and operators
  LParen, RParen, LBrack, RBrack, LBrace, RBrace,
  Semi, Colon, Comma, Question, Prime, DotDot, Arrow,  // ->
  Plus, Minus, Star, Slash, Caret,
  Not, And, Or, Implies, Iff,                          // ! & | => <=>
  Eq, Neq, Lt, Le, Gt, Ge,
  LBraceMin,  // {"  reserved; unused
};

/// A human-readable name for error messages: "identifier", "';'".
const char* tok_name(Tok t);

struct Token {
  Tok kind = Tok::End;
  SourceRange range;
  std::string text;  // identifier name, literal spelling, or string contents
};

}  // namespace recur::lang
