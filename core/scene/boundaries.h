#pragma once
// The domain's boundaries as light meets them: periodic or open sides, a
// Fresnel water surface or an open top, a seabed or an open bottom; and what
// crosses the water surface from above (the sun's refracted beam, the sky's
// radiance in Snell's window). Shared by the solver, the light field and the
// reference.

#include <Eigen/Core>

#include "murk/core/scene/scene_desc.h"

namespace murk::scene {

struct Boundaries {
  bool periodic_x = false, periodic_y = false;
  bool water_surface = false;  // top: Fresnel interface; else open
  bool seabed = true;          // bottom: Lambertian seabed; else open
  double water_index = 1.34;
};
Boundaries boundaries_of(const DomainDesc& domain);

// Downwelling radiance the sky sends into the water in direction omega (omega.z < 0),
// per band, W m^-2 sr^-1; zero without a sky.
double sky_radiance_in_water(const SceneDesc& scene, const Boundaries& b, int band,
                             const Eigen::Vector3d& omega);

// The sun's direction of travel in the water (refracted at a water_surface top),
// and the fraction of its horizontal irradiance that enters.
struct SunInWater {
  Eigen::Vector3d direction;
  double transmitted = 1.0;  // Fresnel transmission (1 for an open top)
  double cos_air = 1.0;      // cosine of the zenith angle above the surface
};
SunInWater sun_in_water(const SunDesc& sun, const Boundaries& b);

// Whether a beam entering through the top reaches p travelling along `travel`
// (travel.z < 0): always across periodic sides; with open sides only if the
// straight path up to the top stays inside the box [lo, hi], since light that
// would come in through an open side never does (the solver's load and the
// reference trace the sun from the top face).
bool reaches_from_top(const Boundaries& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      const Eigen::Vector3d& p, const Eigen::Vector3d& travel);

}  // namespace murk::scene
