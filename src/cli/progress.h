#pragma once
// Progress lines on stderr. By default only when stderr is a terminal (one line, rewritten in
// place) and neither --quiet nor --json; --progress forces them when stderr is a file or a
// pipe (a long run under a script), as plain lines "recur: ...". --quiet always silences
// them; stdout (the --json document) never carries them.
#include <chrono>
#include <functional>
#include <string>

#include "cli/options.h"

namespace recur::cli {

class Progress {
 public:
  explicit Progress(const CliOptions& o);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  bool enabled() const { return enabled_; }
  /// A sink for the library's progress callbacks (empty when disabled).
  std::function<void(const std::string&)> sink();
  void show(const std::string& line);

 private:
  bool enabled_ = false;
  bool terminal_ = false;  ///< rewrite one line in place; else append plain lines
  bool dirty_ = false;
  /// Plain lines: the last one written, by its kind (the text before its first digit) and
  /// when, so that a counter ticking many times a second ("grid: value iteration 1000 ...")
  /// writes at most one line a second, while every new phase is written at once.
  std::string last_kind_;
  std::chrono::steady_clock::time_point last_time_{};
};

}  // namespace recur::cli
