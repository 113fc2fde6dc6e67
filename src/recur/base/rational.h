#pragma once
// An exact rational number (GMP's mpq_t underneath), for recur's exact mode (`check --exact`,
// PRISM's -exact). GMP's header stays in rational.cpp: the mpq_t lives in opaque storage of
// the same size, so no layer above sees gmp.h.
#include <compare>
#include <cstdint>
#include <optional>
#include <string>

namespace recur {

class Rational {
 public:
  Rational();
  Rational(int64_t v);  // NOLINT(google-explicit-constructor): integers convert exactly
  Rational(int64_t num, int64_t den);
  Rational(const Rational& o);
  Rational(Rational&& o) noexcept;
  Rational& operator=(const Rational& o);
  Rational& operator=(Rational&& o) noexcept;
  ~Rational();

  /// The exact value of a finite double (every double is a dyadic rational).
  static Rational from_double(double d);
  /// "12", "-3", "1/3", "0.333", "1.5e-3", "2E4" (also "1/0.5" is not accepted); nullopt
  /// when the text is not such a number or a denominator is 0.
  static std::optional<Rational> parse(const std::string& text);

  Rational& operator+=(const Rational& o);
  Rational& operator-=(const Rational& o);
  Rational& operator*=(const Rational& o);
  /// Division by zero is a precondition violation (Error{Internal}); callers check.
  Rational& operator/=(const Rational& o);
  friend Rational operator+(Rational a, const Rational& b) { return a += b; }
  friend Rational operator-(Rational a, const Rational& b) { return a -= b; }
  friend Rational operator*(Rational a, const Rational& b) { return a *= b; }
  friend Rational operator/(Rational a, const Rational& b) { return a /= b; }
  Rational operator-() const;

  friend bool operator==(const Rational& a, const Rational& b);
  friend std::strong_ordering operator<=>(const Rational& a, const Rational& b);

  int sign() const;
  bool is_zero() const { return sign() == 0; }
  bool is_integer() const;
  /// Largest integer <= this / smallest integer >= this (exact).
  Rational floor() const;
  Rational ceil() const;
  /// The integer value when it is an integer in the int64 range.
  std::optional<int64_t> to_int64() const;
  /// The double nearest to the value (round to nearest, ties to even).
  double to_double() const;
  /// PRISM's spelling: "1/3", "-2", "0".
  std::string to_string() const;

 private:
  // Holds an mpq_t (two mpz structs); rational.cpp checks the size.
  alignas(void*) unsigned char raw_[32];
};

}  // namespace recur
