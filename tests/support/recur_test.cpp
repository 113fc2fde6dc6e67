#include "support/recur_test.h"

#include <cstdlib>
#include <filesystem>

namespace recur::test {

double value_of(const std::string& text) {
  auto slash = text.find('/');
  if (slash != std::string::npos)
    return std::strtod(text.substr(0, slash).c_str(), nullptr) /
           std::strtod(text.substr(slash + 1).c_str(), nullptr);
  return std::strtod(text.c_str(), nullptr);
}

std::string source_path(const std::string& relative) {
  return std::string(RECUR_SOURCE_DIR) + "/" + relative;
}

std::string shared_path(const std::string& relative) {
  return std::string(RECUR_SHARED_DIR) + "/" + relative;
}

bool have_shared(const std::string& relative) {
  std::error_code ec;
  return std::filesystem::exists(shared_path(relative), ec);
}

}  // namespace recur::test
