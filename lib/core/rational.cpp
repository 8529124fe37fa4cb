#include "core/rational.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace apart {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

mpz_class power_of_ten(unsigned long exponent) {
  mpz_class result;
  mpz_ui_pow_ui(result.get_mpz_t(), 10, exponent);
  return result;
}

[[noreturn]] void bad_number(std::string_view text) {
  throw std::invalid_argument("not a number: '" + std::string(text) + "'");
}

Rational parse_decimal(std::string_view text, std::string_view original) {
  bool negative = false;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  long exponent = 0;
  if (auto e = text.find_first_of("eE"); e != std::string_view::npos) {
    std::string_view exp_text = text.substr(e + 1);
    bool exp_negative = false;
    if (!exp_text.empty() && (exp_text[0] == '+' || exp_text[0] == '-')) {
      exp_negative = exp_text[0] == '-';
      exp_text.remove_prefix(1);
    }
    if (!all_digits(exp_text) || exp_text.size() > 6) bad_number(original);
    exponent = std::stol(std::string(exp_text));
    if (exp_negative) exponent = -exponent;
    text = text.substr(0, e);
  }
  std::string digits;
  if (auto dot = text.find('.'); dot != std::string_view::npos) {
    std::string_view whole = text.substr(0, dot), fraction = text.substr(dot + 1);
    if (whole.empty() && fraction.empty()) bad_number(original);
    if ((!whole.empty() && !all_digits(whole)) || (!fraction.empty() && !all_digits(fraction)))
      bad_number(original);
    digits = std::string(whole) + std::string(fraction);
    exponent -= static_cast<long>(fraction.size());
  } else {
    if (!all_digits(text)) bad_number(original);
    digits = std::string(text);
  }
  // Limits that keep a number's cost bounded (10^999999 alone takes seconds, and everything
  // computed from it more): documented in rational.h.
  if (digits.size() > kMaxDigits || exponent > kMaxExponent || exponent < -kMaxExponent)
    throw std::invalid_argument("number out of range: '" + std::string(original) + "' (at most " + std::to_string(kMaxDigits) +
                                " digits and a decimal exponent of at most " + std::to_string(kMaxExponent) + ")");
  Rational value{mpz_class(digits, 10)};
  if (exponent > 0) value *= power_of_ten(static_cast<unsigned long>(exponent));
  if (exponent < 0) value /= power_of_ten(static_cast<unsigned long>(-exponent));
  value.canonicalize();
  return negative ? Rational(-value) : value;
}

}  // namespace

Rational parse_rational(std::string_view text) {
  std::string_view trimmed = text;
  while (!trimmed.empty() && (trimmed.front() == ' ' || trimmed.front() == '\t')) trimmed.remove_prefix(1);
  while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\t')) trimmed.remove_suffix(1);
  if (trimmed.empty()) bad_number(text);
  if (auto slash = trimmed.find('/'); slash != std::string_view::npos) {
    Rational numerator = parse_decimal(trimmed.substr(0, slash), text);
    Rational denominator = parse_decimal(trimmed.substr(slash + 1), text);
    if (denominator == 0) throw std::invalid_argument("zero denominator: '" + std::string(text) + "'");
    Rational value = numerator / denominator;
    value.canonicalize();
    return value;
  }
  return parse_decimal(trimmed, text);
}

std::string format_rational(const Rational& value) {
  const mpz_class& den = value.get_den();
  if (den == 1) return value.get_num().get_str();
  // A finite decimal exactly when the denominator has no prime factors but 2 and 5.
  mpz_class rest = den;
  unsigned long twos = mpz_remove(rest.get_mpz_t(), rest.get_mpz_t(), mpz_class(2).get_mpz_t());
  unsigned long fives = mpz_remove(rest.get_mpz_t(), rest.get_mpz_t(), mpz_class(5).get_mpz_t());
  unsigned long places = std::max(twos, fives);
  if (rest != 1 || places > 400) return value.get_str();
  mpz_class scaled = value.get_num() * power_of_ten(places) / den;
  bool negative = scaled < 0;
  std::string digits = mpz_class(abs(scaled)).get_str();
  if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
  digits.insert(digits.size() - places, ".");
  return negative ? "-" + digits : digits;
}

Rational rational_from_double(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("not a finite number");
  return Rational(value);  // GMP converts a double exactly
}

Rational rational_from_shortest_decimal(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("not a finite number");
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::invalid_argument("cannot format a double");
  return parse_rational(std::string_view(buffer, static_cast<size_t>(end - buffer)));
}

Rational rational_on_decimal_grid(double value, unsigned places) {
  if (!std::isfinite(value)) throw std::invalid_argument("not a finite number");
  const mpz_class scale = power_of_ten(places);
  const Rational scaled = Rational(value) * scale;
  mpz_class twice = scaled.get_num() * 2, den = scaled.get_den() * 2;  // round(x) = floor(x + 1/2) for x >= 0
  mpz_class magnitude = (abs(twice) + scaled.get_den()) / den;
  Rational out(value < 0 ? mpz_class(-magnitude) : magnitude, scale);
  out.canonicalize();
  return out;
}

double to_double(const Rational& value) { return value.get_d(); }

std::string seed_problem(std::string_view text) {
  if (text.empty()) return "a seed must not be empty";
  for (char c : text)
    if (c < '0' || c > '9') return "a seed is a whole number from 0 to 4294967295, got '" + std::string(text) + "'";
  if (text.size() > 10 || (text.size() == 10 && text > std::string_view("4294967295")))
    return "a seed is a whole number from 0 to 4294967295, got '" + std::string(text) + "'";
  return "";
}

}  // namespace apart
