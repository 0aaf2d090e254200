#pragma once
// A cable along its length: its centreline with the arc length at every
// point, how far it has sunk into the seabed there (its burial profile), and
// how much of it stands above the seabed. Shared by the objects rays hit
// (geometry.h), the ground truth and the trajectories that follow a cable.

#include <string>
#include <vector>

#include "murk/core/scene/scene_desc.h"

namespace murk::scene {

struct CableRoute {
  std::vector<Vec3> points;    // the centreline where the cable's points put it (not sunk)
  std::vector<double> s_m;     // arc length from the first point, m (non-decreasing)
  std::vector<double> sink_m;  // how far the cable lies below those points there, m

  double length_m() const { return s_m.empty() ? 0.0 : s_m.back(); }
  // The centreline point (not sunk) at arc length s, clamped to the cable,
  // and the unit horizontal direction along the cable there.
  Vec3 at(double s, Eigen::Vector2d* direction = nullptr) const;
  // The sunk centre at point k.
  Vec3 sunk(std::size_t k) const { return points[k] - Vec3(0.0, 0.0, sink_m[k]); }
};

// The centreline sampled per_span times per span (a divisor of 64), with the
// arc length measured on 64 samples per span whichever per_span (so every
// sampling agrees on where s lies), and the profile's points inserted where
// they fall, so that the sunk polyline follows the profile exactly.
CableRoute cable_route(const CableDesc& cable, int per_span = 8);

// How far the cable lies below its points at arc length s: the profile,
// linear between its points and constant beyond them; without one, the
// single burial number (0: as given; b > 0: its top b below the seabed, so
// sunk b + 2 r for a cable lying on it).
double cable_sink(const CableDesc& cable, double s_m);

// How much of the cable stands above a flat seabed at seabed_z: the fraction
// of its diameter above it, in [0, 1], for a cable whose (sunk) centre is at
// centre_z.
double exposed_fraction(double centre_z, double radius_m, double seabed_z);

// The visibility class of a stretch of cable: exposed (at least 90 % of its
// diameter above the seabed), partly covered, or buried (its top at or
// below the seabed: hidden).
enum class CableCover { exposed, partly_covered, buried };
CableCover cover_of(double exposed_fraction);
const char* to_string(CableCover cover);

// The indices into scene.objects of its cables, in scene order: cable k (its
// label in ground truth, from 1) is objects[cable_objects(s)[k - 1]].
std::vector<std::size_t> cable_objects(const SceneDesc& scene);
// The index into scene.objects of the cable with this id ("" for the first
// cable); -1 when there is none.
int find_cable(const SceneDesc& scene, const std::string& id);

}  // namespace murk::scene
