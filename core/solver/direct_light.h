#pragma once
// First order: "loading the medium" with direct light. Rays from each lamp
// toward every boundary patch (their solid angles tile the sphere exactly) and
// parallel sun rays through the top carry each band's power through the voxels;
// every segment deposits what collides in it. Conservation is exact by
// construction: emitted = collided + seabed + objects + escaped + lost.

#include <Eigen/Core>
#include <vector>

#include "murk/core/scene/boundaries.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/scene/scene_desc.h"
#include "murk/core/solver/grid.h"
#include "murk/core/solver/medium.h"

namespace murk::solver {

// Collisions of one light's direct beam, for every band.
// With periodic sides and LoadOptions::near_cells >= 0, a lamp's collisions are
// kept in two parts: those of its copies within near_cells cells of the voxel
// (in x and y; the lamp itself is cell 0), and those of the farther copies.
// The directions the collided light travelled are kept as their spherical
// harmonic moments up to the solve's order, which is what the truncated phase
// function's first scattering needs: a single mean direction cannot hold light
// that arrives from several sides (a lamp's periodic copies all around a voxel,
// a surface's reflection), and the scattered light of a ring of horizontal
// beams is not that of an isotropic field.
struct LightLoad {
  int moments = 0;                     // (order + 1)^2 per voxel
  std::vector<double> collided;        // W, [voxel * bands + band]
  std::vector<float> direction;        // [voxel * moments + sh_index]: sum of collided power (all bands) x Y_lm
  std::vector<double> far_collided;    // the farther copies' part; empty unless split
  std::vector<float> far_direction;
};

struct DirectTallies {  // per band, W
  double emitted = 0, seabed = 0, objects_absorbed = 0, escaped = 0, lost = 0;
};

struct DirectLoad {
  int bands = 0;
  std::vector<LightLoad> lights;
  std::vector<double> seabed;            // incident W per column, [column * bands + band]
  std::vector<double> object_reflected;  // W re-emitted isotropically, [voxel * bands + band]
  std::vector<DirectTallies> tallies;    // per band
};

struct LoadOptions {
  int rays_per_patch = 4;  // per axis, per boundary face cell (lamps) or top cell (sun)
  int near_cells = -1;     // periodic sides, >= 0: split each lamp's collisions (LightLoad)
  int sh_order = 1;        // the order of LightLoad's direction moments
};

DirectLoad load_direct(const scene::SceneDesc& scene, const Grid& grid,
                       const scene::Boundaries& b, const std::vector<BandMedium>& media,
                       const scene::ObjectSet& objects, const LoadOptions& options);

// Direct irradiance at a point from every lamp and the sun, per band: the flux
// density on a plane facing each beam, and the beam's direction of travel.
struct DirectBeam {
  Eigen::Vector3d direction;
  std::vector<double> irradiance;  // W/m^2 per band
};
// In a periodic slab the lamps' periodic copies light every point too (the
// loading folds their light in by wrapping rays around the sides); objects
// shadow only the lamp itself, as in the reference.
std::vector<DirectBeam> direct_beams_at(const scene::SceneDesc& scene, const Grid& grid,
                                        const scene::Boundaries& b,
                                        const std::vector<BandMedium>& media,
                                        const scene::ObjectSet& objects, const Eigen::Vector3d& p);
// The same with the lamps' copies given (lamp_images), for callers at many
// points (seven parameters: the solved context the first overload takes, and
// the copies it would compute).
std::vector<DirectBeam> direct_beams_at(const scene::SceneDesc& scene, const Grid& grid,
                                        const scene::Boundaries& b,
                                        const std::vector<BandMedium>& media,
                                        const scene::ObjectSet& objects,
                                        const std::vector<Eigen::Vector3d>& images, const Eigen::Vector3d& p);

// Lateral offsets of the periodic copies of a lamp whose direct light matters:
// the lamp itself (zero) first, then the copies by increasing distance, out to
// kLampImageDepth optical depths of the clearest band (K'), at most
// kMaxLampImages cells either way. Just {0} with open sides.
// Frames need less: copies past kFrameLampImageDepth together add about 1e-4
// of the lamp's own light on the seabed below it (the sum beyond depth tau
// goes as E1(tau)), far below a frame's quantisation, and in periodic scenes
// the copies were most of a frame's surface time.
inline constexpr double kLampImageDepth = 12.0;  // e^-12 = 6e-6
inline constexpr double kFrameLampImageDepth = 7.0;
inline constexpr int kMaxLampImages = 24;
std::vector<Eigen::Vector3d> lamp_images(const Grid& grid, const scene::Boundaries& b,
                                         const std::vector<BandMedium>& media,
                                         double depth = kLampImageDepth);

}  // namespace murk::solver
