#include "recur/lang/lexer.h"

#include <cctype>

namespace recur::lang {

const char* tok_name(Tok t) {
  switch (t) {
    case Tok::End: return "end of file";
    case Tok::Error: return "invalid character";
    case Tok::Ident: return "identifier";
    case Tok::Int: return "integer";
    case Tok::Double: return "number";
    case Tok::String: return "string";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBrack: return "'['";
    case Tok::RBrack: return "']'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::Semi: return "';'";
    case Tok::Colon: return "':'";
    case Tok::Comma: return "','";
    case Tok::Question: return "'?'";
    case Tok::Prime: return "'''";
    case Tok::DotDot: return "'..'";
    case Tok::Arrow: return "'->'";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Caret: return "'^'";
    case Tok::Not: return "'!'";
    case Tok::And: return "'&'";
    case Tok::Or: return "'|'";
    case Tok::Implies: return "'=>'";
    case Tok::Iff: return "'<=>'";
    case Tok::Eq: return "'='";
    case Tok::Neq: return "'!='";
    case Tok::Lt: return "'<'";
    case Tok::Le: return "'<='";
    case Tok::Gt: return "'>'";
    case Tok::Ge: return "'>='";
    case Tok::LBraceMin: return "'{'";
  }
  return "token";
}

std::vector<Token> tokenize(std::string_view s, Diagnostics& diags) {
  std::vector<Token> out;
  size_t i = 0;
  const size_t n = s.size();
  auto push = [&](Tok k, size_t b, size_t e, std::string text = {}) {
    out.push_back({k, {static_cast<uint32_t>(b), static_cast<uint32_t>(e)}, std::move(text)});
  };
  while (i < n) {
    char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && s[i + 1] == '/') {
      while (i < n && s[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && s[i + 1] == '*') {  // PRISM also accepts block comments
      size_t b = i;
      i += 2;
      while (i + 1 < n && !(s[i] == '*' && s[i + 1] == '/')) ++i;
      if (i + 1 >= n) {
        diags.error({static_cast<uint32_t>(b), static_cast<uint32_t>(b + 2)},
                    "unterminated comment");
        i = n;
      } else {
        i += 2;
      }
      continue;
    }
    size_t b = i;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < n && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
      push(Tok::Ident, b, i, std::string(s.substr(b, i - b)));
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      bool is_double = false;
      while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
      if (i < n && s[i] == '.' && !(i + 1 < n && s[i + 1] == '.')) {
        is_double = true;
        ++i;
        while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
      }
      if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        size_t j = i + 1;
        if (j < n && (s[j] == '+' || s[j] == '-')) ++j;
        if (j < n && std::isdigit(static_cast<unsigned char>(s[j]))) {
          is_double = true;
          i = j;
          while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        }
      }
      push(is_double ? Tok::Double : Tok::Int, b, i, std::string(s.substr(b, i - b)));
      continue;
    }
    if (c == '"') {
      ++i;
      while (i < n && s[i] != '"' && s[i] != '\n') ++i;
      if (i >= n || s[i] != '"') {
        diags.error({static_cast<uint32_t>(b), static_cast<uint32_t>(i)}, "unterminated string");
        push(Tok::Error, b, i);
        continue;
      }
      push(Tok::String, b, i + 1, std::string(s.substr(b + 1, i - b - 1)));
      ++i;
      continue;
    }
    auto two = [&](char a, char bb) { return c == a && i + 1 < n && s[i + 1] == bb; };
    Tok k = Tok::Error;
    size_t len = 1;
    if (s.substr(i, 3) == "<=>") {
      k = Tok::Iff;
      len = 3;
    } else if (two('=', '>')) {
      k = Tok::Implies;
      len = 2;
    } else if (two('-', '>')) {
      k = Tok::Arrow;
      len = 2;
    } else if (two('!', '=')) {
      k = Tok::Neq;
      len = 2;
    } else if (two('<', '=')) {
      k = Tok::Le;
      len = 2;
    } else if (two('>', '=')) {
      k = Tok::Ge;
      len = 2;
    } else if (two('.', '.')) {
      k = Tok::DotDot;
      len = 2;
    } else {
      switch (c) {
        case '(': k = Tok::LParen; break;
        case ')': k = Tok::RParen; break;
        case '[': k = Tok::LBrack; break;
        case ']': k = Tok::RBrack; break;
        case '{': k = Tok::LBrace; break;
        case '}': k = Tok::RBrace; break;
        case ';': k = Tok::Semi; break;
        case ':': k = Tok::Colon; break;
        case ',': k = Tok::Comma; break;
        case '?': k = Tok::Question; break;
        case '\'': k = Tok::Prime; break;
        case '+': k = Tok::Plus; break;
        case '-': k = Tok::Minus; break;
        case '*': k = Tok::Star; break;
        case '/': k = Tok::Slash; break;
        case '^': k = Tok::Caret; break;
        case '!': k = Tok::Not; break;
        case '&': k = Tok::And; break;
        case '|': k = Tok::Or; break;
        case '=': k = Tok::Eq; break;
        case '<': k = Tok::Lt; break;
        case '>': k = Tok::Gt; break;
        default: break;
      }
    }
    if (k == Tok::Error) {
      // Swallow a run of bad bytes (e.g. binary garbage) as one error.
      while (i < n && !std::isprint(static_cast<unsigned char>(s[i])) && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i == b) ++i;
      diags.error({static_cast<uint32_t>(b), static_cast<uint32_t>(i)},
                  std::isprint(static_cast<unsigned char>(c))
                      ? std::string("unexpected character '") + c + "'"
                      : "unexpected non-printable byte in input");
      push(Tok::Error, b, i);
      continue;
    }
    i += len;
    push(k, b, i, std::string(s.substr(b, len)));
  }
  push(Tok::End, n, n);
  return out;
}

}  // namespace recur::lang
