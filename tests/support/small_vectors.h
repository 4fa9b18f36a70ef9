// Small fixed vectors for the tests' collision checks (positions,
// velocities, spins, and other short states): element-wise sums and
// scalings, and the dot and cross products of three-vectors. Bring them in
// with `using namespace annulus::test_vectors;`.
#ifndef ANNULUS_TEST_SMALL_VECTORS_H
#define ANNULUS_TEST_SMALL_VECTORS_H

#include <array>
#include <cmath>
#include <cstddef>

namespace annulus::test_vectors {

template <std::size_t N>
std::array<double, N> operator+(std::array<double, N> a, const std::array<double, N> &b)
{
  for (std::size_t i = 0; i < N; ++i) a[i] += b[i];
  return a;
}
template <std::size_t N>
std::array<double, N> operator-(std::array<double, N> a, const std::array<double, N> &b)
{
  for (std::size_t i = 0; i < N; ++i) a[i] -= b[i];
  return a;
}
template <std::size_t N> std::array<double, N> operator*(double f, std::array<double, N> a)
{
  for (double &x : a) x *= f;
  return a;
}

using Vec = std::array<double, 3>;
inline double dot(const Vec &a, const Vec &b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec cross(const Vec &a, const Vec &b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec &a)
{
  return std::sqrt(dot(a, a));
}

}    // namespace annulus::test_vectors

#endif
