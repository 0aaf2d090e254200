#include "murk/core/scene/cable_route.h"

#include <gtest/gtest.h>

#include "murk/core/scene/geometry.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk::scene;

namespace {

const std::string kTop = "domain: {size: [20, 10, 6], origin: [-10, -5, 0]}\nwater: {preset: coastal}\n";

SceneDesc scene_with(const std::string& objects) { return load_scene_string(kTop + "objects:\n" + objects); }

const CableDesc& cable(const SceneDesc& s, std::size_t i = 0) { return std::get<CableDesc>(s.objects.at(i).shape); }

std::vector<Diagnostic> errors_of(const std::string& objects) {
  try {
    scene_with(objects);
  } catch (const SceneError& e) {
    return e.errors();
  }
  return {};
}

// Does a ray straight down at (x, y) end on object 0?
bool seen_from_above(const ObjectSet& objects, double x, double y) {
  const auto hit = objects.intersect(Vec3(x, y, 3.0), -Vec3::UnitZ(), 0.0, 3.0);  // 3 m: down to the seabed
  return hit && hit->object == 0;
}

}  // namespace

TEST(CableRoute, ArcLengthIsMeasuredAlongTheCurve) {
  const SceneDesc s = scene_with("  - {type: cable, points: [[-8, 0, 0.05], [0, 0, 0.05], [0, 4, 0.05]], curve: polyline,"
                                 " radius: 0.05, albedo: 0.1}\n");
  const CableRoute r = cable_route(cable(s));
  EXPECT_NEAR(r.length_m(), 12.0, 1e-12) << "a polyline's length is its spans'";
  Eigen::Vector2d dir;
  EXPECT_NEAR((r.at(10.0, &dir) - Vec3(0, 2, 0.05)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((dir - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-12);
  // A smooth curve: every sampling agrees on where s lies (measured on 64 per span).
  const SceneDesc c = scene_with("  - {type: cable, points: [[-8, 0, 0.05], [0, 0, 0.05], [0, 4, 0.05]], radius: 0.05, albedo: 0.1}\n");
  const CableRoute coarse = cable_route(cable(c), 8), fine = cable_route(cable(c), 64);
  EXPECT_NEAR(coarse.s_m[8], fine.s_m[64], 1e-12) << "the control point between the spans";
  // The curve's length, measured independently on 4096 samples per span.
  const auto dense = cable_centreline(cable(c), 4096);
  double length = 0.0;
  for (std::size_t k = 1; k < dense.size(); ++k) length += (dense[k] - dense[k - 1]).norm();
  // Chords of 64 per span fall short of the arc by (curvature x chord)^2 / 24 of it: about 1e-5 here.
  EXPECT_NEAR(fine.length_m(), length, 1e-4 * length);
}

TEST(CableRoute, TheSingleBurialNumberKeepsItsMeaning) {
  const SceneDesc s = scene_with("  - {type: cable, points: [[-8, 0, 0.05], [8, 0, 0.05]], radius: 0.05, albedo: 0.1, burial: 0.02}\n");
  EXPECT_DOUBLE_EQ(cable_sink(cable(s), 3.0), 0.02 + 0.1) << "its top 2 cm below a seabed it lay on";
  const SceneDesc lying = scene_with("  - {type: cable, points: [[-8, 0, 0.05], [8, 0, 0.05]], radius: 0.05, albedo: 0.1}\n");
  EXPECT_DOUBLE_EQ(cable_sink(cable(lying), 3.0), 0.0);
  EXPECT_TRUE(seen_from_above(ObjectSet(lying), 0.0, 0.0));
  EXPECT_FALSE(seen_from_above(ObjectSet(s), 0.0, 0.0)) << "wholly buried";
}

TEST(CableRoute, AProfileBuriesTheCableAlongItsLength) {
  // Exposed to 4 m, sinking to hidden (10 cm, its diameter) at 6 m, hidden to 10 m, half out at 12 m.
  const SceneDesc s = scene_with("  - {type: cable, points: [[-8, 0, 0.05], [8, 0, 0.05]], curve: polyline, radius: 0.05,"
                                 " albedo: 0.1, burial: [[4, 0], [6, 0.1], [10, 0.15], [12, 0.05]]}\n");
  const CableDesc& c = cable(s);
  ASSERT_EQ(c.burial_profile.size(), 4u);
  EXPECT_DOUBLE_EQ(cable_sink(c, 0.0), 0.0) << "constant before the first point";
  EXPECT_DOUBLE_EQ(cable_sink(c, 5.0), 0.05) << "linear between points";
  EXPECT_DOUBLE_EQ(cable_sink(c, 15.0), 0.05) << "constant after the last point";
  EXPECT_EQ(cover_of(exposed_fraction(0.05 - cable_sink(c, 1.0), 0.05, 0.0)), CableCover::exposed);
  EXPECT_EQ(cover_of(exposed_fraction(0.05 - cable_sink(c, 5.0), 0.05, 0.0)), CableCover::partly_covered);
  EXPECT_EQ(cover_of(exposed_fraction(0.05 - cable_sink(c, 8.0), 0.05, 0.0)), CableCover::buried);
  // The route holds the profile's points, so the sunk line follows it exactly.
  const CableRoute r = cable_route(c);
  for (double knot : {4.0, 6.0, 10.0, 12.0})
    EXPECT_NE(std::find(r.s_m.begin(), r.s_m.end(), knot), r.s_m.end()) << "knot at s = " << knot;
  const ObjectSet objects(s);
  EXPECT_TRUE(seen_from_above(objects, -8.0 + 2.0, 0.0)) << "exposed";
  EXPECT_TRUE(seen_from_above(objects, -8.0 + 5.0, 0.0)) << "half covered: its top shows";
  EXPECT_FALSE(seen_from_above(objects, -8.0 + 8.0, 0.0)) << "buried";
  EXPECT_TRUE(seen_from_above(objects, -8.0 + 14.0, 0.0)) << "scoured out again, half showing";
}

TEST(CableRoute, SectionsBecomeOneCableWithAProfile) {
  const SceneDesc s = scene_with(
      "  - type: cable\n    id: export\n    curve: polyline\n    radius: 0.05\n    albedo: 0.1\n"
      "    sections:\n"
      "      - {points: [[-8, 0, 0.05], [-2, 0, 0.05]]}\n"
      "      - {points: [[-2, 0, 0.05], [2, 0, 0.05]], burial: 0.2}\n"  // the join given again
      "      - {points: [[8, 0, 0.05]]}\n");                            // or left out
  const CableDesc& c = cable(s);
  ASSERT_EQ(c.points.size(), 4u) << "the repeated join is one point";
  EXPECT_DOUBLE_EQ(cable_sink(c, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(cable_sink(c, 8.0), 0.2 + 0.1) << "the buried section's number means what a cable's does";
  EXPECT_DOUBLE_EQ(cable_sink(c, 13.0), 0.0);
  EXPECT_DOUBLE_EQ(cable_sink(c, 6.0), 0.15) << "halfway up the ramp at the join";
  EXPECT_DOUBLE_EQ(cable_sink(c, 6.0 - 0.05), 0.0) << "the ramp spans one diameter";
  EXPECT_DOUBLE_EQ(cable_sink(c, 6.0 + 0.05), 0.3);
  const ObjectSet objects(s);
  EXPECT_TRUE(seen_from_above(objects, -5.0, 0.0));
  EXPECT_FALSE(seen_from_above(objects, 0.0, 0.0));
  EXPECT_TRUE(seen_from_above(objects, 5.0, 0.0));
}

TEST(CableRoute, BadLinesAreNamed) {
  const std::string head = "  - {type: cable, radius: 0.05, albedo: 0.1, ";
  struct Case { std::string yaml, path, message; };
  const std::vector<Case> cases = {
      {head + "points: [[-8, 0, 0.05], [8, 0, 0.05]], burial: [[2, 0], [1, 0.1]]}\n", "objects[0].burial[1][0]",
       "arc lengths must increase, got 1 after 2"},
      {head + "points: [[-8, 0, 0.05], [8, 0, 0.05]], burial: [[2, -0.1]]}\n", "objects[0].burial[0][1]",
       "must be in [0, 10000], got -0.1"},
      {head + "points: [[-8, 0, 0.05], [8, 0, 0.05]], burial: [[2]]}\n", "objects[0].burial[0]", "must be [s_m, depth_m]"},
      {head + "points: [[-8, 0, 0.05], [8, 0, 0.05]], sections: [{points: [[0, 0, 0.05], [1, 0, 0.05]]}]}\n",
       "objects[0].sections", "points or sections, not both"},
      {head + "sections: [{points: [[0, 0, 0.05], [1, 0, 0.05]]}], burial: 0.1}\n", "objects[0].burial",
       "goes in each section"},
      {head + "sections: [{points: [[0, 0, 0.05], [1, 0, 0.05]]}, {points: [[1, 0, 0.05]]}]}\n",
       "objects[0].sections[1].points", "must continue the cable"},
      {head + "sections: [{points: [[0, 0, 0.05], [1, 0, 0.05]], burial: 1}, {points: [[30, 0, 0.05]]}]}\n",
       "objects[0].sections[1].points[0]", "outside the domain"},
      {head + "sections: [{points: [[0, 0, 0.05], [1, 0, 0.05]], buriel: 1}]}\n", "objects[0].sections[0].buriel",
       "did you mean \"burial\""},
  };
  for (const auto& c : cases) {
    const auto e = errors_of(c.yaml);
    ASSERT_FALSE(e.empty()) << c.yaml;
    EXPECT_EQ(e[0].path, c.path) << c.yaml;
    EXPECT_NE(e[0].message.find(c.message), std::string::npos) << e[0].message;
  }
}

TEST(CableRoute, CablesAreFoundByIdInSceneOrder) {
  const SceneDesc s = scene_with("  - {type: rock, center: [0, 3, 0.1], radius: 0.2}\n"
                                 "  - {type: cable, id: power, points: [[-8, 0, 0.05], [8, 0, 0.05]], radius: 0.05, albedo: 0.1}\n"
                                 "  - {type: cable, id: telecom, points: [[0, -4, 0.05], [0, 4, 0.05]], radius: 0.03, albedo: 0.1}\n");
  EXPECT_EQ(cable_objects(s), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(find_cable(s, ""), 1) << "no id: the first cable";
  EXPECT_EQ(find_cable(s, "telecom"), 2);
  EXPECT_EQ(find_cable(s, "gas"), -1);
}

TEST(CableRoute, AScenesCablesFitAnEightBitLabel) {
  std::string many;
  for (int k = 0; k < 256; ++k)
    many += "  - {type: cable, points: [[-8, 0, 0.05], [8, 0, 0.05]], radius: 0.05, albedo: 0.1}\n";
  const auto e = errors_of(many);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].path, "objects[255]");
  EXPECT_NE(e[0].message.find("at most 255"), std::string::npos) << e[0].message;
}
