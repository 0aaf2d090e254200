#include "murk/core/render/lamp_points.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace murk::render::detail {

namespace {
// Directions further than this from the nearest pixel's ray (cosine) are not
// placed: a lamp that far outside the frame blurs nothing into it.
constexpr double kFarOutside = 0.7;

Eigen::Vector3d ray_at(const PixelRays& rays, int x, int y) {
  return rays.direction[std::size_t(y) * rays.width + x].cast<double>();
}
}  // namespace

std::optional<PixelPlace> pixel_place(const PixelRays& rays, const Eigen::Vector3d& direction) {
  const int w = rays.width, h = rays.height;
  if (w < 2 || h < 2) return std::nullopt;
  const Eigen::Vector3d d = direction.normalized();
  // The nearest pixel's ray: a walk from the centre in halving steps.
  int x = w / 2, y = h / 2;
  double best = d.dot(ray_at(rays, x, y));
  for (int step = std::max(w, h) / 4; step >= 1; step /= 2) {
    for (bool moved = true; moved;) {
      moved = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = std::clamp(x + dx * step, 0, w - 1), ny = std::clamp(y + dy * step, 0, h - 1);
          const double c = d.dot(ray_at(rays, nx, ny));
          if (c > best) best = c, x = nx, y = ny, moved = true;
        }
    }
  }
  if (best < kFarOutside) return std::nullopt;
  // The rays' local derivatives there, and the offset that best reaches d.
  const int x0 = std::min(x, w - 2), y0 = std::min(y, h - 2);
  const Eigen::Vector3d base = ray_at(rays, x, y);
  const Eigen::Vector3d a = ray_at(rays, x0 + 1, y) - ray_at(rays, x0, y);
  const Eigen::Vector3d b = ray_at(rays, x, y0 + 1) - ray_at(rays, x, y0);
  Eigen::Matrix2d m;
  m << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
  const Eigen::Vector3d r = d / best - base;  // on the plane tangent at base
  const Eigen::Vector2d st = m.ldlt().solve(Eigen::Vector2d(a.dot(r), b.dot(r)));
  PixelPlace place;
  place.xy = Eigen::Vector2d(x, y) + st;
  place.solid_angle = a.cross(b).norm();
  return place;
}

LampsInView lamps_in_view(const lightfield::LightField& field, const Eigen::Vector3d& origin,
                          const Eigen::Matrix3d& world_from_camera, const PixelRays& rays) {
  std::vector<lightfield::LightField::LampImage> lamps;
  field.lamp_images(origin, lamps);
  LampsInView seen;
  const std::size_t stride = std::size_t(field.band_stride());
  std::vector<float> kept(stride), unscattered(stride);
  for (auto& lamp : lamps) {
    const Eigen::Vector3d to = lamp.position - origin;
    const double dist = to.norm();
    if (!(dist > 0.0)) continue;
    const Eigen::Vector3d d = to / dist;
    const auto place = pixel_place(rays, world_from_camera.transpose() * d);
    if (!place || !(place->solid_angle > 0.0)) continue;
    const Eigen::Vector2d& xy = place->xy;
    if (!(xy.x() >= 0.0 && xy.y() >= 0.0 && xy.x() <= rays.width - 1 && xy.y() <= rays.height - 1)) continue;
    if (field.trace(origin, d).t < dist * (1.0 - 1e-9)) continue;  // something is in the way
    // The share drawn: the chance that its light scattered in the peak on
    // the way, 1 - e^{-f b D} (where that is small, the veil's count is right
    // and keeps its exact geometry, which the point's small-angle blur does
    // not). Chosen on the training seeds (docs/validation.md).
    field.transmittance(origin, d, dist, kept, unscattered);
    LampPoint point{*place, std::vector<float>(stride, 0.0f)};
    lamp.weight.resize(stride);
    for (std::size_t k = 0; k < stride; ++k) {
      lamp.weight[k] = kept[k] > 0.0f ? 1.0f - std::min(1.0f, unscattered[k] / kept[k]) : 1.0f;
      point.irradiance[k] = static_cast<float>(double(lamp.weight[k]) * double(lamp.intensity[k]) *
                                               double(std::max(0.0f, kept[k] - unscattered[k])) / (dist * dist));
    }
    seen.images.push_back(std::move(lamp));
    seen.points.push_back(std::move(point));
  }
  return seen;
}

void add_lamp_points(std::span<const LampPoint> points, const Canvas& canvas) {
  for (const LampPoint& lamp : points) {
    const double u = lamp.place.xy.x() + canvas.margin, v = lamp.place.xy.y() + canvas.margin;
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, canvas.width - 2);
    const int j = std::clamp(static_cast<int>(std::floor(v)), 0, canvas.height - 2);
    const double fu = std::clamp(u - i, 0.0, 1.0), fv = std::clamp(v - j, 0.0, 1.0);
    const double weight[4] = {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv};
    float* corner[4] = {canvas.at(i, j), canvas.at(i + 1, j), canvas.at(i, j + 1), canvas.at(i + 1, j + 1)};
    const std::size_t bands = std::min(lamp.irradiance.size(), std::size_t(canvas.stride));
    for (int c = 0; c < 4; ++c)
      for (std::size_t k = 0; k < bands; ++k)
        corner[c][k] += static_cast<float>(weight[c] * double(lamp.irradiance[k]) / lamp.place.solid_angle);
  }
}

}  // namespace murk::render::detail
