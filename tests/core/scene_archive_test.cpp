// The scene archive: every example scene comes back field for field, equal
// meaning gives equal bytes, and damaged bytes are refused.

#include "murk/core/scene/scene_archive.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "murk/core/scene/map_reader.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;

TEST(SceneArchive, ExampleScenesComeBackWhole) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MURK_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".yaml") continue;
    const scene::SceneDesc s = scene::load_scene_file(e.path().string());
    const std::string bytes = scene::encode_scene(s);
    const scene::SceneDesc back = scene::decode_scene(bytes);
    EXPECT_EQ(scene::encode_scene(back), bytes) << e.path();
    EXPECT_EQ(scene::summary(back), scene::summary(s)) << e.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 5);
}

TEST(SceneArchive, EqualMeaningGivesEqualBytes) {
  const std::string a = "domain: {size: [4, 4, 3]}\nwater: {absorption: 0.05, scattering: 0.2}\nsolver: {grid: 8}\n";
  const std::string b =
      "solver:\n  grid: [8, 8, 8]\nwater: {scattering: 2e-1, absorption: 5.0e-2}\ndomain: {size: [4.0, 4, 3]}\n";
  EXPECT_EQ(scene::encode_scene(scene::load_scene_string(a, "s")), scene::encode_scene(scene::load_scene_string(b, "s")));
  const std::string c = "domain: {size: [4, 4, 3]}\nwater: {absorption: 0.06, scattering: 0.2}\nsolver: {grid: 8}\n";
  EXPECT_NE(scene::encode_scene(scene::load_scene_string(a, "s")), scene::encode_scene(scene::load_scene_string(c, "s")));
}

TEST(SceneArchive, DamagedBytesAreRefused) {
  const std::string bytes =
      scene::encode_scene(scene::load_scene_file(std::string(MURK_SOURCE_DIR) + "/scenes/auv_survey.yaml"));
  EXPECT_THROW(scene::decode_scene(""), std::runtime_error);
  EXPECT_THROW(scene::decode_scene(bytes.substr(0, bytes.size() / 2)), std::runtime_error) << "truncated";
  EXPECT_THROW(scene::decode_scene(bytes + "x"), std::runtime_error) << "trailing bytes";
  std::string other_version = bytes;
  other_version[8] = static_cast<char>(scene::kSceneArchiveVersion + 1);
  EXPECT_THROW(scene::decode_scene(other_version), std::runtime_error);
}

// Found by scene_fuzzer: a flag byte that is neither 0 nor 1, and a wavelength
// the Wavelengths constructor refuses, escaped as undefined behaviour and as
// std::invalid_argument. Every one-byte change must now decode to a scene that
// re-encodes to the same bytes, or be refused with std::runtime_error.
TEST(SceneArchive, EveryOneByteChangeDecodesCanonicallyOrIsRefused) {
  const std::string bytes =
      scene::encode_scene(scene::load_scene_file(std::string(MURK_SOURCE_DIR) + "/scenes/auv_survey.yaml"));
  int refused = 0, decoded = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (const unsigned char value : {0x29u, 0xffu}) {
      std::string damaged = bytes;
      if (static_cast<unsigned char>(damaged[i]) == value) continue;
      damaged[i] = static_cast<char>(value);
      try {
        const scene::SceneDesc s = scene::decode_scene(damaged);
        EXPECT_EQ(scene::encode_scene(s), damaged) << "byte " << i << " set to " << int(value);
        ++decoded;
      } catch (const std::runtime_error&) {
        ++refused;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "byte " << i << " set to " << int(value) << ": not a runtime_error: " << e.what();
      }
    }
  }
  EXPECT_GT(refused, 0) << "no change was refused: the checks test nothing";
  EXPECT_GT(decoded, 0);
}
