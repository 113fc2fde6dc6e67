#include "recur/scenario/units.h"

#include <algorithm>
#include <numeric>

namespace recur::scenario {

namespace {

constexpr int64_t kLimit = 1000000000;

Fraction reduced(int64_t num, int64_t den) {
  const int64_t g = std::gcd(num, den);
  return g > 1 ? Fraction{num / g, den / g} : Fraction{num, den};
}

}  // namespace

std::optional<Quantity> parse_quantity(const std::string& text, bool per) {
  Quantity q;
  std::string digits = text;
  for (const char* unit : {"/h", "/step"}) {
    const std::string u = unit;
    if (per && digits.size() > u.size() &&
        digits.compare(digits.size() - u.size(), u.size(), u) == 0) {
      digits.resize(digits.size() - u.size());
      q.per_hour = u == "/h";
      break;
    }
  }
  int64_t num = 0, den = 1;
  bool point = false, any = false;
  int fraction_digits = 0;
  for (char c : digits) {
    if (c == '.' && !point) {
      point = true;
      continue;
    }
    if (c < '0' || c > '9') return std::nullopt;
    any = true;
    if (point && ++fraction_digits > 9) return std::nullopt;
    num = num * 10 + (c - '0');
    if (point) den *= 10;
    if (num > kLimit * den) return std::nullopt;
  }
  if (!any || (point && fraction_digits == 0)) return std::nullopt;
  q.value = reduced(num, den);
  return q;
}

std::optional<Fraction> per_step(const Quantity& q, int64_t step_minutes) {
  if (!q.per_hour) return q.value;
  // value * step / 60; both factors are at most 10^9 * 10^9 / ... : use 128-bit arithmetic.
  const __int128 num = static_cast<__int128>(q.value.num) * step_minutes;
  const __int128 den = static_cast<__int128>(q.value.den) * 60;
  __int128 a = num, b = den;
  while (b != 0) {
    const __int128 r = a % b;
    a = b;
    b = r;
  }
  const __int128 g = a == 0 ? 1 : a;
  const __int128 n = num / g, d = den / g;
  if (n > static_cast<__int128>(kLimit) * d || d > kLimit) return std::nullopt;
  return Fraction{static_cast<int64_t>(n), static_cast<int64_t>(d)};
}

std::optional<int64_t> lcm_within(int64_t a, int64_t b, int64_t limit) {
  const __int128 l = static_cast<__int128>(a / std::gcd(a, b)) * b;
  if (l > limit) return std::nullopt;
  return static_cast<int64_t>(l);
}

std::optional<int64_t> scaled(const Fraction& f, int64_t k, int64_t limit) {
  const __int128 v = static_cast<__int128>(f.num) * (k / f.den);
  if (v > limit) return std::nullopt;
  return static_cast<int64_t>(v);
}

std::string fraction_text(const Fraction& f) {
  if (f.den == 1) return std::to_string(f.num);
  // A decimal when den divides a power of ten (at most 18 digits).
  int64_t d = f.den, twos = 0, fives = 0;
  while (d % 2 == 0) d /= 2, ++twos;
  while (d % 5 == 0) d /= 5, ++fives;
  if (d == 1 && std::max(twos, fives) <= 18) {
    const int64_t places = std::max(twos, fives);
    __int128 scale = 1;
    for (int64_t i = 0; i < places; ++i) scale *= 10;
    const __int128 n = static_cast<__int128>(f.num) * (scale / f.den);
    std::string frac = std::to_string(static_cast<int64_t>(n % scale));
    frac.insert(0, static_cast<size_t>(places) - frac.size(), '0');
    return std::to_string(static_cast<int64_t>(n / scale)) + "." + frac;
  }
  return std::to_string(f.num) + "/" + std::to_string(f.den);
}

}  // namespace recur::scenario
