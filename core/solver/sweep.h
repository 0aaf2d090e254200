#pragma once
// One transport sweep of every ordinate through the grid for one band, and the
// scattering that turns its result into the next order's sources. Together they
// are the operator T of source iteration x <- b + T x.
//
// Each voxel's balance is exact (inflow + source = outflow + collisions); the
// closure that completes it is a positive weighted diamond difference
// (voxel_closure.h).

#include <Eigen/Core>
#include <vector>

#include "murk/core/scene/boundaries.h"
#include "murk/core/solver/grid.h"
#include "murk/core/solver/medium.h"
#include "murk/core/solver/quadrature.h"
#include "murk/core/solver/voxel_closure.h"

namespace murk::solver {

// Everything a band's sweeps share.
struct SweepSetup {
  const Grid* grid = nullptr;
  const scene::Boundaries* bounds = nullptr;
  const Quadrature* quad = nullptr;
  const BandMedium* medium = nullptr;
  int ncoef = 0;
  Eigen::MatrixXf eval;     // nd x ncoef: Y_c(omega_m), shifted so scattering conserves energy exactly
  Eigen::MatrixXf project;  // ncoef x nd: w_m Y_c(omega_m)
  std::vector<int> mirror;  // the ordinate reflected in z
  std::vector<double> surface_reflectance;  // per ordinate going up: Fresnel at the top (0 when open)
  std::vector<double> seabed_albedo;        // per column (empty without a seabed)
  std::vector<ClosureTable> closure;        // per ordinate, over the band's sigma_t
  // sum of w |mu_z| over the upward ordinates: pi for an exact quadrature. A
  // Lambertian surface of exitance M sends radiance M / this, so that the
  // quadrature carries exactly M.
  double hemisphere = 3.14159265358979;
  // Threads that share the ordinates of one sweep (when there are fewer bands than cores).
  int threads = 1;
};

SweepSetup make_sweep_setup(const Grid& g, const scene::Boundaries& b, const Quadrature& q,
                            const BandMedium& m, const std::vector<double>& seabed_albedo);

// The unknowns of source iteration: volume sources and boundary inflows.
struct TransportState {
  Eigen::MatrixXf source;      // ncoef x voxels: SH moments of the source G, W m^-3 sr^-1
  std::vector<double> seabed;  // outgoing Lambertian radiance per column, W m^-2 sr^-1
  std::vector<float> top_in;   // [ordinate * columns + column]: radiance entering at the top
  std::vector<float> x_in, y_in;  // periodic sides: [ordinate * face cells + cell]

  void resize(const SweepSetup& s);
  void set_zero();
  // Power it carries into the sweep, W (its "size" for convergence tests).
  double power(const SweepSetup& s) const;
  void axpy(float a, const TransportState& x);  // this += a x
  void assign_difference(const TransportState& a, const TransportState& b);  // this = a - b, same shapes
};

struct SweepResult {
  Eigen::MatrixXf moments;        // ncoef x voxels: SH moments of the voxel-mean radiance
  std::vector<double> seabed_in;  // irradiance reaching each seabed column, W/m^2
  std::vector<float> top_out;     // [ordinate * columns + column], ordinates going up
  std::vector<float> x_out, y_out;
  double absorbed = 0.0;  // W absorbed in the water
  double escaped = 0.0;   // W out through open faces (and transmitted through the surface)
  double seabed_absorbed = 0.0;

  // Scratch: the source at every ordinate and the voxel-mean radiance, voxels x nd.
  Eigen::MatrixXf source_at, mean_radiance;
};

// Sweeps every ordinate with the sources and inflows of x.
void sweep(const SweepSetup& s, const TransportState& x, SweepResult& out);

// T: the next order's state from a sweep (scattering, Lambertian seabed,
// surface reflection, periodic hand-over).
void scatter(const SweepSetup& s, const SweepResult& r, TransportState& next);
// The part of T that moves light without a collision: the water surface's
// reflection and the periodic hand-over (next's top_in, x_in and y_in).
void hand_over(const SweepSetup& s, const SweepResult& r, TransportState& next);

}  // namespace murk::solver
