#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "murk/cli/commands.h"
#include "murk/core/lightfield/error_estimate.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"
#include "murk/core/solver/volume_file.h"

namespace murk::cli {

namespace {
std::atomic<bool> g_cancel{false};
extern "C" void on_interrupt(int) { g_cancel.store(true); }
}  // namespace

int solve_command(const Args& args) {
  std::string scene_path, out_path;
  bool quiet = false, estimate = false;
  int threads = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) out_path = args[++i];
    else if (args[i] == "--quiet") quiet = true;
    else if (args[i] == "--estimate-error") estimate = true;
    else if (args[i] == "--threads" && i + 1 < args.size()) threads = std::stoi(args[++i]);
    else if (scene_path.empty()) scene_path = args[i];
    else {
      std::cerr << "murk solve: unexpected argument '" << args[i] << "'\n";
      return 2;
    }
  }
  if (scene_path.empty() || out_path.empty()) {
    std::cerr << "usage: murk solve SCENE -o VOLUME [--threads N] [--estimate-error] [--quiet]\n"
                 "  --estimate-error  solve the band nearest 500 nm again on half the grid and with about half\n"
                 "                    the directions, and report the changes (docs/solver.md)\n";
    return 2;
  }
  std::ifstream in(scene_path);
  if (!in) {
    std::cerr << scene_path << ": cannot open the scene file\n";
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  scene::SceneDesc scene;
  try {
    scene = scene::load_scene_string(text.str(), scene_path);
  } catch (const scene::SceneError& e) {
    std::cerr << e.report();
    return 1;
  }
  solver::SolverSettings settings = solver::resolve_settings(scene);
  settings.threads = threads;
  solver::SolveControl control;
  control.cancel = &g_cancel;
  std::signal(SIGINT, on_interrupt);
  if (!quiet)
    control.on_progress = [](const solver::Progress& p) {
      const int width = 30;
      const int filled = p.bands > 0 ? width * p.band / p.bands : 0;
      std::fprintf(stderr, "\r[%-*s] band %2d/%d  sweep %4d  residual %8.2e  %6.1f s  ~%5.1f s left ", width,
                   std::string(static_cast<std::size_t>(filled), '#').c_str(), p.band + 1, p.bands, p.sweep,
                   p.residual, p.elapsed, p.remaining);
      std::fflush(stderr);
    };
  try {
    solver::SolvedVolume v = solver::solve(scene, settings, control);
    if (estimate) lightfield::add_error_estimate(v, control);
    if (!quiet) std::fprintf(stderr, "\n");
    solver::write_volume(v, out_path);
    std::cout << "scene " << scene.name << " solved -> " << out_path << '\n' << v.report.text();
  } catch (const solver::SolveCancelled&) {
    std::cerr << "\nmurk solve: cancelled; nothing written\n";
    return 130;
  }
  return 0;
}

}  // namespace murk::cli
