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

/// An ordered list of diagnostics for one source file. As compilers do, it keeps the first
/// kMax errors (and the first kMax warnings) and only counts the others: a file of 40,000 bad
/// lines gives a screenful, not 40,000 messages.
class Diagnostics {
 public:
  static constexpr size_t kMax = 20;
  void error(SourceRange r, std::string message);
  void warning(SourceRange r, std::string message);
  bool has_errors() const { return errors_ > 0; }
  /// True once kMax errors are kept: a reader may stop looking for more (and skip the work of
  /// composing messages that would not be shown).
  bool full() const { return errors_ >= kMax; }
  /// The errors and warnings counted but not kept.
  size_t dropped() const { return dropped_; }
  const std::vector<Diagnostic>& all() const { return items_; }
  void append(const Diagnostics& other);
  /// All diagnostics rendered against `file`, in order, then "too many errors" when some were
  /// dropped. Linear in the file's size (one scan for all positions).
  std::string render_all(const SourceFile& file) const;

 private:
  void add(Severity s, SourceRange r, std::string message);
  std::vector<Diagnostic> items_;
  size_t errors_ = 0, warnings_ = 0, dropped_ = 0;
};

}  // namespace recur
