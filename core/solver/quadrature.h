#pragma once
// Angular quadratures for the discrete ordinates method: a set of unit
// directions with weights summing to 4 pi, symmetric under the 48 reflections
// and permutations of the axes (level-symmetric) or under the 8 octant
// reflections (product sets).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace murk::solver {

struct Ordinate {
  Eigen::Vector3d omega;  // unit direction of travel
  double weight;          // solid angle it stands for, sr
};

struct Quadrature {
  std::string name;  // "S8", "product 8x16"
  std::vector<Ordinate> ordinates;

  std::size_t size() const { return ordinates.size(); }
  // Sum over ordinates of w f(omega): approximates the integral over the sphere.
  template <class F>
  double integrate(F f) const {
    double s = 0.0;
    for (const auto& o : ordinates) s += o.weight * f(o.omega);
    return s;
  }
};

// Level-symmetric S_N, N in {2, 4, ..., 16}: N (N + 2) directions, from the
// published LQn tables. Throws std::invalid_argument for other N.
Quadrature level_symmetric(int n);

// Gauss-Legendre in mu = cos(polar angle) (`polar` nodes on [-1, 1], even) times
// `azimuthal` equally spaced, half-step-offset azimuths (a multiple of 4, so no
// ordinate lies in a coordinate plane and the set is octant-symmetric).
// Refines the polar angle where forward-peaked phase functions need it.
Quadrature product_set(int polar, int azimuthal);

// The same, with Gauss-Legendre on each hemisphere apart (`polar` / 2 nodes on
// [0, 1] and on [-1, 0]): exact for the half-range moments of mu up to
// polar - 1, so planar irradiances of a field that is smooth on each
// hemisphere but not across the horizon (a uniform sky, a thin slab's grazing
// glow) are exact or nearly, where full-range nodes are not (docs/validation.md).
Quadrature half_range_product_set(int polar, int azimuthal);

// The highest SH order a product set carries: a harmonic of degree l needs
// more than l polar nodes, and one of order m more than 2 m azimuths.
int product_set_sh_order(int polar, int azimuthal);
// The fewest azimuths (a multiple of 4) that carry SH order `sh_order`.
int product_set_azimuths(int sh_order);

}  // namespace murk::solver
