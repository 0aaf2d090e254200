#pragma once
// The reference: an unbiased Monte Carlo volumetric path tracer over the same
// scene description as the solver, with the exact phase functions (no delta-M),
// delta tracking through layers and plumes, next-event estimation to lamps and
// the sun, Lambertian seabed and objects, open and periodic sides, a Fresnel
// water surface, and Russian roulette. Paths start at the detector and run
// backwards. Every estimate comes with its standard error from independent,
// separately seeded batches, so results do not depend on the thread count.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "murk/core/scene/scene_desc.h"

namespace murk::reference {

struct ReferenceOptions {
  std::uint64_t seed = 1;
  long long paths = 200000;  // per estimate and band
  int batches = 20;
  int threads = 0;  // 0: all cores
  int max_depth = 10000;
};

// Mean and standard error per band.
struct Estimate {
  std::vector<double> mean, stderr_;
};

struct ReferenceProbe {
  Eigen::Vector3d point;
  // Totals including the direct beams (deltas, added per batch: exact, or
  // through a plume a ratio-tracking estimate whose spread the errors include).
  Estimate e_down, e_up, e_scalar;
  std::vector<double> direct_scalar;
  std::vector<Estimate> radiance;  // per requested direction: arriving from it, diffuse only
};

ReferenceProbe reference_probe(const scene::SceneDesc& scene, const Eigen::Vector3d& point,
                               const std::vector<Eigen::Vector3d>& directions,
                               const ReferenceOptions& options);

}  // namespace murk::reference
