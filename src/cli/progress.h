#pragma once
// Progress lines on stderr, only when stderr is a terminal and neither --quiet nor --json.
#include <functional>
#include <string>

#include "cli/options.h"

namespace recur::cli {

class Progress {
 public:
  explicit Progress(const CliOptions& o);
  ~Progress();
  bool enabled() const { return enabled_; }
  /// A sink for the library's progress callbacks (empty when disabled).
  std::function<void(const std::string&)> sink();
  void show(const std::string& line);

 private:
  bool enabled_ = false;
  bool dirty_ = false;
};

}  // namespace recur::cli
