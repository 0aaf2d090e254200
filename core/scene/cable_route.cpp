#include "murk/core/scene/cable_route.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "murk/core/scene/geometry.h"

namespace murk::scene {

namespace {
constexpr int kFine = 64;  // samples per span the arc length is measured on
}  // namespace

double cable_sink(const CableDesc& c, double s) {
  const auto& p = c.burial_profile;
  if (p.empty()) return c.burial_m > 0.0 ? c.burial_m + 2.0 * c.radius_m : 0.0;
  if (s <= p.front().s_m) return p.front().depth_m;
  if (s >= p.back().s_m) return p.back().depth_m;
  std::size_t k = 1;
  while (p[k].s_m < s) ++k;
  const double f = (s - p[k - 1].s_m) / (p[k].s_m - p[k - 1].s_m);
  return p[k - 1].depth_m + f * (p[k].depth_m - p[k - 1].depth_m);
}

CableRoute cable_route(const CableDesc& c, int per_span) {
  if (per_span < 1 || kFine % per_span != 0)
    throw std::invalid_argument("cable_route: per_span must divide " + std::to_string(kFine));
  const std::vector<Vec3> fine = cable_centreline(c, kFine);
  std::vector<double> arc(fine.size(), 0.0);
  for (std::size_t k = 1; k < fine.size(); ++k) arc[k] = arc[k - 1] + (fine[k] - fine[k - 1]).norm();
  const std::vector<Vec3> coarse = cable_centreline(c, per_span);
  const std::size_t step = std::size_t(kFine / per_span);
  CableRoute r;
  for (std::size_t k = 0; k < coarse.size(); ++k) {
    const double s = arc[std::min(k * step, arc.size() - 1)];
    if (k > 0)
      // The profile's points between this sample and the last, on the chord.
      for (const auto& b : c.burial_profile) {
        const double s0 = r.s_m.back();
        if (!(b.s_m > s0 && b.s_m < s)) continue;
        const double f = (b.s_m - s0) / (s - s0);
        r.points.push_back(coarse[k - 1] + f * (coarse[k] - coarse[k - 1]));
        r.s_m.push_back(b.s_m);
      }
    r.points.push_back(coarse[k]);
    r.s_m.push_back(s);
  }
  r.sink_m.reserve(r.s_m.size());
  for (double s : r.s_m) r.sink_m.push_back(cable_sink(c, s));
  return r;
}

Vec3 CableRoute::at(double s, Eigen::Vector2d* direction) const {
  if (points.size() < 2) throw std::invalid_argument("cable route: fewer than 2 points");
  s = std::clamp(s, 0.0, length_m());
  std::size_t k = 1;
  while (k + 1 < s_m.size() && s_m[k] < s) ++k;
  const double span = s_m[k] - s_m[k - 1];
  const double f = span > 0.0 ? (s - s_m[k - 1]) / span : 0.0;
  if (direction) {
    // The nearest span with a horizontal extent (a vertical one has no heading).
    Eigen::Vector2d d = (points[k] - points[k - 1]).head<2>();
    for (std::size_t j = 1; d.norm() < 1e-12 && j < points.size(); ++j) d = (points[j] - points[j - 1]).head<2>();
    *direction = d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
  }
  return points[k - 1] + f * (points[k] - points[k - 1]);
}

double exposed_fraction(double centre_z, double radius, double seabed_z) {
  return std::clamp((centre_z + radius - seabed_z) / (2.0 * radius), 0.0, 1.0);
}

CableCover cover_of(double f) {
  if (f >= 0.9) return CableCover::exposed;
  if (f > 0.0) return CableCover::partly_covered;
  return CableCover::buried;
}

const char* to_string(CableCover c) {
  switch (c) {
    case CableCover::exposed: return "exposed";
    case CableCover::partly_covered: return "partly_covered";
    case CableCover::buried: return "buried";
  }
  return "?";
}

std::vector<std::size_t> cable_objects(const SceneDesc& s) {
  std::vector<std::size_t> out;
  for (std::size_t o = 0; o < s.objects.size(); ++o)
    if (std::holds_alternative<CableDesc>(s.objects[o].shape)) out.push_back(o);
  return out;
}

int find_cable(const SceneDesc& s, const std::string& id) {
  for (std::size_t o : cable_objects(s))
    if (id.empty() || std::get<CableDesc>(s.objects[o].shape).id == id) return static_cast<int>(o);
  return -1;
}

}  // namespace murk::scene
