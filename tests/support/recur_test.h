#pragma once
// Shared helpers for recur's unit tests.
#include <string>

namespace recur::test {

/// Parses "7/10", "0.25", "1e-3" into a double (fractions for exact expectations).
double value_of(const std::string& text);

/// Path below the repository root (RECUR_SOURCE_DIR).
std::string source_path(const std::string& relative);

/// Path below ../shared (the corpus, the case study). ../shared lies beside the checkouts of
/// the project's own machines, not in a clone of the repository: a test that reads it starts
/// with RECUR_NEEDS_SHARED so that it skips, with the reason, where it is absent.
std::string shared_path(const std::string& relative);

/// True when ../shared/<relative> exists.
bool have_shared(const std::string& relative);

}  // namespace recur::test

/// Skips the current GoogleTest test when ../shared/<relative> is absent (a fresh clone).
#define RECUR_NEEDS_SHARED(relative)                                                         \
  if (!::recur::test::have_shared(relative))                                                 \
  GTEST_SKIP() << "needs ../shared/" << (relative) << " (not in a clone): "                  \
               << ::recur::test::shared_path(relative) << " is absent"
