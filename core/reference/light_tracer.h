#pragma once
// Downwelling irradiance from photons traced forward from the lamps: for a
// place the backward paths reach badly, where a scene's light arrives after
// many forward scatterings from a lamp (a thick turbid layer over the seabed:
// docs/tradeoff.md, turbid_plume). A backward path must find the lamp's
// neighbourhood from there; a photon simply goes where the light goes.
// E_d at a point is estimated over a small horizontal disk centred on it
// (flux crossing downward, per area): exact for the disk, and for the point
// up to the field's curvature across the disk (second order in its radius).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "murk/core/reference/path_tracer.h"
#include "murk/core/scene/scene_desc.h"

namespace murk::reference {

struct ForwardOptions {
  std::uint64_t seed = 1;
  long long photons = 1000000;  // per band
  int batches = 16;             // the standard errors come from the batches' spread
  double radius_m = 0.05;       // of the disks
  int threads = 0;              // 0: all cores
  int max_depth = 10000;
};

// E_d per point and band, with standard errors. Throws std::invalid_argument
// for a scene lit by the sun (its photons are not emitted) or without lamps.
std::vector<Estimate> forward_downwelling(const scene::SceneDesc& scene,
                                          const std::vector<Eigen::Vector3d>& points,
                                          const ForwardOptions& options);

}  // namespace murk::reference
