#pragma once
// Source text with positions, and diagnostics rendered as `file:line:col: error: msg`,
// the offending line and a caret (ninja's Lexer::Error habit).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace recur {

struct SourceFile {
  std::string name;
  std::string text;
};

/// Byte offsets into a SourceFile's text: [begin, end).
struct SourceRange {
  uint32_t begin = 0;
  uint32_t end = 0;
};

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;
  std::string message;
};

/// Line and column (both 1-based) of a byte offset.
struct LineCol {
  uint32_t line = 1;
  uint32_t column = 1;
};
LineCol line_col(std::string_view text, uint32_t offset);

/// "file:line:col: error: message\n<line>\n<caret>\n".
std::string render(const SourceFile& file, const Diagnostic& d);

/// An ordered list of diagnostics for one source file.
class Diagnostics {
 public:
  void error(SourceRange r, std::string message);
  void warning(SourceRange r, std::string message);
  bool has_errors() const;
  const std::vector<Diagnostic>& all() const { return items_; }
  void append(const Diagnostics& other);
  /// All diagnostics rendered against `file`, in order.
  std::string render_all(const SourceFile& file) const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace recur
