// Frames of the example scenes, pinned by hash: a refactor that should not
// change the physics (the scene schema, the module layout) must leave every
// byte of these frames as it was. The pins hold for this build (g++ 12,
// x86-64, Release): another compiler or flags may round differently, and a
// change that means to alter the frames updates them and says why.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "murk/core/render/frame_maker.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/scene/map_reader.h"
#include "murk/core/solver/solver.h"
#include "murk/core/solver/volume_file.h"

using namespace murk;

namespace {

// FNV-1a over raw bytes, folded across calls.
struct Hash {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64's offset basis
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  }
  template <class T>
  void add(const std::vector<T>& v) {
    add(v.data(), v.size() * sizeof(T));
  }
  std::string hex() const {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
    return s;
  }
};

// A small camera on a straight pass across the middle of the domain, 1.5 m up.
scene::RenderDesc pass_over(const scene::SceneDesc& s) {
  scene::RenderDesc r;
  r.camera.width = 64;
  r.camera.height = 48;
  r.camera.fov_deg = 70.0;
  r.camera.tilt_deg = 75.0;
  r.camera.full_well_e = 10000;
  r.camera.read_noise_e = 5;
  r.camera.seed = 3;
  r.trajectory.kind = scene::TrajectoryKind::straight_pass;
  r.trajectory.frame_rate = 1.0;
  r.trajectory.altitude = 1.5;
  r.trajectory.speed = 1.0;
  const Eigen::Vector3d lo = s.domain.min, size = s.domain.size();
  r.trajectory.from = {lo.x() + 0.3 * size.x(), lo.y() + 0.5 * size.y()};
  r.trajectory.to = {lo.x() + 0.7 * size.x(), lo.y() + 0.5 * size.y()};
  return r;
}

// The scene file solved on a small grid, through its volume file, and frame 1
// of the pass: the hash of its bands, developed image and ground truth.
std::string frame_hash(const std::string& name, int threads = 2) {
  const std::string path = std::string(MURK_SOURCE_DIR) + "/scenes/" + name + ".yaml";
  scene::SceneDesc s = scene::load_scene_file(path);
  s.solver.grid = std::array<int, 3>{12, 12, 8};
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("murk_frame_pin_" + name + "_" + std::to_string(::getpid()) + ".murkvol"))
                               .string();
  solver::SolverSettings settings = solver::resolve_settings(s);
  settings.threads = threads;  // fixed, so that a machine with more cores sums in the same order
  solver::write_volume(solver::solve(s, settings), file);
  const solver::SolvedVolume volume = solver::read_volume(file);
  std::filesystem::remove(file);
  const render::FrameMaker maker(volume, pass_over(volume.scene), threads);
  const render::Frame f = maker.render(1);
  double sum = 0.0;
  for (float v : f.image.linear) sum += static_cast<double>(v);
  EXPECT_GT(sum / static_cast<double>(f.image.linear.size()), 1e-3) << name << ": a dark frame pins nothing";
  Hash h;
  h.add(f.bands.radiance);
  h.add(f.image.linear);
  h.add(f.truth.cable_mask);
  h.add(f.truth.depth);
  for (const auto& run : f.truth.centreline) h.add(run.data(), run.size() * sizeof(run[0]));
  return h.hex();
}

}  // namespace

TEST(FramePin, ExampleScenesRenderTheSameBytes) {
  const std::map<std::string, std::string> pinned = {
      {"auv_survey", "6c17e1cdd07bf4fa"},   {"paper_clear_ocean", "659f1594528b8e2a"},
      {"paper_coastal", "88746831abde5b21"}, {"shallow_sun", "2b176126caeb546f"},
      {"turbid_plume", "67cfc8e3ca2ab4b1"},
  };
  for (const auto& [name, want] : pinned)
    EXPECT_EQ(frame_hash(name), want) << name << ": the frame's bytes changed; if that is meant, re-pin and say why";
}

TEST(FramePin, HashesDoNotDependOnTheThreadCount) {
  EXPECT_EQ(frame_hash("auv_survey", 1), frame_hash("auv_survey", 2)) << "the pins would depend on the machine";
}
