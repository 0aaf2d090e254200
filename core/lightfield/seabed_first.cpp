// The veiled lamps' first scattering on the seabed, per point. The solve keeps
// the seabed's diffuse irradiance as one mean per column, which smears a
// spot's scattered light, sharp at its cone's edge, into the dim columns
// around it; and the higher the SH order, the more of the light is scattered
// rather than carried with the direct beam (docs/validation.md, frames and the
// SH order). The first scattering is the sharp part, so the solve keeps its
// share apart (SolvedBand::seabed_first) and the field computes it here on a
// lattice finer than the columns: each veiled lamp's light scattered once
// toward a node, integrated over the sky above it on a set pointed at the
// lamp, with the phase functions less their delta-M peak (the cut peak is
// the direct beam's), as probes integrate it. The objects are left out: frames shade a
// point's diffuse light by them apart (surfaces.cpp, open_sky).

#include <algorithm>
#include <cmath>

#include "murk/core/base/parallel.h"
#include "murk/core/lightfield/light_field_internal.h"

namespace murk::lightfield {

namespace {

constexpr int kNodesPerColumn = 4;       // along each axis, at most
constexpr std::size_t kMaxNodes = 16384;  // nodes times lamps: fewer per column on big grids
constexpr int kPolar = 5;                // each lamp's pointed set: 10 x 10 directions

}  // namespace

namespace detail {

int seabed_nodes_per_column(std::size_t columns, int lamps) {
  const double work = double(columns) * std::max(lamps, 1);
  if (work > double(kMaxNodes)) return 0;
  return std::clamp(static_cast<int>(std::sqrt(double(kMaxNodes) / work)), 1, kNodesPerColumn);
}

void SeabedTable::add(const Vec3& q, float* out) const {
  if (e.empty()) return;
  bilinear_add(e.data(), nx, ny, periodic_x, periodic_y, (q.x() - origin.x()) / dx - 0.5,
               (q.y() - origin.y()) / dy - 0.5, stride, out);
}

}  // namespace detail

void LightField::build_seabed_first(Shared& s) const {
  if (!s.seabed_per_point || !s.bounds.seabed || pose_->veil_lamps.empty()) return;
  const solver::Grid& g = s.grid;
  const int per_column = s.seabed_nodes;
  for (const int vehicle : {0, 1}) {
    const bool any = std::any_of(pose_->veil_lamps.begin(), pose_->veil_lamps.end(),
                                 [&](int l) { return pose_->lamps[std::size_t(l)].vehicle == (vehicle == 1); });
    if (!any) continue;
    detail::SeabedTable& t = vehicle ? s.seabed_first_vehicle : s.seabed_first_world;
    t.nx = g.nx * per_column;
    t.ny = g.ny * per_column;
    t.origin = g.origin;
    t.dx = g.voxel.x() / per_column;
    t.dy = g.voxel.y() / per_column;
    t.periodic_x = s.bounds.periodic_x;
    t.periodic_y = s.bounds.periodic_y;
    t.stride = s.stride;
    t.e.assign(std::size_t(t.nx) * t.ny * t.stride, 0.0f);
    base::parallel_rows(t.ny, 0, [&](int j, int) {
      double e[detail::kMaxStride];
      for (int i = 0; i < t.nx; ++i) {
        const detail::Vec3 q(t.origin.x() + (i + 0.5) * t.dx, t.origin.y() + (j + 0.5) * t.dy,
                             g.origin.z() + 1e-6 * g.voxel.z());
        std::fill(e, e + s.stride, 0.0);
        add_lamp_first(q, kPolar, vehicle, false, e, nullptr, nullptr);
        float* out = t.e.data() + (std::size_t(i) + std::size_t(t.nx) * j) * t.stride;
        for (int k = 0; k < s.stride; ++k) out[k] = static_cast<float>(e[k]);
      }
    });
  }
}

}  // namespace murk::lightfield
