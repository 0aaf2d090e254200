#pragma once
// The loader's rules for a cable's line and burial (docs/scene-format.md,
// objects): `points` with `burial` as one number or a profile
// [[s_m, depth_m], ...], or `sections`, each with its points and burial,
// which become one line with a burial profile. Used by object_loader.cpp.

#include <functional>
#include <string>

#include "murk/core/scene/map_reader.h"
#include "murk/core/scene/scene_desc.h"

namespace murk::scene {

// Reports a point outside the domain (path, line).
using PointCheck = std::function<void(const Vec3& p, const std::string& path, int line)>;

// Reads points or sections and burial into c, whose curve and radius are
// already read. False (with the errors reported) when they do not make a cable.
bool read_cable_line(MapReader& m, CableDesc& c, const PointCheck& check);

// How far a cable lies below its points for the single burial number b
// (cable_route.h: cable_sink): 0 as given, b > 0 its top b below the seabed.
double sink_of_burial(double b, double radius_m);

}  // namespace murk::scene
