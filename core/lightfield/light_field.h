#pragma once
// Radiance and irradiance anywhere in a solved volume, with the vehicle at any
// pose (docs/renderer.md):
// - direct beams from every light at the point (exact Beer-Lambert with the
//   delta-M scaled extinction, spot cones, inverse squares, shadows);
// - the diffuse field, marched back along the ray through the stored SH
//   sources with the same transfer law as the sweeps (ringing clamped at 0);
// - in a split volume (SolvedVolume::vehicle_split), the vehicle lamps' first
//   scattering computed along the ray for the vehicle's pose, with the exact
//   phase function (the backscatter veil), and their higher orders taken from
//   the solve moved with the vehicle: shifted horizontally and turned with its
//   heading. That reuse assumes laterally uniform water and a flat seabed at
//   the solved altitude; pitch, roll and altitude changes are not moved;
// - in a volume with world_split, the world lamps' first scattering the same
//   way (they stay put), which no SH order carries in forward-peaked water.
//   Irradiances (probe) integrate that veil with the phase functions less
//   their delta-M peak: the cut peak travels with the direct beams.
// The implementation, one concept a file, is mapped in light_field_internal.h.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "murk/core/scene/geometry.h"
#include "murk/core/solver/solver.h"

namespace murk::lightfield {

// The surface a ray ends on.
struct SurfaceHit {
  double distance = 0.0;  // infinity when the ray leaves without hitting one
  int object = -1;        // index into SceneDesc::objects; -1 for the seabed or none
};

struct ProbeResult {
  Eigen::Vector3d point;
  // Per band, W/m^2: downwelling and upwelling planar, and scalar irradiance
  // (direct beams included), and the direct parts alone.
  std::vector<double> e_down, e_up, e_scalar, direct_down, direct_up, direct_scalar;
  // Per requested direction, per band: radiance arriving from that direction
  // (diffuse; direct beams are deltas and appear only in the irradiances).
  std::vector<std::vector<double>> radiance;
};

// Where a ray from inside the water ends.
enum class RayEnd { none, seabed, object, top };

struct RayStop {
  RayEnd end = RayEnd::none;
  double t = 0.0;  // distance to the surface, or to where the ray leaves the grid
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  int object = -1;
  bool surface() const { return end == RayEnd::seabed || end == RayEnd::object; }
};

class LightField {
 public:
  // With the vehicle where the volume was solved. Keeps what it needs: the
  // volume need not outlive the field.
  explicit LightField(const solver::SolvedVolume& volume);

  // This field with the vehicle (its lamps, and their scattered light) at
  // `vehicle`. Cheap: the solved data are shared.
  LightField moved(const scene::VehicleDesc& vehicle) const;
  void set_vehicle(const scene::VehicleDesc& vehicle) { *this = moved(vehicle); }
  const scene::VehicleDesc& vehicle() const;

  int bands() const;
  // The length of the float spans below: bands() rounded up to a multiple of 4
  // (the padding stays 0).
  int band_stride() const;
  const scene::SceneDesc& scene() const;
  bool uniform_water() const;
  // The scaled extinction K' (delta-M) and the unscaled one c = a + b of band
  // k at p, 1/m.
  double extinction(int band, const Eigen::Vector3d& p) const;
  double unscaled_extinction(int band, const Eigen::Vector3d& p) const;

  // Diffuse radiance arriving at p from direction `from` (unit, pointing away
  // from p), per band: in-scattered light along the ray plus the surface it
  // ends on, lit by the direct beams at the hit point and the diffuse
  // irradiance of the solve. `hit`, if given, receives that surface.
  std::vector<double> radiance(const Eigen::Vector3d& p, const Eigen::Vector3d& from,
                               SurfaceHit* hit = nullptr) const;
  // Irradiances at p, integrating the diffuse radiance over a product set of
  // polar x 2 polar directions, Gauss-Legendre on each hemisphere. 32 polar
  // nodes: at 16 a spot's scattered light in periodic water was sampled up to
  // 3 points of error off (docs/validation.md); 64 moves them by < 1 point.
  ProbeResult probe(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& directions,
                    int polar = 32) const;

  // The pieces of radiance(), for the renderer. Spans hold band_stride() floats.
  // radiance = in_scattered + transmittance * end_radiance.
  RayStop trace(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const;
  // exp(-integral of K' ds) from p to p + t d, per band; `unscaled`, if not
  // empty, receives exp(-integral of c ds) (c = a + b: no peak cut out).
  void transmittance(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                     std::span<float> out, std::span<float> unscaled = {}) const;
  // Light scattered toward p into the ray p + s d, 0 <= s <= t, attenuated on
  // the way to p (W m^-2 sr^-1). `rate`, if not empty, receives its derivative
  // with respect to t at t (what a slightly longer ray would add per metre).
  void in_scattered(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                    std::span<float> out, std::span<float> rate = {}) const;
  // Radiance leaving the ray's end back along -d, not attenuated: a lit
  // surface, or at the top the sky and what the water surface reflects.
  void end_radiance(const RayStop& stop, const Eigen::Vector3d& d, std::span<float> out) const;
  // Direct irradiance from every light at p (shadowed, attenuated), reusing
  // out's storage.
  struct Beam {
    Eigen::Vector3d direction;      // of travel
    std::vector<float> irradiance;  // band_stride(), W/m^2 on a plane facing the beam
  };
  void direct_beams(const Eigen::Vector3d& p, std::vector<Beam>& out) const;

  // The two parts of in_scattered, each added to out (and rate): the light of
  // the stored sources (the lights that stay put and the vehicle lamps'
  // higher orders), and the veiled lamps' first scattering for this pose (the
  // vehicle lamps in a split volume, the world lamps with world_split).
  // add_lamp_veil's `peak`, if not empty, receives the share of the lamps'
  // veil that scattered in the forward peak on its way to p (attenuated with
  // K', not c: it arrives, but blurred), which a frame blurs; see lamp_images.
  void add_stored_light(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                        std::span<float> out, std::span<float> rate = {}) const;
  // The veiled lamps, and the periodic copies the veil computes, as seen from
  // p: which (an index among the veiled lamps, and the copy's lateral cell),
  // where each is and its intensity toward p (W/sr per band, the stride's
  // floats). A frame that sees one draws a share `weight` (per band) of its
  // forward peak's light as a point, blurred with the rest of what scattered
  // in the peak (sharp without the blur); given those as `drawn`, add_lamp_veil leaves
  // that share out of their veil (less weight times optics::DeltaMPeak::peak
  // in the phase functions). In the small-angle limit it is the same light:
  // one peak scattering at a fraction u of the way from the camera turns the
  // apparent direction by theta (1 - u). Drawn so, the peak is counted once
  // per photon that arrives, where the veil counts every scattering of a
  // photon in it (attenuated with K'), which matters where a photon likely
  // scattered in it more than once.
  struct LampImage {
    int lamp = 0;
    Eigen::Vector2i copy = Eigen::Vector2i::Zero();
    Eigen::Vector3d position;
    std::vector<float> intensity;
    std::vector<float> weight;  // per band, the share drawn as a point (0 to 1)
  };
  void lamp_images(const Eigen::Vector3d& p, std::vector<LampImage>& out) const;
  void add_lamp_veil(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                     std::span<float> out, std::span<float> rate = {}, std::span<float> peak = {},
                     std::span<const LampImage> drawn = {}) const;

  struct Shared;
  struct Pose;

 private:
  LightField(std::shared_ptr<const Shared> shared, std::shared_ptr<const Pose> pose)
      : shared_(std::move(shared)), pose_(std::move(pose)) {}
  // with_veil false: without the veiled lamps' first scattering (probe()
  // integrates it apart).
  void radiance_into(const Eigen::Vector3d& p, const Eigen::Vector3d& from, int depth,
                     bool with_veil, std::span<float> out, RayStop* stop) const;
  void end_radiance_at(const RayStop& stop, const Eigen::Vector3d& d, int depth, bool with_veil,
                       std::span<float> out) const;
  // Adds the first scattering of veil lamp `lamp`'s copy `copy` (cells from
  // the lamp; 0 with open sides) arriving at p from `from`, with the phase
  // functions less their delta-M peak, and what the water surface reflects of it. `objects`
  // false: as if no object stood in the way.
  void veil_into(const Eigen::Vector3d& p, const Eigen::Vector3d& from, int lamp,
                 const Eigen::Vector2i& copy, int depth, float* out, bool objects = true) const;
  // The veiled lamps' first scattering at p, integrated on a set pointed at
  // each lamp (and its copies within veil_cells + 1 cells): adds the planar
  // irradiances from above and below and the scalar one to each non-null
  // array (doubles, per band). `vehicle`: only the vehicle lamps (1), only
  // the world lamps (0), or both (-1).
  void add_lamp_first(const Eigen::Vector3d& p, int polar, int vehicle, bool objects, double* e_down,
                      double* e_up, double* e_scalar) const;
  // Where a ray ends, the objects left out.
  RayStop trace_water(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const;
  // Fills Shared::seabed_first_* (the constructor, before the field is shared).
  void build_seabed_first(Shared& s) const;

  std::shared_ptr<const Shared> shared_;
  std::shared_ptr<const Pose> pose_;
};

}  // namespace murk::lightfield
