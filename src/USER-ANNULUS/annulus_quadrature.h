// Gauss-Legendre quadrature on [0, 1]. LAMMPS-free and header-only: used by
// the binning's overlap volumes and by the tests' reference integrals.
#ifndef ANNULUS_QUADRATURE_H
#define ANNULUS_QUADRATURE_H

#include <cmath>
#include <vector>

namespace annulus {

struct GaussLegendre {
  std::vector<double> node, weight;    // the weights add up to 1
};

// The n-point rule, exact for polynomials of degree 2n - 1; the nodes are
// the roots of the Legendre polynomial P_n, found by Newton iteration.
inline GaussLegendre gauss_legendre(int n)
{
  constexpr double kPi = 3.14159265358979323846264338327950288;
  GaussLegendre rule;
  rule.node.assign(n, 0.0);
  rule.weight.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::fabs(step) < 1e-17) break;
    }
    rule.node[i] = 0.5 * (1.0 - x);
    rule.weight[i] = 1.0 / ((1.0 - x * x) * dp * dp);    // (2 / ((1-x^2) P'^2)) / 2
  }
  return rule;
}

}    // namespace annulus

#endif
