#pragma once
// The quality presets: what each spends on the solve and on every frame. The
// one place they are written; the solver's settings and the renderer's
// sampling both read them here, and any key under `solver:` overrides the
// solve's part. The figures behind them are in docs/tradeoff.md.

#include "murk/core/scene/scene_desc.h"

namespace murk::scene {

struct QualityPreset {
  // The solve.
  int grid_long_axis = 24;  // voxels along the domain's longest axis (the others in proportion)
  // Finer where the water is optically thick: no voxel deeper than this
  // (K' times its side) on any axis, within the voxel budget (docs/solver.md).
  double voxel_optical_depth = 0.25;
  double max_voxels = 2.5e5;
  int sn_order = 8;         // level-symmetric S_N
  int sh_order = 1;
  // Where the water's single-scattering albedo reaches `diffuse_albedo`, a
  // photon scatters 1 / (1 - albedo) times on average, and what a frame or a
  // probe sees is mostly multiply scattered light, whose angular detail the
  // directions and the SH order carry (single scattering is exact along rays).
  // The solve then uses at least these (docs/validation.md, the multiple
  // scattering rule). Above 1: never.
  double diffuse_albedo = 2.0;
  int diffuse_sn_order = 8;
  int diffuse_sh_order = 3;
  double tolerance = 1e-4;
  int max_orders = 1000;
  // The frames (docs/renderer.md): how finely a frame samples the water's
  // in-scattered light and the surfaces' lighting, and whether it blurs the
  // forward peak (with the camera's `peak_blur` also on).
  int lattice_across = 80;
  int surface_step = 1;
  bool peak_blur = true;
  // The promise (issue 16): the relative error a frame or irradiance of this
  // preset should stay within. The solve's error estimate is set against it.
  double error_target = 0.05;
};

const QualityPreset& quality_preset(Quality quality);

}  // namespace murk::scene
