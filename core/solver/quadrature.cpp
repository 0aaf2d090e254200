#include "murk/core/solver/quadrature.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <stdexcept>

#include "murk/core/optics/phase_function.h"
#include "murk/core/solver/tables/level_symmetric_tables.h"

namespace murk::solver {

namespace {

constexpr double kPi = std::numbers::pi;

void check_counts(int polar, int azimuthal) {
  if (polar < 2 || polar % 2)
    throw std::invalid_argument("product set: polar count must be even and >= 2, got " +
                                std::to_string(polar));
  if (azimuthal < 4 || azimuthal % 4)
    throw std::invalid_argument("product set: azimuthal count must be a multiple of 4, got " +
                                std::to_string(azimuthal));
}

// Polar nodes mu (with weights) times equally spaced azimuths.
Quadrature product(const std::vector<double>& mu, const std::vector<double>& w, int azimuthal, std::string name) {
  Quadrature q;
  q.name = std::move(name);
  const double dphi = 2.0 * kPi / azimuthal;
  for (std::size_t i = 0; i < mu.size(); ++i) {
    const double s = std::sqrt(std::max(0.0, 1.0 - mu[i] * mu[i]));
    for (int j = 0; j < azimuthal; ++j) {
      const double phi = (j + 0.5) * dphi;
      q.ordinates.push_back({Eigen::Vector3d(s * std::cos(phi), s * std::sin(phi), mu[i]),
                             w[i] * dphi});
    }
  }
  return q;
}

}  // namespace

Quadrature product_set(int polar, int azimuthal) {
  check_counts(polar, azimuthal);
  std::vector<double> mu, w;
  optics::gauss_legendre(polar, mu, w);
  return product(mu, w, azimuthal, "product " + std::to_string(polar) + "x" + std::to_string(azimuthal));
}

Quadrature half_range_product_set(int polar, int azimuthal) {
  check_counts(polar, azimuthal);
  std::vector<double> x, wx;
  optics::gauss_legendre(polar / 2, x, wx);
  std::vector<double> mu, w;
  for (int side : {-1, 1})
    for (std::size_t i = 0; i < x.size(); ++i) {
      mu.push_back(side * 0.5 * (x[i] + 1.0));
      w.push_back(0.5 * wx[i]);
    }
  return product(mu, w, azimuthal, "half-range product " + std::to_string(polar) + "x" + std::to_string(azimuthal));
}

Quadrature level_symmetric(int n) {
  for (const auto& set : tables::kLevelSymmetricSets) {
    if (set.n != n) continue;
    Quadrature q;
    q.name = "S" + std::to_string(n);
    // Each first-octant point, reflected into all 8 octants; a point weight of 1
    // per octant becomes pi / 2 sr.
    for (int p = 0; p < set.points; ++p) {
      const auto& idx = set.point_index[p];
      const Eigen::Vector3d base(set.mu[idx[0] - 1], set.mu[idx[1] - 1], set.mu[idx[2] - 1]);
      const double w = set.weight[idx[3] - 1] * kPi / 2.0;
      for (int octant = 0; octant < 8; ++octant) {
        const Eigen::Vector3d sign(octant & 1 ? -1.0 : 1.0, octant & 2 ? -1.0 : 1.0,
                                   octant & 4 ? -1.0 : 1.0);
        q.ordinates.push_back({base.cwiseProduct(sign).normalized(), w});
      }
    }
    return q;
  }
  throw std::invalid_argument("level-symmetric S" + std::to_string(n) +
                              ": N must be one of 2, 4, ..., 16");
}

int product_set_sh_order(int polar, int azimuthal) { return std::min(polar - 1, azimuthal / 2 - 1); }

int product_set_azimuths(int sh_order) { return (2 * sh_order + 2 + 3) / 4 * 4; }

}  // namespace murk::solver
