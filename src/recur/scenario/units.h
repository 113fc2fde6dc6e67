#pragma once
// Quantities with units in the scenario file: a bare number is per step (the house format),
// "0.5/h" is per hour. Values are exact decimal fractions, so that recur can turn them into
// the models' integers by a common factor, exactly, or say why it cannot.
#include <cstdint>
#include <optional>
#include <string>

namespace recur::scenario {

/// num/den with den >= 1, in lowest terms.
struct Fraction {
  int64_t num = 0;
  int64_t den = 1;
};

/// A number as the file wrote it: digits with an optional decimal part ("2", "0.25"), and for
/// a rate "/h" (per hour) or "/step" after it. No sign, no exponent: at most 9 digits after
/// the point and a value of at most 10^9.
struct Quantity {
  Fraction value;
  bool per_hour = false;
};

/// The quantity of `text`, or nullopt when it is not one; `per` says whether "/h" and
/// "/step" may follow.
std::optional<Quantity> parse_quantity(const std::string& text, bool per);

/// The quantity per step of `step_minutes` (value * step / 60 when per hour), or nullopt when
/// it overflows.
std::optional<Fraction> per_step(const Quantity& q, int64_t step_minutes);

/// The least common multiple of a and b (both >= 1), or nullopt beyond `limit`.
std::optional<int64_t> lcm_within(int64_t a, int64_t b, int64_t limit);

/// f * k as an integer (k a multiple of f.den), or nullopt beyond `limit`.
std::optional<int64_t> scaled(const Fraction& f, int64_t k, int64_t limit);

/// "0.5", "3", "1/3": a fraction as text (a decimal when it is one).
std::string fraction_text(const Fraction& f);

}  // namespace recur::scenario
