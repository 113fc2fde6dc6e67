#pragma once
// Shared helpers for recur's unit tests.
#include <string>

namespace recur::test {

/// Parses "7/10", "0.25", "1e-3" into a double (fractions for exact expectations).
double value_of(const std::string& text);

/// Path below the repository root (RECUR_SOURCE_DIR).
std::string source_path(const std::string& relative);

/// Path below ../shared (the corpus, the case study).
std::string shared_path(const std::string& relative);

}  // namespace recur::test
