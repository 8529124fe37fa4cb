// Exact 2D/3D vectors and 3x3 matrices over Rational: the placement and mesh arithmetic of
// the model stage, free of any geometry library.
#pragma once

#include "core/rational.h"

#include <array>
#include <ostream>
#include <string>

namespace apart {

struct Vec2 {
  Rational x, y;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

struct Vec3 {
  Rational x, y, z;
  friend bool operator==(const Vec3&, const Vec3&) = default;
  Rational& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
  const Rational& operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
};

inline Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
inline Rational cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
inline Rational dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(const Rational& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Rational dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline bool is_zero(const Vec3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

// Row-major 3x3 matrix.
struct Mat3 {
  std::array<std::array<Rational, 3>, 3> m;
  static Mat3 identity();
  friend bool operator==(const Mat3&, const Mat3&) = default;
};

Vec3 operator*(const Mat3& a, const Vec3& v);
Mat3 operator*(const Mat3& a, const Mat3& b);
Mat3 transpose(const Mat3& a);
Rational determinant(const Mat3& a);
// R^T R == I and det R == +1, decided exactly.
bool is_rotation(const Mat3& a);

// The unit vector of a non-zero direction in doubles, for drawing and display. Scaled exactly
// by its largest component first, so that a direction past a double's range ("1e999 1 0") or
// below it ("1e-999 0 0") rounds to the direction it is, not to inf or 0 (NaN once normalised).
std::array<double, 3> unit_doubles(const Vec3& direction);

// The same direction scaled to coprime integers (a primitive vector): one name per direction.
Vec3 primitive(const Vec3& v);

// A direction read from floating-point CAD data, exact: each component rounded to 12 significant
// digits (0 below 1e-12, the noise of composed placements), then made primitive, so that one CAD
// axis gives one exact direction wherever it is read.
Vec3 direction_from_cad(double x, double y, double z);

std::string to_string(const Vec3& v);  // "(x, y, z)" with exact rationals
// The inverse: "x,y,z" or "(x, y, z)" with exact rationals; std::invalid_argument otherwise.
Vec3 parse_vector_text(const std::string& text);
std::string to_string(const Vec2& v);
// A direction for people: its primitive integer vector where every entry has at most four digits
// ("(0, 0, 1)", "(1, -2, 0)"), else "~(x, y, z)", the unit vector to four decimals (CAD axes such
// as (-193323127342, 0, -981135142799) read "~(-0.1933, 0, -0.9811)"). Exact zeros stay "0". For
// text only: JSON carries the exact vector.
std::string direction_text(const Vec3& direction, int dimension = 3);
// "(x, y, z)" rounded to 10 significant digits: for locations in messages, never for decisions.
std::string approx(const Vec3& v);
std::string approx(const Vec2& v);
inline std::ostream& operator<<(std::ostream& out, const Vec3& v) { return out << to_string(v); }
inline std::ostream& operator<<(std::ostream& out, const Vec2& v) { return out << to_string(v); }

}  // namespace apart
