#pragma once
// Numbers in generated text and messages: the shortest text that reads back to the same
// double ("0.1", "316", "1e+07" is avoided for integers), so generated files are stable.
#include <string>

namespace recur::scenario {

/// Shortest round-trip text of `v`; integral values up to 2^53 print without exponent.
std::string format_number(double v);

}  // namespace recur::scenario
