#include "murk/core/scene/geometry.h"

#include "murk/core/scene/cable_route.h"

#include <Eigen/Geometry>
#include <cmath>
#include <algorithm>
#include <limits>

namespace murk::scene {

std::vector<Vec3> cable_centreline(const CableDesc& c, int per_span) {
  std::vector<Vec3> out;
  const std::size_t n = c.points.size();
  if (c.curve == CurveKind::polyline || n < 3) {
    // Straight spans, still sampled per_span times: callers sample the
    // centreline (a two-point cable once gave only its two far ends).
    for (std::size_t s = 0; s + 1 < n; ++s)
      for (int k = 0; k < per_span; ++k)
        out.push_back(c.points[s] + (c.points[s + 1] - c.points[s]) * (double(k) / per_span));
    if (n > 0) out.push_back(c.points.back());
    return out;
  }
  auto p = [&](std::ptrdiff_t i) {
    i = std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(n) - 1);
    return c.points[static_cast<std::size_t>(i)];
  };
  for (std::size_t s = 0; s + 1 < n; ++s) {
    const auto i = static_cast<std::ptrdiff_t>(s);
    const Vec3 p0 = p(i - 1), p1 = p(i), p2 = p(i + 1), p3 = p(i + 2);
    for (int k = 0; k < per_span; ++k) {
      const double t = double(k) / per_span, t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                           (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t3));
    }
  }
  out.push_back(c.points.back());
  return out;
}

ObjectSet::ObjectSet(const SceneDesc& scene) {
  const double seabed_z = scene.domain.min.z();
  periodic_ = scene.domain.lateral == LateralBoundary::periodic;
  origin_ = scene.domain.min;
  period_ = scene.domain.size();
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const auto& obj = scene.objects[o];
    if (const auto* c = std::get_if<CableDesc>(&obj.shape)) {
      albedo_.push_back(c->albedo);
      // The cable sinks along its burial profile (cable_route.h).
      const CableRoute route = cable_route(*c);
      // Runs of a few capsules share a bounding box, so a ray near one part of
      // the cable tests only that part's capsules.
      constexpr std::size_t kRun = 4;
      Chain chain;
      auto start = [&] {
        chain.first = capsules_.size();
        chain.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
        chain.hi = -chain.lo;
      };
      auto finish = [&] {
        chain.count = capsules_.size() - chain.first;
        if (chain.count > 0) chains_.push_back(chain);
      };
      start();
      for (std::size_t k = 0; k + 1 < route.points.size(); ++k) {
        const Vec3 a = route.sunk(k), b = route.sunk(k + 1);
        if (std::max(a.z(), b.z()) + c->radius_m <= seabed_z) continue;  // wholly buried
        const double rb = 0.5 * (b - a).norm() + c->radius_m;
        capsules_.push_back({a, b, c->radius_m, o, 0.5 * (a + b), rb * rb});
        chain.lo = chain.lo.cwiseMin(a.cwiseMin(b) - Vec3::Constant(c->radius_m));
        chain.hi = chain.hi.cwiseMax(a.cwiseMax(b) + Vec3::Constant(c->radius_m));
        if (capsules_.size() - chain.first == kRun) {
          finish();
          start();
        }
      }
      finish();
    } else if (const auto* b = std::get_if<BoxDesc>(&obj.shape)) {
      albedo_.push_back(b->albedo);
      boxes_.push_back({b->min, b->max, o});
    } else if (const auto* r = std::get_if<RockDesc>(&obj.shape)) {
      albedo_.push_back(r->albedo);
      spheres_.push_back({r->center, r->radius_m, o});
    }
  }
  z_lo_ = std::numeric_limits<double>::infinity();
  z_hi_ = -z_lo_;
  for (const auto& c : chains_) z_lo_ = std::min(z_lo_, c.lo.z()), z_hi_ = std::max(z_hi_, c.hi.z());
  for (const auto& b : boxes_) z_lo_ = std::min(z_lo_, b.lo.z()), z_hi_ = std::max(z_hi_, b.hi.z());
  for (const auto& sp : spheres_) z_lo_ = std::min(z_lo_, sp.c.z() - sp.r), z_hi_ = std::max(z_hi_, sp.c.z() + sp.r);
}

std::optional<Hit> ObjectSet::intersect(const Vec3& p, const Vec3& d, double t_min, double t_max) const {
  return periodic_ ? intersect_copies(p, d, t_min, t_max) : intersect_once(p, d, t_min, t_max);
}

// The copies are visited cell by cell in the order the ray enters them (each
// cell tests the objects moved by its offset), over the part of the ray
// within the objects' heights, until the nearest hit lies before the next cell.
std::optional<Hit> ObjectSet::intersect_copies(const Vec3& p, const Vec3& d, double t_min, double t_max) const {
  if (empty()) return std::nullopt;
  double lo = t_min, hi = t_max;
  if (std::abs(d.z()) > 1e-300) {
    double ta = (z_lo_ - p.z()) / d.z(), tb = (z_hi_ - p.z()) / d.z();
    if (ta > tb) std::swap(ta, tb);
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
  } else if (p.z() < z_lo_ || p.z() > z_hi_) {
    return std::nullopt;
  }
  if (!(lo <= hi)) return std::nullopt;
  const Vec3 start = p + std::max(lo, 0.0) * d;
  int cell[2], step[2];
  double next[2], delta[2];
  for (int a = 0; a < 2; ++a) {
    cell[a] = static_cast<int>(std::floor((start[a] - origin_[a]) / period_[a]));
    step[a] = d[a] > 0.0 ? 1 : -1;
    const bool moves = std::abs(d[a]) > 1e-12;
    const double edge = origin_[a] + period_[a] * (cell[a] + (d[a] > 0.0 ? 1 : 0));
    next[a] = moves ? std::max(lo, 0.0) + (edge - start[a]) / d[a] : std::numeric_limits<double>::infinity();
    delta[a] = moves ? period_[a] / std::abs(d[a]) : std::numeric_limits<double>::infinity();
  }
  std::optional<Hit> best;
  double t_enter = lo;
  // A ray that grazes the objects' heights over many cells: the first 256 are
  // far beyond what any water lets a camera or a beam see.
  for (int visited = 0; visited < 256 && t_enter <= hi && (!best || best->t > t_enter); ++visited) {
    const Vec3 offset(period_.x() * cell[0], period_.y() * cell[1], 0.0);
    if (auto h = intersect_once(p - offset, d, t_min, t_max); h && (!best || h->t < best->t)) best = h;
    const int a = next[0] < next[1] ? 0 : 1;
    if (!std::isfinite(next[a])) break;
    t_enter = next[a];
    next[a] += delta[a];
    cell[a] += step[a];
  }
  return best;
}

namespace {
// Smallest root of |p + t d - c|^2 = r^2 in (lo, hi).
std::optional<double> sphere_t(const Vec3& p, const Vec3& d, const Vec3& c, double r, double lo, double hi) {
  const Vec3 m = p - c;
  const double b = m.dot(d), cc = m.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  for (double t : {-b - s, -b + s})
    if (t > lo && t < hi) return t;
  return std::nullopt;
}
}  // namespace

std::optional<Hit> ObjectSet::intersect_once(const Vec3& p, const Vec3& d, double t_min, double t_max) const {
  std::optional<Hit> best;
  auto take = [&](double t, std::size_t object, const Vec3& normal) {
    if (t > t_min && t < t_max && (!best || t < best->t)) best = Hit{t, object, normal};
  };
  for (const auto& s : spheres_)
    if (auto t = sphere_t(p, d, s.c, s.r, t_min, t_max)) take(*t, s.object, (p + *t * d - s.c).normalized());
  for (const auto& b : boxes_) {
    double t0 = t_min, t1 = t_max;
    int axis = -1;
    bool ok = true;
    for (int a = 0; a < 3 && ok; ++a) {
      if (std::abs(d[a]) < 1e-300) {
        ok = p[a] >= b.lo[a] && p[a] <= b.hi[a];
        continue;
      }
      double ta = (b.lo[a] - p[a]) / d[a], tb = (b.hi[a] - p[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      if (ta > t0) {
        t0 = ta;
        axis = a;
      }
      t1 = std::min(t1, tb);
      ok = t0 <= t1;
    }
    if (ok && axis >= 0) {
      Vec3 n = Vec3::Zero();
      n[axis] = d[axis] > 0 ? -1.0 : 1.0;
      take(t0, b.object, n);
    }
  }
  const Vec3 inv_d(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());
  for (const auto& chain : chains_) {
    // Slab test against the chain's box first.
    double t0 = t_min, t1 = best ? best->t : t_max;
    for (int a = 0; a < 3 && t0 <= t1; ++a) {
      if (std::abs(d[a]) < 1e-300) {
        if (p[a] < chain.lo[a] || p[a] > chain.hi[a]) t0 = t1 + 1.0;
        continue;
      }
      double ta = (chain.lo[a] - p[a]) * inv_d[a], tb = (chain.hi[a] - p[a]) * inv_d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) continue;
  for (std::size_t ci = chain.first; ci < chain.first + chain.count; ++ci) {
    const Capsule& c = capsules_[ci];
    {
      // The capsule's bounding sphere: most rays pass it by.
      const Vec3 m = p - c.mid;
      const double bq = m.dot(d);
      if (m.squaredNorm() - bq * bq > c.rb2) continue;
    }
    // Infinite cylinder about the segment, then the end spheres.
    const Vec3 ab = c.b - c.a, ao = p - c.a;
    const double L2 = ab.squaredNorm();
    const double dab = d.dot(ab), aoab = ao.dot(ab);
    const double A = L2 - dab * dab, B = L2 * ao.dot(d) - aoab * dab, C = L2 * ao.squaredNorm() - aoab * aoab - c.r * c.r * L2;
    if (A > 1e-300) {
      const double disc = B * B - A * C;
      if (disc >= 0.0) {
        const double t = (-B - std::sqrt(disc)) / A;
        const double y = aoab + t * dab;
        if (y > 0.0 && y < L2 && t > t_min && t < t_max) {
          const Vec3 q = p + t * d;
          take(t, c.object, (q - (c.a + ab * (y / L2))).normalized());
        }
      }
    }
    for (const Vec3& e : {c.a, c.b})
      if (auto t = sphere_t(p, d, e, c.r, t_min, t_max)) take(*t, c.object, (p + *t * d - e).normalized());
  }
  }
  return best;
}

}  // namespace murk::scene
