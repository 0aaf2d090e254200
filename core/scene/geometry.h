#pragma once
// Ray intersection with the scene's objects (cables as chains of capsules,
// boxes, rocks as spheres). Shared by the solver's direct light and the renderer.

#include <optional>
#include <vector>

#include "murk/core/scene/scene_desc.h"

namespace murk::scene {

// The cable's centreline as a polyline: the control points themselves, or a
// centripetal-free uniform Catmull-Rom curve through them sampled `per_span` times per span.
std::vector<Vec3> cable_centreline(const CableDesc& cable, int per_span = 8);

struct Hit {
  double t = 0.0;          // distance along the ray
  std::size_t object = 0;  // index into SceneDesc::objects
  Vec3 normal = Vec3::UnitZ();
};

// Object shapes ready for intersection. With periodic sides the objects
// repeat with the domain, and a ray meets their copies wherever it goes.
class ObjectSet {
 public:
  explicit ObjectSet(const SceneDesc& scene);
  bool empty() const { return capsules_.empty() && boxes_.empty() && spheres_.empty(); }
  // The nearest hit with t in (t_min, t_max), if any, copies included. d is a unit vector.
  std::optional<Hit> intersect(const Vec3& p, const Vec3& d, double t_min, double t_max) const;
  const BandVector& albedo(std::size_t object) const { return albedo_[object]; }

 private:
  // The objects as given, without their copies.
  std::optional<Hit> intersect_once(const Vec3& p, const Vec3& d, double t_min, double t_max) const;
  std::optional<Hit> intersect_copies(const Vec3& p, const Vec3& d, double t_min, double t_max) const;
  bool periodic_ = false;
  Vec3 origin_ = Vec3::Zero(), period_ = Vec3::Ones();  // the domain's corner and size
  double z_lo_ = 0.0, z_hi_ = 0.0;                      // every object lies between these heights

  struct Capsule { Vec3 a, b; double r; std::size_t object; Vec3 mid; double rb2; };  // with its bounding sphere
  // A run of a cable's capsules with their bounding box, so most rays skip them at once.
  struct Chain { std::size_t first = 0, count = 0; Vec3 lo, hi; };
  struct Box { Vec3 lo, hi; std::size_t object; };
  struct Sphere { Vec3 c; double r; std::size_t object; };
  std::vector<Capsule> capsules_;
  std::vector<Chain> chains_;
  std::vector<Box> boxes_;
  std::vector<Sphere> spheres_;
  std::vector<BandVector> albedo_;
};

}  // namespace murk::scene
