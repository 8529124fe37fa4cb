#include "core/integer_vector.h"

#include <cmath>
#include <stdexcept>

namespace apart {

IntegerVector::IntegerVector(const Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    if (v[i].get_den() != 1) throw std::invalid_argument("IntegerVector needs integer coordinates, got " + to_string(v));
    big_[static_cast<size_t>(i)] = v[i].get_num();
  }
  make_small();
}

IntegerVector::IntegerVector(mpz_class x, mpz_class y, mpz_class z) : big_{std::move(x), std::move(y), std::move(z)} {
  make_small();
}

void IntegerVector::make_small() {
  fits_ = true;
  for (size_t i = 0; i < 3; ++i) {
    fits_ = fits_ && mpz_sizeinbase(big_[i].get_mpz_t(), 2) <= 62;
    small_[i] = fits_ ? big_[i].get_si() : 0;
  }
  approximated_ = true;
  for (size_t i = 0; i < 3; ++i) {
    approximated_ = approximated_ && mpz_sizeinbase(big_[i].get_mpz_t(), 2) <= 480;
    approx_[i] = approximated_ ? mpz_get_d(big_[i].get_mpz_t()) : 0;
  }
}

int sign_of_dot(const IntegerVector& a, const IntegerVector& b) {
  if (a.fits_small() && b.fits_small()) {
    // Coordinates below 2^62: each product below 2^124, the sum below 2^126, no wrap.
    __int128 d = static_cast<__int128>(a.small(0)) * b.small(0) + static_cast<__int128>(a.small(1)) * b.small(1) +
                 static_cast<__int128>(a.small(2)) * b.small(2);
    return d > 0 ? 1 : d < 0 ? -1 : 0;
  }
  if (a.approximated_ && b.approximated_) {
    // Each coordinate truncated (relative error below 2u, u = 2^-53), each product rounded, two
    // sums rounded: the double sum is within 7u * sum |a_i b_i| (plus O(u^2)) of the exact one.
    // Past 16u of that bound (with the bound's own rounding) the sign is the exact sign.
    const double p0 = a.approx_[0] * b.approx_[0], p1 = a.approx_[1] * b.approx_[1], p2 = a.approx_[2] * b.approx_[2];
    const double d = p0 + p1 + p2;
    const double bound = (std::abs(p0) + std::abs(p1) + std::abs(p2)) * 1.8e-15;
    if (d > bound) return 1;
    if (d < -bound) return -1;
  }
  mpz_class d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return sgn(d);
}

}  // namespace apart
