// Exact rational numbers for every coordinate apart decides on.
//
// apart never rounds in geometry: coordinates are GMP rationals. Text inputs are read as the
// exact decimal or fraction the user wrote ("0.1" is 1/10, "1/3" is one third); binary inputs
// (float STL/PLY) convert their floating-point values exactly.
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>

namespace apart {

using Rational = mpq_class;

// Input limits: a number (each side of a fraction) has at most kMaxDigits digits and a decimal
// exponent (after the point is moved) of at most kMaxExponent in magnitude. They keep reading
// bounded (a six-line file with 1e999999 took minutes) and cover every value apart writes.
inline constexpr size_t kMaxDigits = 4000;
inline constexpr long kMaxExponent = 1000;

// Parses an integer, a decimal with optional exponent ("-1.25e-3") or a fraction ("3/4").
// Throws std::invalid_argument naming the text when it is none of these or it is out of range.
Rational parse_rational(std::string_view text);

// Exact text: "3", "-0.125" when the value is a finite decimal, otherwise "p/q".
// parse_rational(format_rational(x)) == x for every x.
std::string format_rational(const Rational& value);

// The exact value of a finite double (every double is a dyadic rational).
Rational rational_from_double(double value);

// The rational of the shortest decimal that rounds back to `value`: for numbers computed in
// floating point (tessellation), this is the value a person reads in the output files.
Rational rational_from_shortest_decimal(double value);

// The multiple of 10^-places nearest to `value` (halves away from zero), exactly. For points
// computed in floating point that exact geometry decides on next (tessellations, offsets): on a
// common decimal grid a mesh has integer coordinates over one denominator, which lets the exact
// predicates run on machine numbers (model/integer_coordinates.h).
Rational rational_on_decimal_grid(double value, unsigned places);

double to_double(const Rational& value);

// A random seed written as text: digits only, at most 4294967295 (a seed is a 32-bit unsigned
// number; "-5", "2^64" or "1.5" would wrap or round to another seed, silently: issue 34). Empty
// when `text` is one, else why not.
std::string seed_problem(std::string_view text);

}  // namespace apart
