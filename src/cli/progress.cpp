#include "cli/progress.h"

#include <unistd.h>

#include <iostream>

namespace recur::cli {

Progress::Progress(const CliOptions& o) : enabled_(!o.quiet && !o.json && ::isatty(2)) {}

Progress::~Progress() {
  if (dirty_) std::cerr << "\r\033[K" << std::flush;
}

std::function<void(const std::string&)> Progress::sink() {
  if (!enabled_) return {};
  return [this](const std::string& line) { show(line); };
}

void Progress::show(const std::string& line) {
  if (!enabled_) return;
  std::cerr << "\r\033[K" << line << std::flush;
  dirty_ = true;
}

}  // namespace recur::cli
