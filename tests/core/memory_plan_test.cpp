#include "murk/core/solver/memory_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "murk/core/base/memory.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

// A periodic slab at albedo 0.95 (GMRES's), lit by the sun: 4 x 4 x 24 voxels.
const char* kSlab =
    "name: slab\nspectrum: {bands: [500]}\n"
    "domain: {size: [2.5, 2.5, 10], origin: [0, 0, 0], lateral: periodic, bottom: open}\n"
    "water: {absorption: 0.05, scattering: 0.95, phase: {type: henyey_greenstein, g: 0.75}}\n"
    "lights:\n  - {type: sun, zenith_deg: 30, azimuth_deg: 0}\n"
    "solver: {quality: default, grid: [4, 4, 24]}\n";

struct Solved {
  solver::SolvedVolume volume;
  const solver::Decision* memory = nullptr;
};

Solved solve_within(std::size_t limit, solver::Acceleration acceleration = solver::Acceleration::automatic) {
  const scene::SceneDesc s = scene::load_scene_string(kSlab, "slab.yaml");
  solver::SolverSettings st = solver::resolve_settings(s);
  st.tolerance = 1e-6;
  st.threads = 1;  // one band in flight, so the fallbacks go restart 20, 10, 5, then source iteration
  st.memory_limit = limit;
  st.acceleration = acceleration;
  Solved out{solver::solve(s, st)};
  for (const auto& d : out.volume.report.decisions)
    if (d.what == "memory") out.memory = &d;
  return out;
}

double absorbed(const solver::SolvedVolume& v) { return v.report.bands.at(0).absorbed_water; }

}  // namespace

TEST(MemoryPlan, ASolveWithinItsLimitIsPlannedAsItWouldBe) {
  const Solved s = solve_within(0);
  EXPECT_EQ(s.memory, nullptr) << "no fallback on this machine for 384 voxels";
  EXPECT_EQ(s.volume.report.bands.at(0).method, "gmres");
  EXPECT_GT(s.volume.report.memory_bytes, 0u);
  EXPECT_GT(base::available_memory_bytes(), s.volume.report.memory_bytes);
}

TEST(MemoryPlan, ATighterLimitShortensTheRestartAndTheSolveAgrees) {
  const Solved full = solve_within(0);
  const Solved tight = solve_within(full.volume.report.memory_bytes - 1);
  ASSERT_NE(tight.memory, nullptr) << "a limit below GMRES(20)'s estimate is a decision";
  EXPECT_NE(tight.memory->effect.find("restarted every 10"), std::string::npos) << tight.memory->effect;
  EXPECT_LE(tight.volume.report.memory_bytes, full.volume.report.memory_bytes - 1);
  EXPECT_TRUE(tight.volume.report.bands.at(0).converged);
  // Both converged to 1e-6: the same answer to well within that times the iterations' condition.
  EXPECT_NEAR(absorbed(tight.volume), absorbed(full.volume), 1e-4 * absorbed(full.volume));
}

TEST(MemoryPlan, BelowAnyGmresItFallsBackToSourceIteration) {
  const Solved full = solve_within(0);
  const Solved plain = solve_within(0, solver::Acceleration::none);
  ASSERT_LT(plain.volume.report.memory_bytes, full.volume.report.memory_bytes) << "the Krylov basis costs memory";
  const Solved fallback = solve_within(plain.volume.report.memory_bytes);
  ASSERT_NE(fallback.memory, nullptr);
  EXPECT_NE(fallback.memory->effect.find("source iteration instead of GMRES"), std::string::npos)
      << fallback.memory->effect;
  EXPECT_EQ(fallback.volume.report.bands.at(0).method, "source iteration");
  EXPECT_TRUE(fallback.volume.report.bands.at(0).converged);
  EXPECT_NEAR(absorbed(fallback.volume), absorbed(full.volume), 1e-4 * absorbed(full.volume));
}

TEST(MemoryPlan, ASolveThatFitsNothingIsRefusedWithWhatItNeeds) {
  try {
    solve_within(4096);
    FAIL() << "a 4 KiB limit cannot hold 384 voxels' sources";
  } catch (const solver::SolveTooLarge& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("GiB"), std::string::npos) << what;
    EXPECT_NE(what.find("is available"), std::string::npos) << what;
    EXPECT_NE(what.find("384 voxels"), std::string::npos) << what;
  }
}
