#include "annulus_modes.h"

#include <fftw3.h>

#include <cmath>
#include <new>
#include <stdexcept>
#include <string>

namespace annulus {

namespace {

  constexpr double kPi = 3.14159265358979323846264338327950288;

  // sin(x) / x, the damping of a mode by averaging over a sector.
  double sinc(double x)
  {
    return x == 0.0 ? 1.0 : std::sin(x) / x;
  }

}    // namespace

AzimuthalModes::AzimuthalModes(int ntheta) :
    ntheta_(ntheta), in_(nullptr), out_(nullptr), plan_(nullptr)
{
  if (ntheta < 1) throw std::invalid_argument("AzimuthalModes needs ntheta >= 1");
  in_ = static_cast<double *>(fftw_malloc(sizeof(double) * ntheta_));
  out_ = fftw_malloc(sizeof(fftw_complex) * (ntheta_ / 2 + 1));
  if (in_ && out_)
    plan_ = fftw_plan_dft_r2c_1d(ntheta_, in_, static_cast<fftw_complex *>(out_), FFTW_ESTIMATE);
  if (!plan_) {
    fftw_free(in_);
    fftw_free(out_);
    throw std::bad_alloc();
  }
}

AzimuthalModes::~AzimuthalModes()
{
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(out_);
  fftw_free(in_);
}

std::vector<double> AzimuthalModes::amplitudes(const std::vector<double> &sector_counts)
{
  if (sector_counts.size() != static_cast<std::size_t>(ntheta_))
    throw std::invalid_argument(
        "AzimuthalModes::amplitudes: " + std::to_string(sector_counts.size()) + " counts for " +
        std::to_string(ntheta_) + " sectors");
  std::vector<double> a(max_mode() + 1, 0.0);
  double total = 0.0;
  for (int k = 0; k < ntheta_; ++k) {
    in_[k] = sector_counts[k];
    total += sector_counts[k];
  }
  if (!(total > 0.0)) return a;
  fftw_execute(static_cast<fftw_plan>(plan_));
  const fftw_complex *c = static_cast<const fftw_complex *>(out_);
  const double c0 = c[0][0];    // the sum of the counts, up to rounding
  a[0] = 1.0;
  for (int m = 1; m <= max_mode(); ++m) {
    // The Nyquist mode of an even ntheta is real and appears once, not as a
    // pair m, ntheta - m.
    const double pair = (2 * m == ntheta_) ? 1.0 : 2.0;
    a[m] = pair * std::hypot(c[m][0], c[m][1]) / c0 / sinc(m * kPi / ntheta_);
  }
  return a;
}

double random_mode_amplitude(double grains)
{
  return grains > 0.0 ? std::sqrt(kPi / grains) : 0.0;
}

double random_mode_amplitude(double grains, int m, int ntheta)
{
  if (!(grains > 0.0) || m < 1 || ntheta < 1 || 2 * m > ntheta) return 0.0;
  const double s = sinc(m * kPi / ntheta);
  // Nyquist: a real Gaussian of variance 1/N, E|x| = sqrt(2 / (pi N)).
  if (2 * m == ntheta) return std::sqrt(2.0 / (kPi * grains)) / s;
  return std::sqrt(kPi / grains) / s;
}

}    // namespace annulus
