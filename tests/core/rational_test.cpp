#include "core/rational.h"
#include "core/vector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace apart {
namespace {

TEST(Rational, ParsesDecimalsExactly) {
  EXPECT_EQ(parse_rational("0.1"), Rational(1, 10));
  EXPECT_EQ(parse_rational("-1.25e-3"), Rational(-1, 800));
  EXPECT_EQ(parse_rational("2E2"), Rational(200));
  EXPECT_EQ(parse_rational(".5"), Rational(1, 2));
  EXPECT_EQ(parse_rational("7."), Rational(7));
  EXPECT_EQ(parse_rational("+3"), Rational(3));
  // The decimal is exact; the double 0.1 is not.
  EXPECT_NE(parse_rational("0.1"), rational_from_double(0.1));
}

TEST(Rational, ParsesFractions) {
  EXPECT_EQ(parse_rational("1/3"), Rational(1, 3));
  EXPECT_EQ(parse_rational("-6/4"), Rational(-3, 2));
  EXPECT_EQ(parse_rational("0.5/2"), Rational(1, 4));
}

TEST(Rational, RejectsMalformedText) {
  for (const char* bad : {"", "abc", "1/0", "1.2.3", "e5", "1e", "--1", "0x10", "1/2/3", "nan", "inf"})
    EXPECT_THROW(parse_rational(bad), std::invalid_argument) << bad;
}

TEST(Rational, FormatRoundTrips) {
  for (const Rational& value : {Rational(0), Rational(-7), Rational(1, 3), Rational(-1, 8), Rational(123456789, 1000),
                                rational_from_double(0.1), rational_from_double(-1e-300)}) {
    EXPECT_EQ(parse_rational(format_rational(value)), value) << format_rational(value);
  }
  EXPECT_EQ(format_rational(Rational(-1, 8)), "-0.125");
  EXPECT_EQ(format_rational(Rational(1, 3)), "1/3");
  EXPECT_EQ(format_rational(Rational(5)), "5");
}

TEST(Rational, DoublesConvertExactly) {
  EXPECT_EQ(rational_from_double(0.5), Rational(1, 2));
  EXPECT_EQ(rational_from_double(0.1), Rational(3602879701896397, mpz_class("36028797018963968")));
  EXPECT_EQ(rational_from_shortest_decimal(0.1), Rational(1, 10));
  EXPECT_THROW(rational_from_double(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(Rational, NearestPointOfADecimalGrid) {
  EXPECT_EQ(rational_on_decimal_grid(0.1, 9), Rational(1, 10));  // the double 0.1 is 0.1000000000000000055...
  EXPECT_EQ(rational_on_decimal_grid(1.0 / 3, 9), Rational(333333333, 1000000000));
  EXPECT_EQ(rational_on_decimal_grid(2.0 / 3, 9), Rational(666666667, 1000000000));
  EXPECT_EQ(rational_on_decimal_grid(-2.0 / 3, 9), Rational(-666666667, 1000000000));
  EXPECT_EQ(rational_on_decimal_grid(0.5, 0), Rational(1));  // halves away from zero
  EXPECT_EQ(rational_on_decimal_grid(-0.5, 0), Rational(-1));
  EXPECT_EQ(rational_on_decimal_grid(2.4999, 0), Rational(2));
  EXPECT_EQ(rational_on_decimal_grid(1e-12, 9), Rational(0));
  EXPECT_EQ(rational_on_decimal_grid(123456.7890123456, 3), Rational(123456789, 1000));
  EXPECT_THROW(rational_on_decimal_grid(std::nan(""), 9), std::invalid_argument);
}

TEST(Vector, RotationCheckIsExact) {
  Mat3 r;  // the 3-4-5 rotation about z
  r.m = {{{Rational(3, 5), Rational(-4, 5), 0}, {Rational(4, 5), Rational(3, 5), 0}, {0, 0, 1}}};
  EXPECT_TRUE(is_rotation(r));
  r.m[0][0] = Rational(3, 5) + Rational(1, 1000000000);
  EXPECT_FALSE(is_rotation(r));
  Mat3 mirror = Mat3::identity();
  mirror.m[2][2] = -1;
  EXPECT_FALSE(is_rotation(mirror));
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Input limits keep reading bounded: 1e999999 took minutes before.
TEST(Rational, RefusesNumbersBeyondTheDocumentedLimits) {
  EXPECT_EQ(parse_rational("1e1000"), Rational(mpz_class("1" + std::string(1000, '0'))));
  EXPECT_EQ(parse_rational("1e-1000") * parse_rational("1e1000"), 1);
  EXPECT_THROW(parse_rational("1e1001"), std::invalid_argument);
  EXPECT_THROW(parse_rational("1e-1001"), std::invalid_argument);
  EXPECT_THROW(parse_rational("1e999999"), std::invalid_argument);
  EXPECT_THROW(parse_rational("0.0" + std::string(1000, '0') + "1"), std::invalid_argument);  // exponent -1002
  EXPECT_NO_THROW(parse_rational(std::string(kMaxDigits, '7')));
  EXPECT_THROW(parse_rational(std::string(kMaxDigits + 1, '7')), std::invalid_argument);
  EXPECT_THROW(parse_rational("1/" + std::string(kMaxDigits + 1, '3')), std::invalid_argument);
  try {
    parse_rational("1e999999");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("number out of range: '1e999999'"), std::string::npos) << e.what();
  }
  // Every double's exact value stays readable after format_rational.
  for (double d : {0.1, 1e-300, 4.9406564584124654e-324, 1.7976931348623157e308})
    EXPECT_EQ(parse_rational(format_rational(rational_from_double(d))), rational_from_double(d)) << d;
}

}  // namespace
}  // namespace apart
