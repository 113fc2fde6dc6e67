#include "recur/base/csv.h"

namespace recur {

namespace {

bool formula_lead(char c) {
  return c == '=' || c == '+' || c == '-' || c == '@' || c == '\t' || c == '\r' || c == '\'';
}

}  // namespace

bool csv_needs_guard(const std::string& text) { return !text.empty() && formula_lead(text[0]); }

std::string csv_text(const std::string& text) {
  std::string cell = csv_needs_guard(text) ? "'" + text : text;
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_text_value(const std::string& cell) {
  if (cell.size() >= 2 && cell[0] == '\'' && formula_lead(cell[1])) return cell.substr(1);
  return cell;
}

}  // namespace recur
