#include "recur/base/rational.h"

#include <gtest/gtest.h>

#include <ostream>
#include <random>

namespace recur {
inline void PrintTo(const Rational& r, std::ostream* os) { *os << r.to_string(); }
namespace {

TEST(Rational, ParsesDecimalsFractionsAndExponentsExactly) {
  EXPECT_EQ(Rational::parse("1/3")->to_string(), "1/3");
  EXPECT_EQ(Rational::parse("-6/4")->to_string(), "-3/2");
  EXPECT_EQ(Rational::parse("0.25")->to_string(), "1/4");
  EXPECT_EQ(Rational::parse("1.5e-3")->to_string(), "3/2000");
  EXPECT_EQ(Rational::parse("2E2")->to_string(), "200");
  EXPECT_EQ(Rational::parse(".5")->to_string(), "1/2");
  EXPECT_EQ(Rational::parse("0.333333333333333333333333")->to_string(),
            "333333333333333333333333/1000000000000000000000000");
  EXPECT_FALSE(Rational::parse("1/0"));
  EXPECT_FALSE(Rational::parse("abc"));
  EXPECT_FALSE(Rational::parse(""));
  EXPECT_FALSE(Rational::parse("1e"));
  EXPECT_FALSE(Rational::parse("1/3x"));
  // 0.1 is not the double 0.1.
  EXPECT_NE(*Rational::parse("0.1"), Rational::from_double(0.1));
  EXPECT_EQ(Rational::from_double(0.375), Rational(3, 8));
}

TEST(Rational, ArithmeticAndOrder) {
  Rational a(1, 3), b(1, 6);
  EXPECT_EQ(a + b, Rational(1, 2));
  EXPECT_EQ(a - b, b);
  EXPECT_EQ(a * b, Rational(1, 18));
  EXPECT_EQ(a / b, Rational(2));
  EXPECT_LT(b, a);
  EXPECT_EQ((-a).sign(), -1);
  EXPECT_EQ(Rational(7, 2).floor(), Rational(3));
  EXPECT_EQ(Rational(-7, 2).floor(), Rational(-4));
  EXPECT_EQ(Rational(-7, 2).ceil(), Rational(-3));
  EXPECT_EQ(Rational(6, 3).to_int64(), 2);
  EXPECT_FALSE(Rational(1, 2).to_int64());
}

// to_double rounds to nearest: for numerators and denominators below 2^53 IEEE division of
// the two (exact) doubles is the correctly rounded quotient.
TEST(Rational, ToDoubleIsCorrectlyRounded) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int64_t> big(1, (int64_t{1} << 53) - 1), small(1, 1000);
  for (int i = 0; i < 20000; ++i) {
    int64_t p = i % 2 ? big(rng) : small(rng), q = i % 3 ? big(rng) : small(rng);
    if (i % 5 == 0) p = -p;
    EXPECT_EQ(Rational(p, q).to_double(), static_cast<double>(p) / static_cast<double>(q))
        << p << "/" << q;
  }
  EXPECT_EQ(Rational(1, 3).to_double(), 1.0 / 3.0);
  EXPECT_EQ(Rational().to_double(), 0.0);
  EXPECT_EQ(Rational::parse("0.1")->to_double(), 0.1);
  EXPECT_EQ(Rational::parse("1e300")->to_double(), 1e300);
  EXPECT_EQ(Rational::parse("123456789012345678901234567890")->to_double(),
            123456789012345678901234567890.0);
}

}  // namespace
}  // namespace recur
