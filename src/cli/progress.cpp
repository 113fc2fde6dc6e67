#include "cli/progress.h"

#include <unistd.h>

#include <iostream>

namespace recur::cli {

Progress::Progress(const CliOptions& o)
    : enabled_(!o.quiet && (o.progress || (!o.json && ::isatty(2)))), terminal_(::isatty(2) != 0) {}

Progress::~Progress() {
  if (dirty_) std::cerr << "\r\033[K" << std::flush;
}

std::function<void(const std::string&)> Progress::sink() {
  if (!enabled_) return {};
  return [this](const std::string& line) { show(line); };
}

void Progress::show(const std::string& line) {
  if (!enabled_) return;
  if (terminal_) {
    std::cerr << "\r\033[K" << line << std::flush;
    dirty_ = true;
    return;
  }
  const std::string kind = line.substr(0, line.find_first_of("0123456789"));
  const auto now = std::chrono::steady_clock::now();
  if (kind == last_kind_ && now - last_time_ < std::chrono::seconds(1)) return;
  last_kind_ = kind;
  last_time_ = now;
  std::cerr << "recur: " << line << "\n" << std::flush;
}

}  // namespace recur::cli
