#pragma once
// The typed, validated description of a scene, as the loader produces it from
// YAML (docs/scene-format.md). Spectral values are already on the scene's bands.
// Physics objects (water IOPs, phase functions, lights) are built from these
// structs; nothing here parses text.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "murk/core/optics/water_iop.h"
#include "murk/core/spectral/band_vector.h"
#include "murk/core/spectral/light_spectrum.h"

namespace murk::scene {

// Each description struct lists its fields in `fields` for the scene archive
// (core/scene/scene_archive.h): a field missing there is lost from volume
// files and content ids.

using Vec3 = Eigen::Vector3d;
using spectral::BandVector;
using spectral::Wavelengths;

enum class LateralBoundary { open, periodic };
enum class TopBoundary { open, water_surface };
enum class BottomBoundary { seabed, open };

struct DomainDesc {
  Vec3 min = Vec3::Zero();  // metres, z up
  Vec3 max = Vec3::Zero();
  LateralBoundary lateral = LateralBoundary::open;
  TopBoundary top = TopBoundary::open;
  BottomBoundary bottom = BottomBoundary::seabed;
  double water_index = 1.34;  // refractive index of sea water (for the surface)

  Vec3 size() const { return max - min; }
  bool contains(const Vec3& p, double tol = 1e-9) const;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.min, s.max, s.lateral, s.top, s.bottom, s.water_index);
  }
};

// A depth layer [z_min, z_max) with its own water, replacing the base water there.
struct LayerDesc {
  double z_min = 0.0, z_max = 0.0;
  optics::WaterDesc water;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.z_min, s.z_max, s.water);
  }
};

enum class PlumeShape { ellipsoid, box };
enum class PlumeProfile { uniform, gaussian };

// A sediment cloud: extra mineral particles (g/m^3) inside a shape.
struct PlumeDesc {
  PlumeShape shape = PlumeShape::ellipsoid;
  PlumeProfile profile = PlumeProfile::gaussian;
  Vec3 center = Vec3::Zero();
  Vec3 radii = Vec3::Ones();  // half-extents for a box
  double concentration_g_m3 = 0.0;  // at the centre (gaussian) or throughout (uniform)

  // Mineral concentration at p, g/m^3. Gaussian: c exp(-r^2 / 2), r the distance
  // in units of the radii (ellipsoid) or the largest scaled axis distance (box).
  double concentration_at(const Vec3& p) const;
  // The integral of the concentration along the segment from a to b, g/m^2,
  // in closed form where there is one: a Gaussian ellipsoid (error
  // functions), a uniform ellipsoid or box (the chord). A Gaussian box has
  // none (nullopt).
  std::optional<double> column(const Vec3& a, const Vec3& b) const;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.shape, s.profile, s.center, s.radii, s.concentration_g_m3);
  }
};

// Seeded procedural ripples: sum of `octaves` sinusoids around a main direction.
struct HeightfieldDesc {
  double amplitude_m = 0.0;
  double wavelength_m = 1.0;
  double direction_deg = 0.0;  // crest normal, from +x towards +y
  int octaves = 3;
  unsigned seed = 1;

  // Seabed height above the domain's floor at (x, y), in [-amplitude, amplitude].
  // Octave k has wavelength wavelength_m / 2^k, amplitude halving, and a
  // direction and phase drawn from the seed.
  double height_at(double x, double y) const;
  // The height there and its slope (dh/dx, dh/dy), exact: for shading normals.
  double height_and_slope(double x, double y, double& dhdx, double& dhdy) const;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.amplitude_m, s.wavelength_m, s.direction_deg, s.octaves, s.seed);
  }
};

struct SeabedDesc {
  std::string material;  // "sand", "mud", "rock", or "" when given as numbers
  BandVector albedo;
  std::optional<HeightfieldDesc> heightfield;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.material, s.albedo, s.heightfield);
  }
};

enum class CurveKind { polyline, catmull_rom };

// One point of a cable's burial profile: at arc length s_m along the
// centreline (from its first point), the cable has sunk depth_m below where
// its points put it: 0 lies as given, one radius half covered, two radii and
// more hidden (its top depth_m - 2 r below). Linear between points, constant
// beyond the ends.
struct BurialPoint {
  double s_m = 0.0, depth_m = 0.0;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.s_m, s.depth_m);
  }
};

struct CableDesc {
  std::string id;  // names the cable in ground truth and trajectories; unique in a scene ("" if not given)
  std::vector<Vec3> points;
  CurveKind curve = CurveKind::catmull_rom;
  double radius_m = 0.05;
  BandVector albedo;
  double burial_m = 0.0;  // depth of the cable's top below the seabed (0: lying on it)
  // When not empty, replaces burial_m: strictly increasing s_m (a scene's
  // `burial: [[s, d], ...]`, or its `sections`, which become one).
  std::vector<BurialPoint> burial_profile;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.id, s.points, s.curve, s.radius_m, s.albedo, s.burial_m, s.burial_profile);
  }
};

struct BoxDesc {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  BandVector albedo;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.min, s.max, s.albedo);
  }
};

struct RockDesc {
  Vec3 center = Vec3::Zero();
  double radius_m = 0.2;
  BandVector albedo;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.center, s.radius_m, s.albedo);
  }
};

struct ObjectDesc {
  std::string name;
  std::variant<CableDesc, BoxDesc, RockDesc> shape;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.name, s.shape);
  }
};

enum class Mount { world, vehicle };

// A point or spot light. A spot's cone falls off smoothly between inner and outer.
struct LampDesc {
  bool spot = false;
  Mount mount = Mount::world;
  Vec3 position = Vec3::Zero();      // world frame, or offset in the vehicle frame
  Vec3 direction = -Vec3::UnitZ();   // unit; world frame, or aim in the vehicle frame
  double inner_deg = 180.0, outer_deg = 180.0;  // half-angles; 180 for a point light
  // Radiant intensity on the axis, W/sr per band (from power_w or intensity_w_sr).
  BandVector intensity_w_sr;
  spectral::EmissionSpectrum spectrum;
  double power_w = 0.0;  // as given (0 if given as intensity)

  // Relative intensity at angle acos(cos_theta) off the axis: 1 inside the inner
  // cone, 0 outside the outer one, smoothstep between. A point light is 1 everywhere.
  double falloff(double cos_theta) const;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.spot, s.mount, s.position, s.direction, s.inner_deg, s.outer_deg, s.intensity_w_sr, s.spectrum, s.power_w);
  }
};

// Effective solid angle of a lamp's beam, integral of falloff over the sphere (sr).
double lamp_solid_angle(const LampDesc& lamp);

// Sun: a collimated beam. With a water_surface top it is refracted at the surface.
struct SunDesc {
  double zenith_deg = 0.0, azimuth_deg = 0.0;  // azimuth from +x towards +y
  // Irradiance on a plane normal to the beam, W/m^2 per band, above the surface
  // (water_surface top) or at the top of the domain (open top).
  BandVector irradiance_w_m2;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.zenith_deg, s.azimuth_deg, s.irradiance_w_m2);
  }
};

enum class SkyModel { uniform, cardioid };

// Diffuse sky radiance from the upper hemisphere, W/m^2/sr per band, above the
// surface. cardioid: L(theta) = L_zenith (1 + 2 cos theta) / 3 (Mobley 1994's model).
struct SkyDesc {
  SkyModel model = SkyModel::uniform;
  BandVector zenith_radiance_w_m2_sr;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.model, s.zenith_radiance_w_m2_sr);
  }
};

struct LightDesc {
  std::string name;
  std::variant<LampDesc, SunDesc, SkyDesc> light;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.name, s.light);
  }
};

// The vehicle's pose for solving (trajectories move it when rendering).
struct VehicleDesc {
  Vec3 position = Vec3::Zero();
  double yaw_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.position, s.yaw_deg, s.pitch_deg, s.roll_deg);
  }
};

enum class Quality { fast, standard, high };  // "default" in YAML is `standard`
std::string to_string(Quality q);

enum class QuadratureKind { level_symmetric, product };

// Solver settings as written: the preset plus any overrides.
struct SolverDesc {
  Quality quality = Quality::standard;
  std::optional<std::array<int, 3>> grid;
  std::optional<QuadratureKind> quadrature;
  std::optional<int> sn_order;       // level-symmetric S_N: N in {4, 6, ..., 16}
  std::optional<int> polar, azimuthal;  // product set
  std::optional<int> sh_order;
  std::optional<double> tolerance;
  std::optional<int> max_orders;
  std::optional<bool> delta_m;
  // The largest optical depth (scaled extinction K' times the voxel's side)
  // the planner lets a voxel have, on every axis (docs/solver.md, the grid).
  std::optional<double> voxel_optical_depth;
  // Periodic sides: the cells of a lamp's copies around a point whose first
  // scattering frames compute exactly (docs/solver.md, the veil).
  std::optional<int> veil_cells;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.quality, s.grid, s.quadrature, s.sn_order, s.polar, s.azimuthal, s.sh_order, s.tolerance, s.max_orders, s.delta_m,
      s.voxel_optical_depth, s.veil_cells);
  }
};

struct SceneDesc {
  std::string name;
  std::string description;
  Wavelengths wavelengths = Wavelengths::default_bands();
  DomainDesc domain;
  optics::WaterDesc water;
  std::vector<LayerDesc> layers;
  std::optional<PlumeDesc> plume;
  std::optional<SeabedDesc> seabed;
  std::vector<ObjectDesc> objects;
  std::vector<LightDesc> lights;
  VehicleDesc vehicle;
  SolverDesc solver;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.name, s.description, s.wavelengths, s.domain, s.water, s.layers, s.plume, s.seabed, s.objects, s.lights, s.vehicle, s.solver);
  }
};

// World position of a lamp (vehicle lamps through the scene's vehicle pose).
Vec3 world_position(const LampDesc& lamp, const VehicleDesc& vehicle);
// Rotation world_from_vehicle for yaw (about z), pitch (about y), roll (about x), in that order.
Eigen::Matrix3d world_from_vehicle(const VehicleDesc& vehicle);

// A human-readable summary of the scene (murk scene check).
std::string summary(const SceneDesc& scene);

}  // namespace murk::scene
