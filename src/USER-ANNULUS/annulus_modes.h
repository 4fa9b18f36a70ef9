// Azimuthal Fourier modes of the grain density, with FFTW (r2c): whether the
// flow is axisymmetric (toroidal rolls) or has broken symmetry.
// LAMMPS-free: used by fix annulus/ave and the reference engine.
#ifndef ANNULUS_MODES_H
#define ANNULUS_MODES_H

#include <vector>

namespace annulus {

// Relative amplitudes of the modes m = 0..ntheta/2 of a density sampled in
// ntheta equal azimuthal sectors: for n(theta) = n0 (1 + sum_m a_m
// cos(m theta + phi_m)), amplitudes()[m] = a_m (and [0] = 1 when n0 > 0).
// Sector averaging over a width 2 pi / ntheta damps mode m by
// sinc(m pi / ntheta) = sin(m pi / ntheta) / (m pi / ntheta) (and shifts its
// phase to the sector centres); the amplitudes are corrected for it:
// a_m = 2 |c_m| / (c_0 sinc(m pi / ntheta)) with c the DFT of the counts.
// Limits: modes m > ntheta/2 alias onto ntheta - m; the Nyquist mode
// m = ntheta/2 of an even ntheta is real (no factor 2) and sees only
// a_m |cos(phi_m + pi/2)| = a_m |sin(phi_m)| (sector 0 starting at theta = 0).
// Counts are non-negative; when they sum to <= 0 all amplitudes are 0.
// The FFTW plan is made once, in the constructor (not thread-safe; one
// object per thread). Throws std::invalid_argument on ntheta < 1 or counts
// of the wrong size.
class AzimuthalModes {
 public:
  explicit AzimuthalModes(int ntheta);
  ~AzimuthalModes();
  AzimuthalModes(const AzimuthalModes &) = delete;
  AzimuthalModes &operator=(const AzimuthalModes &) = delete;

  int ntheta() const { return ntheta_; }
  int max_mode() const { return ntheta_ / 2; }
  std::vector<double> amplitudes(const std::vector<double> &sector_counts);

 private:
  int ntheta_;
  double *in_;
  void *out_;     // fftw_complex[ntheta/2 + 1]
  void *plan_;    // fftw_plan
};

// Expected relative amplitude of any mode m >= 1 for N grains placed at
// random in the azimuth: sqrt(pi / N) (the mean of a Rayleigh variable with
// sigma^2 = 2/N), the noise floor against which a mode is judged. This is
// the floor of the exact (unbinned) amplitude 2 |sum_j exp(i m theta_j)| / N.
double random_mode_amplitude(double grains);
// The same floor for amplitudes()[m] of N random grains in ntheta sectors,
// which carries the 1/sinc(m pi / ntheta) correction: sqrt(pi / N) / sinc
// for 1 <= m < ntheta/2, and sqrt(2 / (pi N)) / sinc(pi / 2) for the Nyquist
// mode (a real Gaussian); 0 for m outside 1..ntheta/2.
double random_mode_amplitude(double grains, int m, int ntheta);

}    // namespace annulus

#endif
