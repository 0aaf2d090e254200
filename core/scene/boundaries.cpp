#include "murk/core/scene/boundaries.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "murk/core/optics/interface.h"

namespace murk::scene {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

Boundaries boundaries_of(const scene::DomainDesc& d) {
  Boundaries b;
  b.periodic_x = b.periodic_y = d.lateral == scene::LateralBoundary::periodic;
  b.water_surface = d.top == scene::TopBoundary::water_surface;
  b.seabed = d.bottom == scene::BottomBoundary::seabed;
  b.water_index = d.water_index;
  return b;
}

SunInWater sun_in_water(const scene::SunDesc& sun, const Boundaries& b) {
  const double th = sun.zenith_deg * kPi / 180.0, ph = sun.azimuth_deg * kPi / 180.0;
  SunInWater s;
  s.cos_air = std::cos(th);
  double sin_w = std::sin(th), cos_w = std::cos(th);
  if (b.water_surface) {
    sin_w = std::sin(th) / b.water_index;
    cos_w = std::sqrt(1.0 - sin_w * sin_w);
    s.transmitted = 1.0 - optics::fresnel_reflectance(s.cos_air, 1.0, b.water_index);
  }
  s.direction = Vec3(-sin_w * std::cos(ph), -sin_w * std::sin(ph), -cos_w);
  return s;
}

double sky_radiance_in_water(const scene::SceneDesc& scene, const Boundaries& b, int band,
                             const Eigen::Vector3d& omega) {
  if (omega.z() >= 0.0) return 0.0;
  for (const auto& light : scene.lights) {
    const auto* sky = std::get_if<scene::SkyDesc>(&light.light);
    if (!sky) continue;
    const double cos_w = -omega.z();
    double cos_a = cos_w, gain = 1.0;
    if (b.water_surface) {
      const double sin_a = b.water_index * std::sqrt(std::max(0.0, 1.0 - cos_w * cos_w));
      if (sin_a >= 1.0) return 0.0;  // outside Snell's window
      cos_a = std::sqrt(1.0 - sin_a * sin_a);
      // Transmitted radiance grows by n^2 as the beam's solid angle shrinks.
      gain = (1.0 - optics::fresnel_reflectance(cos_a, 1.0, b.water_index)) * b.water_index *
             b.water_index;
    }
    const double shape = sky->model == scene::SkyModel::uniform ? 1.0 : (1.0 + 2.0 * cos_a) / 3.0;
    return gain * shape * sky->zenith_radiance_w_m2_sr[band];
  }
  return 0.0;
}

bool reaches_from_top(const Boundaries& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      const Eigen::Vector3d& p, const Eigen::Vector3d& travel) {
  if (!(travel.z() < 0.0)) return false;
  // Where the path from p back along -travel meets the top.
  const Eigen::Vector3d q = p + (hi.z() - p.z()) / -travel.z() * -travel;
  const double eps = 1e-9 * (hi - lo).maxCoeff();
  const bool in_x = b.periodic_x || (q.x() >= lo.x() - eps && q.x() <= hi.x() + eps);
  const bool in_y = b.periodic_y || (q.y() >= lo.y() - eps && q.y() <= hi.y() + eps);
  return in_x && in_y;
}

}  // namespace murk::scene
