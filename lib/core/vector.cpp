#include "core/vector.h"

#include <algorithm>
#include <cmath>

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace apart {

Mat3 Mat3::identity() {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = i == j ? 1 : 0;
  return r;
}

Vec3 operator*(const Mat3& a, const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = a.m[i][0] * v.x + a.m[i][1] * v.y + a.m[i][2] * v.z;
  return r;
}

Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}

Mat3 transpose(const Mat3& a) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}

Rational determinant(const Mat3& a) {
  const auto& m = a.m;
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

bool is_rotation(const Mat3& a) { return transpose(a) * a == Mat3::identity() && determinant(a) == 1; }

std::array<double, 3> unit_doubles(const Vec3& direction) {
  Rational largest = 0;
  for (int k = 0; k < 3; ++k) largest = std::max<Rational>(largest, abs(direction[k]));
  if (largest == 0) return {0, 0, 0};
  std::array<double, 3> u;
  for (int k = 0; k < 3; ++k) u[static_cast<size_t>(k)] = to_double(direction[k] / largest);  // each in [-1, 1]
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);  // at least 1
  for (double& c : u) c /= length;
  return u;
}

Vec3 direction_from_cad(double x, double y, double z) {
  auto snapped = [](double c) -> Rational {
    if (std::abs(c) < 1e-12) return 0;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", c);
    return parse_rational(buffer);
  };
  return primitive({snapped(x), snapped(y), snapped(z)});
}

Vec3 primitive(const Vec3& v) {
  mpz_class lcm = 1, gcd = 0;
  for (int k = 0; k < 3; ++k) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), v[k].get_den().get_mpz_t());
  Vec3 out;
  mpz_class scaled[3];
  for (int k = 0; k < 3; ++k) {
    scaled[k] = v[k].get_num() * (lcm / v[k].get_den());
    mpz_gcd(gcd.get_mpz_t(), gcd.get_mpz_t(), scaled[k].get_mpz_t());
  }
  if (gcd == 0) return v;
  for (int k = 0; k < 3; ++k) out[k] = Rational(mpz_class(scaled[k] / gcd));
  return out;
}

std::string to_string(const Vec3& v) {
  return "(" + format_rational(v.x) + ", " + format_rational(v.y) + ", " + format_rational(v.z) + ")";
}
std::string to_string(const Vec2& v) { return "(" + format_rational(v.x) + ", " + format_rational(v.y) + ")"; }

std::string direction_text(const Vec3& direction, int dimension) {
  const Vec3 d = primitive(direction);
  bool small = true;
  for (int k = 0; k < dimension; ++k) small = small && abs(d[k]) <= 9999;
  std::string out = small ? "(" : "~(";
  // Scaled exactly by the largest component first, so that components past the range of a
  // double (a direction "1e900 1 0") still give a unit vector, not inf/inf (issue 34).
  Rational largest = 0;
  for (int k = 0; k < dimension; ++k) largest = std::max<Rational>(largest, abs(d[k]));
  double scaled[3] = {0, 0, 0}, norm = 0;
  for (int k = 0; k < dimension; ++k) scaled[k] = largest == 0 ? 0 : to_double(d[k] / largest), norm += scaled[k] * scaled[k];
  norm = std::sqrt(norm);
  for (int k = 0; k < dimension; ++k) {
    if (k) out += ", ";
    if (small || d[k] == 0) {
      out += format_rational(d[k]);
      continue;
    }
    const double u = scaled[k] / norm;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, std::abs(u) >= 5e-5 ? "%.4f" : "%.1e", u);
    out += buffer;
  }
  return out + ")";
}

namespace {
std::string short_number(const Rational& r) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", to_double(r));
  return buffer;
}
}  // namespace

std::string approx(const Vec3& v) {
  return "(" + short_number(v.x) + ", " + short_number(v.y) + ", " + short_number(v.z) + ")";
}
std::string approx(const Vec2& v) { return "(" + short_number(v.x) + ", " + short_number(v.y) + ")"; }

Vec3 parse_vector_text(const std::string& text) {
  std::vector<std::string> t(1);
  for (char c : text) {
    if (c == '(' || c == ')' || c == ' ') continue;
    if (c == ',') t.emplace_back();
    else t.back() += c;
  }
  if (t.size() != 3) throw std::invalid_argument("a vector needs 'x,y,z'");
  return {parse_rational(t[0]), parse_rational(t[1]), parse_rational(t[2])};
}

}  // namespace apart
