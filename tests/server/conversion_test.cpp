// Request conversion: the typed scene and the YAML text read alike, equal
// content gets one id whatever its form, and bad input names its field.

#include "murk/server/api/conversion.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "murk/core/scene/scene_loader.h"
#include "murk/core/scene/map_reader.h"
#include "murk/core/scene/scene_archive.h"
#include "murk/server/api/request_error.h"

namespace murk::server {
namespace {

std::string file(const std::string& rel) {
  return scene::read_text_file(std::string(MURK_SOURCE_DIR) + "/" + rel, "test file");
}

VolumeSpec spec_of(const std::string& yaml) {
  v1::CreateVolumeRequest r;
  r.set_scene_yaml(yaml);
  return volume_spec(r, Limits{});
}

TEST(Conversion, RequestTextReadsAsTheFile) {
  for (const auto& e : std::filesystem::directory_iterator(std::string(MURK_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string text = scene::read_text_file(e.path().string(), "scene");
    const VolumeSpec spec = spec_of(text);
    EXPECT_EQ(scene::summary(spec.scene), scene::summary(scene::load_scene_string(text, "x"))) << e.path();
    EXPECT_EQ(spec.id.size(), 16u);
  }
}

TEST(Conversion, LayoutAndFormDoNotChangeTheId) {
  const std::string a = "domain: {size: [4, 4, 3]}\nwater: {preset: coastal}\n";
  EXPECT_EQ(spec_of(a).id, spec_of("water: {preset: coastal}\ndomain: {size: [4, 4, 3]}\n").id) << "key order";
  EXPECT_EQ(spec_of(a).id, spec_of("# the same\nwater:\n  preset: coastal\ndomain:\n  size: [4.0, 4, 3e0]\n").id)
      << "comments, block style, number spelling";
  EXPECT_EQ(spec_of(a + "solver: {grid: 8}\n").id, spec_of(a + "solver: {grid: [8, 8, 8]}\n").id)
      << "one count for every axis is three equal counts";
  EXPECT_NE(spec_of(a).id, spec_of("domain: {size: [4, 4, 2]}\nwater: {preset: coastal}\n").id);
}

TEST(Conversion, RepeatedKeysAreRefused) {
  try {
    spec_of("domain: {size: [4, 4, 3]}\nwater: {preset: coastal}\nwater: {preset: jerlov_ib}\n");
    FAIL() << "two water maps, one silently winning";
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find("scene_yaml:3: water: given twice (first on line 2)"), std::string::npos)
        << e.what();
  }
}

TEST(Conversion, SolverOverridesChangeTheContent) {
  v1::CreateVolumeRequest r;
  r.set_scene_yaml(file("tests/data/small_coastal.yaml"));
  const VolumeSpec plain = volume_spec(r, Limits{});
  r.mutable_solver()->add_grid(10);
  r.mutable_solver()->set_level_symmetric(4);
  const VolumeSpec over = volume_spec(r, Limits{});
  EXPECT_NE(plain.id, over.id);
  EXPECT_EQ(over.settings.grid, (std::array<int, 3>{10, 10, 10}));
  EXPECT_EQ(over.settings.sn_order, 4);
}

TEST(Conversion, TypedSceneEqualsItsYaml) {
  v1::CreateVolumeRequest typed;
  auto* s = typed.mutable_scene();
  auto* size = s->mutable_domain()->mutable_size();
  size->set_x(4);
  size->set_y(4);
  size->set_z(3);
  auto* origin = s->mutable_domain()->mutable_origin();
  origin->set_x(-2);
  origin->set_y(-2);
  s->mutable_water()->set_preset("coastal");
  s->mutable_seabed()->mutable_albedo()->set_name("sand");
  auto* cable = s->add_objects()->mutable_cable();
  cable->set_id("export-1");
  auto* p0 = cable->add_points();
  p0->set_x(-2);
  p0->set_z(0.05);
  auto* p1 = cable->add_points();
  p1->set_x(2);
  p1->set_y(0.3);
  p1->set_z(0.05);
  cable->set_radius(0.05);
  cable->mutable_albedo()->set_constant(0.05);
  auto* lamp = s->add_lights()->mutable_point();
  lamp->mutable_position()->set_z(2.5);
  lamp->set_power_w(50);
  s->mutable_solver()->set_quality(v1::QUALITY_FAST);
  for (int g : {8, 8, 6}) s->mutable_solver()->add_grid(g);
  const VolumeSpec from_typed = volume_spec(typed, Limits{});
  const VolumeSpec from_yaml = spec_of(file("tests/data/small_coastal.yaml"));
  EXPECT_EQ(std::get<scene::CableDesc>(from_typed.scene.objects.at(0).shape).id, "export-1");
  EXPECT_EQ(scene::encode_scene(from_typed.scene), scene::encode_scene(from_yaml.scene));
  EXPECT_EQ(from_typed.id, from_yaml.id) << "the same scene, typed or as text, is the same volume";
}

TEST(Conversion, ErrorsNameTheField) {
  auto message = [](const auto& f) {
    try {
      f();
    } catch (const RequestError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  v1::CreateVolumeRequest r;
  auto* s = r.mutable_scene();
  s->add_objects();  // no type
  EXPECT_NE(message([&] { volume_spec(r, Limits{}); }).find("objects[0].type: is required"), std::string::npos);
  s->clear_objects();
  auto* t = s->mutable_water()->mutable_absorption()->mutable_table();
  t->add_nm(400);
  EXPECT_NE(message([&] { volume_spec(r, Limits{}); }).find("water.absorption.table: nm and values"),
            std::string::npos);
  EXPECT_NE(message([&] { spec_of("water: {preset: coastal}\n"); }).find("domain"), std::string::npos);
  EXPECT_NE(message([&] { spec_of("domain: {size: [4, 4, 3]}\nwater: {preset: coastal}\nlihgts: []\n"); })
                .find("scene_yaml:3: lihgts: unknown key"),
            std::string::npos);
  EXPECT_NE(message([&] { volume_id("volumes/XYZ"); }).find("name: must be volumes/{16 hex digits}"),
            std::string::npos);
  Limits small;
  small.max_voxels = 100;
  v1::CreateVolumeRequest big;
  big.set_scene_yaml(file("tests/data/small_coastal.yaml"));
  try {
    volume_spec(big, small);
    FAIL() << "8x8x6 voxels is over a limit of 100";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.kind(), RequestError::Kind::resource_exhausted);
    EXPECT_NE(std::string(e.what()).find("solver.grid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace murk::server

namespace murk::server {
namespace {

// The fuzz seed with every kind of field set (tests/data/fuzz/request/typed_scene,
// made with protoc --encode from a text proto) converts to a valid scene.
TEST(Conversion, RichTypedSceneIsValid) {
  const std::string bytes = file("tests/data/fuzz/request/typed_scene");
  v1::CreateVolumeRequest r;
  ASSERT_TRUE(r.ParseFromString(bytes.substr(1)));
  const VolumeSpec spec = volume_spec(r, Limits{});
  EXPECT_EQ(spec.scene.lights.size(), 3u);
  EXPECT_EQ(spec.scene.objects.size(), 2u);
  EXPECT_EQ(spec.scene.layers.size(), 1u);
  EXPECT_TRUE(spec.scene.plume.has_value());
  EXPECT_EQ(spec.settings.tolerance, 1e-3) << "the request's override wins over the scene's solver section";
  EXPECT_EQ(spec.settings.polar, 4);
}

TEST(Conversion, TypedBurialProfilesAndSectionsReadAsTheFile) {
  const std::string head = "domain: {size: [10, 4, 3], origin: [-5, -2, 0]}\nwater: {preset: coastal}\nobjects:\n";
  auto typed_scene = [](v1::CreateVolumeRequest& r) {
    auto* s = r.mutable_scene();
    s->mutable_domain()->mutable_size()->set_x(10);
    s->mutable_domain()->mutable_size()->set_y(4);
    s->mutable_domain()->mutable_size()->set_z(3);
    s->mutable_domain()->mutable_origin()->set_x(-5);
    s->mutable_domain()->mutable_origin()->set_y(-2);
    s->mutable_water()->set_preset("coastal");
    auto* c = s->add_objects()->mutable_cable();
    c->set_radius(0.05);
    c->mutable_albedo()->set_constant(0.05);
    return c;
  };
  auto point = [](auto* p, double x) {
    p->set_x(x);
    p->set_z(0.05);
  };
  {
    v1::CreateVolumeRequest r;
    auto* c = typed_scene(r);
    point(c->add_points(), -4);
    point(c->add_points(), 4);
    for (auto [s_m, d] : {std::pair{2.0, 0.0}, {3.0, 0.2}}) {
      auto* b = c->add_burial_profile();
      b->set_s_m(s_m);
      b->set_depth_m(d);
    }
    const VolumeSpec typed = volume_spec(r, Limits{});
    const VolumeSpec text = spec_of(head + "  - {type: cable, points: [[-4, 0, 0.05], [4, 0, 0.05]], radius: 0.05, "
                                           "albedo: 0.05, burial: [[2, 0], [3, 0.2]]}\n");
    EXPECT_EQ(std::get<scene::CableDesc>(typed.scene.objects.at(0).shape).burial_profile.size(), 2u);
    EXPECT_EQ(typed.id, text.id) << "burial_profile is the file's burial list";
    c->set_burial(0.1);
    try {
      volume_spec(r, Limits{});
      ADD_FAILURE() << "both burial forms accepted";
    } catch (const RequestError& e) {
      EXPECT_NE(std::string(e.what()).find("burial or burial_profile, not both"), std::string::npos) << e.what();
    }
  }
  {
    v1::CreateVolumeRequest r;
    auto* c = typed_scene(r);
    auto* first = c->add_sections();
    point(first->add_points(), -4);
    point(first->add_points(), 0);
    auto* second = c->add_sections();
    point(second->add_points(), 4);
    second->set_burial(0.1);
    const VolumeSpec typed = volume_spec(r, Limits{});
    const VolumeSpec text = spec_of(head + "  - {type: cable, radius: 0.05, albedo: 0.05, sections: "
                                           "[{points: [[-4, 0, 0.05], [0, 0, 0.05]]}, {points: [[4, 0, 0.05]], burial: 0.1}]}\n");
    EXPECT_EQ(typed.id, text.id) << "sections, typed or as text";
  }
}

}  // namespace
}  // namespace murk::server
