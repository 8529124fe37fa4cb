#include "model/integer_coordinates.h"

#include <algorithm>
#include <stdexcept>

namespace apart {

std::optional<IntegerCoordinates> integer_coordinates(const std::vector<Vec3>& vertices, int max_bits) {
  if (max_bits < 1 || max_bits > 62) throw std::invalid_argument("integer_coordinates: max_bits must be 1..62");
  IntegerCoordinates out;
  out.denominator = 1;
  mpz_ptr common = out.denominator.get_mpz_t();
  for (const Vec3& p : vertices)
    for (int k = 0; k < 3; ++k) {
      mpz_srcptr den = mpq_denref(p[k].get_mpq_t());
      if (mpz_divisible_p(common, den)) continue;
      mpz_lcm(common, common, den);
      if (mpz_sizeinbase(common, 2) > static_cast<size_t>(max_bits)) return std::nullopt;
    }
  out.points.resize(vertices.size());
  mpz_class factor, scaled;
  for (size_t i = 0; i < vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      mpq_srcptr q = vertices[i][k].get_mpq_t();
      mpz_divexact(factor.get_mpz_t(), common, mpq_denref(q));
      mpz_mul(scaled.get_mpz_t(), mpq_numref(q), factor.get_mpz_t());
      size_t bits = mpz_sgn(scaled.get_mpz_t()) == 0 ? 0 : mpz_sizeinbase(scaled.get_mpz_t(), 2);
      if (bits > static_cast<size_t>(max_bits)) return std::nullopt;
      out.bits = std::max(out.bits, static_cast<int>(bits));
      out.points[i][k] = scaled.get_si();
    }
  return out;
}

}  // namespace apart
