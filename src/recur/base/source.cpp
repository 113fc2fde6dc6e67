#include "recur/base/source.h"

#include <algorithm>

namespace recur {

LineCol line_col(std::string_view text, uint32_t offset) {
  LineCol lc;
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(text.size()));
  for (uint32_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++lc.line;
      lc.column = 1;
    } else {
      ++lc.column;
    }
  }
  return lc;
}

namespace {
const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "note";
  }
  return "error";
}

// Non-printable bytes are shown as '?' so that garbage input cannot garble a terminal.
std::string printable(std::string_view line) {
  std::string out;
  out.reserve(line.size());
  for (char c : line) {
    unsigned char u = static_cast<unsigned char>(c);
    out.push_back((u < 32 && c != '\t') || u == 127 ? '?' : c);
  }
  return out;
}
}  // namespace

std::string render(const SourceFile& file, const Diagnostic& d) {
  const std::string_view text = file.text;
  LineCol lc = line_col(text, d.range.begin);
  std::string out = file.name + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column) +
                    ": " + severity_name(d.severity) + ": " + d.message + "\n";
  size_t b = std::min<size_t>(d.range.begin, text.size());
  size_t line_begin = text.rfind('\n', b == 0 ? 0 : b - 1);
  line_begin = (line_begin == std::string_view::npos || b == 0) ? 0 : line_begin + 1;
  if (b > 0 && text[b - 1] == '\n') line_begin = b;
  size_t line_end = text.find('\n', line_begin);
  if (line_end == std::string_view::npos) line_end = text.size();
  std::string_view line = text.substr(line_begin, line_end - line_begin);
  if (line.size() > 200) line = line.substr(0, 200);
  out += printable(line) + "\n";
  std::string caret;
  for (size_t i = line_begin; i < b && i - line_begin < line.size(); ++i)
    caret.push_back(text[i] == '\t' ? '\t' : ' ');
  size_t width = d.range.end > d.range.begin ? d.range.end - d.range.begin : 1;
  width = std::min(width, line.size() > caret.size() ? line.size() - caret.size() : size_t{1});
  caret += "^" + std::string(width > 1 ? width - 1 : 0, '~');
  out += caret + "\n";
  return out;
}

void Diagnostics::add(Severity s, SourceRange r, std::string message) {
  size_t& count = s == Severity::Error ? errors_ : warnings_;
  if (count >= kMax) {
    // Errors always count (has_errors); only the kept ones are limited.
    if (s == Severity::Error) ++errors_;
    ++dropped_;
    return;
  }
  ++count;
  items_.push_back({s, r, std::move(message)});
}
void Diagnostics::error(SourceRange r, std::string message) {
  add(Severity::Error, r, std::move(message));
}
void Diagnostics::warning(SourceRange r, std::string message) {
  add(Severity::Warning, r, std::move(message));
}
void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items_) add(d.severity, d.range, d.message);
  dropped_ += other.dropped_;
  errors_ += other.errors_ - std::min(other.errors_, static_cast<size_t>(std::count_if(
                                          other.items_.begin(), other.items_.end(),
                                          [](const Diagnostic& d) {
                                            return d.severity == Severity::Error;
                                          })));
}
std::string Diagnostics::render_all(const SourceFile& file) const {
  std::string out;
  for (const auto& d : items_) out += render(file, d);  // at most 2 kMax scans of the file
  if (dropped_ > 0)
    out += file.name + ": error: too many errors; only the first " + std::to_string(kMax) +
           " are shown\n";
  return out;
}

}  // namespace recur
