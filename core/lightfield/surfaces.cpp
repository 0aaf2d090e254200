// Where a ray ends: the radiance a lit surface (Lambertian, lit by the direct
// beams and the solve's diffuse seabed irradiance) or, at the top, the sky and
// the water surface's reflection send back along it; and the direct beams at a
// point.

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "murk/core/lightfield/light_field_internal.h"
#include "murk/core/optics/interface.h"
#include "murk/core/scene/boundaries.h"

namespace murk::lightfield {
namespace detail {
namespace {

// Occlusion by the objects of a seabed point's diffuse light (a cable's
// contact shadow): the cosine-weighted share of q's sky that no object blocks,
// the diffuse radiance taken as isotropic (daylight; the lamps' light comes
// from their side: glow_occlusion.cpp). The solve's seabed irradiance is a
// column's mean, and objects are thinner than a voxel, so it has none of it.
// Only the directions objects can block are traced (occlusion_band), each up
// to where it rises above the objects' top.
constexpr int kOcclusionRays = 16;

float open_sky(const LightField::Shared& s, const Vec3& q) {
  const double band = occlusion_band(s, q);  // cos^2 of the band's top zenith angle
  if (band < kMinOcclusion) return 1.0f;
  const double h = s.clearance.top - q.z(), spin = occlusion_spin(q);
  int blocked = 0;
  for (int i = 0; i < kOcclusionRays; ++i) {
    // sin^2 of the zenith angle is uniform under cosine weighting; the azimuth
    // is i's base-2 radical inverse.
    const double s2 = 1.0 - band + band * (i + 0.5) / kOcclusionRays;
    const double sin_t = std::sqrt(s2), cos_t = std::sqrt(std::max(0.0, 1.0 - s2));
    const double phi = 2.0 * kPi * (radical_inverse(static_cast<unsigned>(i)) + spin);
    const Vec3 u(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t);
    if (s.objects.intersect(q, u, 1e-6, h / std::max(cos_t, 1e-3))) ++blocked;
  }
  return static_cast<float>(1.0 - band * blocked / kOcclusionRays);
}

// Radiance leaving a Lambertian surface point q with normal n, which receives
// `open_first` of the veiled lamps' first scattering per point and `open_rest`
// of the columns' diffuse irradiance (shares of the seabed's irradiance there).
void lambertian(const LightField::Shared& s, const LightField::Pose& pose, const Vec3& q,
                const Vec3& n, const float* albedo, float* out, float open_rest, float open_first) {
  float e[kMaxStride], diffuse[kMaxStride];
  const int st = s.stride;
  for (int k = 0; k < st; ++k) e[k] = diffuse[k] = 0.0f;
  each_beam(s, pose, q + 1e-6 * n, [&](const Vec3& d, const float* irr) {
    const auto c = static_cast<float>(std::max(0.0, -d.dot(n)));
    for (int k = 0; k < st; ++k) e[k] += irr[k] * c;
  });
  // Diffuse light from the solved seabed irradiance under q, and the lamps'
  // first scattering per point.
  float first[kMaxStride];
  for (int k = 0; k < st; ++k) first[k] = 0.0f;
  column_lookup(s, pose.seabed, q, diffuse);
  s.seabed_first_world.add(q, first);
  s.seabed_first_vehicle.add(pose.moved ? pose.to_solve(s, q) : q, first);
  for (int k = 0; k < st; ++k) diffuse[k] = std::max(open_rest * diffuse[k] + open_first * first[k], 0.0f);
  for (int k = 0; k < st; ++k) out[k] = albedo[k] * static_cast<float>(1.0 / kPi) * (e[k] + diffuse[k]);
}

}  // namespace
}  // namespace detail

using detail::each_beam;
using detail::kMaxStride;
using detail::lambertian;
using detail::Vec3;

void LightField::direct_beams(const Eigen::Vector3d& p, std::vector<Beam>& out) const {
  std::size_t n = 0;
  each_beam(*shared_, *pose_, p, [&](const Vec3& d, const float* e) {
    if (out.size() <= n) out.emplace_back();
    out[n].direction = d;
    out[n].irradiance.assign(e, e + shared_->stride);
    ++n;
  });
  out.resize(n);
}

void LightField::end_radiance(const RayStop& stop, const Eigen::Vector3d& d,
                              std::span<float> out) const {
  end_radiance_at(stop, d, 0, true, out);
}

void LightField::end_radiance_at(const RayStop& stop, const Eigen::Vector3d& d, int depth,
                                 bool with_veil, std::span<float> out) const {
  const Shared& s = *shared_;
  const scene::SceneDesc& sc = s.scene;
  for (int k = 0; k < s.stride; ++k) out[k] = 0.0f;
  switch (stop.end) {
    case RayEnd::none:
      return;
    case RayEnd::object: {
      float albedo[kMaxStride] = {};
      const auto& a = s.objects.albedo(std::size_t(stop.object));
      for (int k = 0; k < s.nb; ++k) albedo[k] = s.visible[k] * static_cast<float>(a[k]);
      const float first = detail::open_to_lamps(s, *pose_, stop.point, stop.normal, true);
      // A surface tilted away from the zenith sees the share (1 + n_z) / 2 of isotropic light.
      const float rest = s.glow_shades_all ? first : static_cast<float>(0.5 * (1.0 + stop.normal.z()));
      lambertian(s, *pose_, stop.point, stop.normal, albedo, out.data(), rest, first);
      return;
    }
    case RayEnd::seabed: {
      if (!sc.seabed) return;
      Vec3 q = stop.point;
      q.z() = s.grid.origin.z();
      Vec3 normal = Vec3::UnitZ();
      if (sc.seabed->heightfield) {
        // Ripples shade the seabed (their normal, and their height for shadows);
        // the ray still stops at the mean seabed, since they are centimetres high.
        double hx, hy;
        const double height = sc.seabed->heightfield->height_and_slope(q.x(), q.y(), hx, hy);
        normal = Vec3(-hx, -hy, 1.0).normalized();
        q.z() += std::max(0.0, height);
      }
      const float first = detail::open_to_lamps(s, *pose_, q, normal, false);
      const float rest = s.glow_shades_all ? first : static_cast<float>(0.5 * (1.0 + normal.z())) * detail::open_sky(s, q);
      lambertian(s, *pose_, q, normal, s.seabed_albedo.data(), out.data(), rest, first);
      return;
    }
    case RayEnd::top: {
      const Vec3 travel = -d;
      for (int k = 0; k < s.nb; ++k)
        out[k] = s.visible[k] *
                 static_cast<float>(scene::sky_radiance_in_water(sc, s.bounds, k, travel));
      if (s.bounds.water_surface && depth < 3) {
        // What the surface reflects down along `travel` came up along its mirror.
        const auto r =
            static_cast<float>(optics::fresnel_reflectance(d.z(), s.bounds.water_index, 1.0));
        Vec3 mirror = d;
        mirror.z() = -mirror.z();
        Vec3 q = stop.point;
        q.z() = std::min(q.z(), s.grid.origin.z() + s.grid.extent().z() - 1e-9 * s.grid.voxel.z());
        float up[kMaxStride];
        radiance_into(q, mirror, depth + 1, with_veil, std::span<float>(up, std::size_t(s.stride)),
                      nullptr);
        for (int k = 0; k < s.stride; ++k) out[k] += r * up[k];
      }
      return;
    }
  }
}

}  // namespace murk::lightfield
