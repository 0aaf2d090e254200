// Reading the solver settings: the preset and its overrides.
#include "murk/core/scene/scene_loader_internal.h"

#include <exception>

namespace murk::scene::detail {

void Loader::solver(MapReader& top, SceneDesc& s) {
  const Node n = top.get("solver");
  if (!n.defined()) return;
  MapReader m(n, "solver", d_);
  if (!m.valid()) return;
  SolverDesc& sv = s.solver;
  if (auto q = m.choice("quality", {"fast", "default", "high"}))
    sv.quality = *q == "fast" ? Quality::fast : *q == "high" ? Quality::high : Quality::standard;
  const Node g = m.get("grid");
  if (g.defined()) {
    std::array<int, 3> grid{};
    bool ok = true;
    if (g.is_scalar()) {
      if (auto v = read_integer(g, m.path("grid"), d_)) grid = {*v, *v, *v}; else ok = false;
    } else if (g.is_sequence() && g.size() == 3) {
      for (std::size_t i = 0; i < 3; ++i) {
        if (auto v = read_integer(g[i], index_path(m.path("grid"), i), d_))
          grid[i] = *v;
        else ok = false;
      }
    } else {
      d_.error(m.path("grid"), "must be a voxel count or [nx, ny, nz]", line_of(g));
      ok = false;
    }
    for (int i = 0; ok && i < 3; ++i)
      if (!check_range(grid[i], Range::closed(1, 1024), g.is_scalar() ? m.path("grid") : index_path(m.path("grid"), i), d_))
        ok = false;
    if (ok) sv.grid = grid;
  }
  const Node dirs = m.get("directions");
  if (dirs.defined()) {
    if (dirs.is_scalar()) {
      const std::string v = dirs.text();
      int order = 0;
      bool ok = v.size() >= 2 && (v[0] == 'S' || v[0] == 's');
      if (ok) {
        try {
          std::size_t used = 0;
          order = std::stoi(v.substr(1), &used);
          ok = used == v.size() - 1;
        } catch (const std::exception&) {
          ok = false;
        }
      }
      if (!ok || order < 2 || order > 16 || order % 2) {
        d_.error(m.path("directions"),
                 "must be a level-symmetric set S2, S4, ..., S16 or {polar: N, azimuthal: M}, "
                 "got \"" + v + "\"",
                 line_of(dirs));
      } else {
        sv.quadrature = QuadratureKind::level_symmetric;
        sv.sn_order = order;
      }
    } else {
      MapReader d(dirs, m.path("directions"), d_);
      if (d.valid()) {
        auto polar = d.integer("polar", true);
        auto az = d.integer("azimuthal", true);
        bool ok = polar && az;
        if (polar && !check_range(*polar, Range::closed(2, 64), d.path("polar"), d_)) ok = false;
        if (az && !check_range(*az, Range::closed(4, 128), d.path("azimuthal"), d_)) ok = false;
        if (polar && *polar % 2) {
          d_.error(d.path("polar"), "must be even (the set is symmetric about the horizon), got " +
                                        std::to_string(*polar));
          ok = false;
        }
        if (az && *az % 4) {
          d_.error(d.path("azimuthal"), "must be a multiple of 4 (the set is symmetric in each quadrant), got " +
                                            std::to_string(*az));
          ok = false;
        }
        if (ok) {
          sv.quadrature = QuadratureKind::product;
          sv.polar = polar;
          sv.azimuthal = az;
        }
        d.finish();
      }
    }
  }
  if (auto v = m.integer("sh_order")) {
    if (check_range(*v, Range::closed(0, 32), m.path("sh_order"), d_)) sv.sh_order = *v;
  }
  if (auto v = m.number("tolerance")) {
    if (check_range(*v, Range::open(0.0, 1.0), m.path("tolerance"), d_)) sv.tolerance = *v;
  }
  if (auto v = m.integer("max_orders")) {
    if (check_range(*v, Range::closed(1, 100000), m.path("max_orders"), d_)) sv.max_orders = *v;
  }
  if (auto v = m.boolean("delta_m")) sv.delta_m = *v;
  if (auto v = m.number("voxel_optical_depth")) {
    if (check_range(*v, Range::open_closed(0.0, 10.0), m.path("voxel_optical_depth"), d_)) sv.voxel_optical_depth = *v;
  }
  if (auto v = m.integer("veil_cells")) {
    if (check_range(*v, Range::closed(0, 8), m.path("veil_cells"), d_)) sv.veil_cells = *v;
  }
  m.finish();
}

}  // namespace murk::scene::detail
