#include "murk/core/lightfield/clearance.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <variant>

#include "murk/core/scene/geometry.h"

namespace murk::lightfield::detail {

Clearance::Clearance(const scene::SceneDesc& sc) {
  // Every object's footprint: segments (cable capsules, rocks as points) with
  // a radius, and boxes.
  struct Segment {
    Eigen::Vector2d a, b;
    double r;
  };
  std::vector<Segment> segments;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes;
  for (const auto& obj : sc.objects) {
    if (const auto* c = std::get_if<scene::CableDesc>(&obj.shape)) {
      const auto line = scene::cable_centreline(*c);
      for (std::size_t k = 0; k + 1 < line.size(); ++k) {
        segments.push_back({line[k].head<2>(), line[k + 1].head<2>(), c->radius_m});
        top = std::max(top, std::max(line[k].z(), line[k + 1].z()) + c->radius_m);
      }
    } else if (const auto* b = std::get_if<scene::BoxDesc>(&obj.shape)) {
      boxes.emplace_back(b->min.head<2>(), b->max.head<2>());
      top = std::max(top, b->max.z());
    } else if (const auto* r = std::get_if<scene::RockDesc>(&obj.shape)) {
      segments.push_back({r->center.head<2>(), r->center.head<2>(), r->radius_m});
      top = std::max(top, r->center.z() + r->radius_m);
    }
  }
  if (segments.empty() && boxes.empty()) return;
  const Eigen::Vector2d lo = sc.domain.min.head<2>(), size = sc.domain.size().head<2>();
  if (sc.domain.lateral == scene::LateralBoundary::periodic) {
    // The objects repeat with the domain (scene::ObjectSet): the copies in the
    // eight neighbouring cells are the nearest a point of the domain can have.
    const std::size_t ns = segments.size(), nbox = boxes.size();
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) {
        if (!i && !j) continue;
        const Eigen::Vector2d off(i * size.x(), j * size.y());
        for (std::size_t k = 0; k < ns; ++k) segments.push_back({segments[k].a + off, segments[k].b + off, segments[k].r});
        for (std::size_t k = 0; k < nbox; ++k) boxes.emplace_back(boxes[k].first + off, boxes[k].second + off);
      }
  }
  origin = lo;
  cell = std::max({0.05, size.x() / 1024.0, size.y() / 1024.0});
  per_cell = 1.0 / cell;
  nx = static_cast<int>(std::ceil(size.x() / cell));
  ny = static_cast<int>(std::ceil(size.y() / cell));
  distance.assign(std::size_t(nx) * ny, 0.0f);
  const double half_diagonal = cell * std::sqrt(0.5);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d q = lo + cell * Eigen::Vector2d(i + 0.5, j + 0.5);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& sg : segments) {
        const Eigen::Vector2d ab = sg.b - sg.a;
        const double l2 = ab.squaredNorm();
        const double f = l2 > 0.0 ? std::clamp((q - sg.a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        d = std::min(d, (q - sg.a - f * ab).norm() - sg.r);
      }
      for (const auto& [blo, bhi] : boxes)
        d = std::min(d, (q - q.cwiseMax(blo).cwiseMin(bhi)).norm());
      distance[std::size_t(j) * nx + i] = static_cast<float>(d - half_diagonal);
    }
}

}  // namespace murk::lightfield::detail
