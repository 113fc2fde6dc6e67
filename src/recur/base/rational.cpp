#include "recur/base/rational.h"

#include <gmp.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "recur/base/error.h"

namespace recur {

static_assert(sizeof(mpq_t) <= sizeof(unsigned char[32]), "Rational's storage must hold an mpq_t");

namespace {
inline mpq_ptr q(unsigned char* raw) { return reinterpret_cast<mpq_ptr>(raw); }
inline mpq_srcptr q(const unsigned char* raw) { return reinterpret_cast<mpq_srcptr>(raw); }
}  // namespace

Rational::Rational() { mpq_init(q(raw_)); }
Rational::Rational(int64_t v) {
  mpq_init(q(raw_));
  // mpz_set_si takes a long, which is 64-bit on every platform recur builds on.
  static_assert(sizeof(long) == sizeof(int64_t));
  mpz_set_si(mpq_numref(q(raw_)), static_cast<long>(v));
}
Rational::Rational(int64_t num, int64_t den) {
  RECUR_REQUIRE(den != 0, "Rational with denominator 0");
  mpq_init(q(raw_));
  mpz_set_si(mpq_numref(q(raw_)), static_cast<long>(num));
  mpz_set_si(mpq_denref(q(raw_)), static_cast<long>(den));
  mpq_canonicalize(q(raw_));
}
Rational::Rational(const Rational& o) {
  mpq_init(q(raw_));
  mpq_set(q(raw_), q(o.raw_));
}
Rational::Rational(Rational&& o) noexcept {
  mpq_init(q(raw_));
  mpq_swap(q(raw_), q(o.raw_));
}
Rational& Rational::operator=(const Rational& o) {
  if (this != &o) mpq_set(q(raw_), q(o.raw_));
  return *this;
}
Rational& Rational::operator=(Rational&& o) noexcept {
  mpq_swap(q(raw_), q(o.raw_));
  return *this;
}
Rational::~Rational() { mpq_clear(q(raw_)); }

Rational Rational::from_double(double d) {
  RECUR_REQUIRE(std::isfinite(d), "Rational::from_double of a non-finite value");
  Rational r;
  mpq_set_d(q(r.raw_), d);
  return r;
}

std::optional<Rational> Rational::parse(const std::string& text) {
  if (text.empty()) return std::nullopt;
  size_t slash = text.find('/');
  if (slash != std::string::npos) {
    auto a = parse(text.substr(0, slash));
    auto b = parse(text.substr(slash + 1));
    if (!a || !b || b->is_zero()) return std::nullopt;
    return *a / *b;
  }
  // [+-] digits [. digits] [(e|E) [+-] digits]
  size_t i = 0;
  bool neg = false;
  if (text[i] == '+' || text[i] == '-') neg = text[i++] == '-';
  std::string digits;
  int64_t scale = 0;  // value = digits * 10^scale
  bool any = false;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') digits += text[i++], any = true;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9')
      digits += text[i++], --scale, any = true;
  }
  if (!any) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) eneg = text[i++] == '-';
    int64_t e = 0;
    bool edig = false;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      e = e * 10 + (text[i++] - '0');
      edig = true;
      if (e > 100000) return std::nullopt;  // an absurd exponent: not a PRISM number
    }
    if (!edig) return std::nullopt;
    scale += eneg ? -e : e;
  }
  if (i != text.size()) return std::nullopt;
  Rational r;
  mpz_set_str(mpq_numref(q(r.raw_)), digits.c_str(), 10);
  mpz_t p;
  mpz_init(p);
  mpz_ui_pow_ui(p, 10, static_cast<unsigned long>(scale < 0 ? -scale : scale));
  if (scale < 0)
    mpz_set(mpq_denref(q(r.raw_)), p);
  else
    mpz_mul(mpq_numref(q(r.raw_)), mpq_numref(q(r.raw_)), p);
  mpz_clear(p);
  mpq_canonicalize(q(r.raw_));
  if (neg) mpq_neg(q(r.raw_), q(r.raw_));
  return r;
}

Rational& Rational::operator+=(const Rational& o) {
  mpq_add(q(raw_), q(raw_), q(o.raw_));
  return *this;
}
Rational& Rational::operator-=(const Rational& o) {
  mpq_sub(q(raw_), q(raw_), q(o.raw_));
  return *this;
}
Rational& Rational::operator*=(const Rational& o) {
  mpq_mul(q(raw_), q(raw_), q(o.raw_));
  return *this;
}
Rational& Rational::operator/=(const Rational& o) {
  RECUR_REQUIRE(!o.is_zero(), "Rational division by zero");
  mpq_div(q(raw_), q(raw_), q(o.raw_));
  return *this;
}
Rational Rational::operator-() const {
  Rational r;
  mpq_neg(q(r.raw_), q(raw_));
  return r;
}

bool operator==(const Rational& a, const Rational& b) {
  return mpq_equal(q(a.raw_), q(b.raw_)) != 0;
}
std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
  int c = mpq_cmp(q(a.raw_), q(b.raw_));
  return c < 0   ? std::strong_ordering::less
         : c > 0 ? std::strong_ordering::greater
                 : std::strong_ordering::equal;
}

int Rational::sign() const { return mpq_sgn(q(raw_)); }
bool Rational::is_integer() const { return mpz_cmp_ui(mpq_denref(q(raw_)), 1) == 0; }

Rational Rational::floor() const {
  Rational r;
  mpz_fdiv_q(mpq_numref(q(r.raw_)), mpq_numref(q(raw_)), mpq_denref(q(raw_)));
  return r;
}
Rational Rational::ceil() const {
  Rational r;
  mpz_cdiv_q(mpq_numref(q(r.raw_)), mpq_numref(q(raw_)), mpq_denref(q(raw_)));
  return r;
}

std::optional<int64_t> Rational::to_int64() const {
  if (!is_integer() || !mpz_fits_slong_p(mpq_numref(q(raw_)))) return std::nullopt;
  return static_cast<int64_t>(mpz_get_si(mpq_numref(q(raw_))));
}

double Rational::to_double() const {
  // mpq_get_d truncates; round to nearest instead: scale the quotient to 2^(53+guard) bits
  // and let the final integer-to-double conversion (exact below 2^64, then ldexp) round.
  if (is_zero()) return 0.0;
  mpz_srcptr num = mpq_numref(q(raw_));
  mpz_srcptr den = mpq_denref(q(raw_));
  // Choose k so that |num| * 2^k / den has 65..66 bits: the 64-bit truncated quotient plus a
  // sticky bit gives correct rounding to 53 bits.
  long k =
      static_cast<long>(mpz_sizeinbase(den, 2)) - static_cast<long>(mpz_sizeinbase(num, 2)) + 65;
  mpz_t a, quo, rem;
  mpz_inits(a, quo, rem, nullptr);
  mpz_abs(a, num);
  if (k >= 0) mpz_mul_2exp(a, a, static_cast<unsigned long>(k));
  mpz_t d;
  mpz_init_set(d, den);
  if (k < 0) mpz_mul_2exp(d, d, static_cast<unsigned long>(-k));
  mpz_tdiv_qr(quo, rem, a, d);
  // quo has 65 or 66 bits; shift to 63 bits keeping a sticky bit, then convert.
  size_t bits = mpz_sizeinbase(quo, 2);
  unsigned long shift = bits > 63 ? static_cast<unsigned long>(bits - 63) : 0;
  bool sticky = mpz_sgn(rem) != 0 || (shift && mpz_scan1(quo, 0) < shift);
  mpz_tdiv_q_2exp(quo, quo, shift);
  uint64_t m = mpz_get_ui(quo);
  // Fold the sticky bit into the lowest bit (below the rounding position of 53 bits in 63).
  if (sticky) m |= 1;
  // Round the 63-bit m to 53 bits (ties to even) by hand, then scale exactly.
  uint64_t lowmask = (uint64_t{1} << 10) - 1;
  uint64_t low = m & lowmask, half = uint64_t{1} << 9;
  uint64_t hi = m >> 10;
  if (low > half || (low == half && (hi & 1))) ++hi;
  double r =
      std::ldexp(static_cast<double>(hi), static_cast<int>(shift) + 10 - static_cast<int>(k));
  mpz_clears(a, quo, rem, d, nullptr);
  return mpq_sgn(q(raw_)) < 0 ? -r : r;
}

std::string Rational::to_string() const {
  char* s = mpq_get_str(nullptr, 10, q(raw_));
  std::string out(s);
  void (*freefunc)(void*, size_t);
  mp_get_memory_functions(nullptr, nullptr, &freefunc);
  freefunc(s, std::strlen(s) + 1);
  return out;
}

}  // namespace recur
