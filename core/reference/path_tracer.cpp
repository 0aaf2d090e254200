#include "murk/core/reference/path_tracer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "murk/core/reference/tracer.h"

namespace murk::reference {

namespace {
Estimate finish(const std::vector<std::vector<double>>& batch_means) {
  Estimate e;
  const std::size_t nb = batch_means.front().size();
  const double n = static_cast<double>(batch_means.size());
  e.mean.assign(nb, 0.0);
  e.stderr_.assign(nb, 0.0);
  for (std::size_t k = 0; k < nb; ++k) {
    double s = 0.0, s2 = 0.0;
    for (const auto& b : batch_means) {
      s += b[k];
      s2 += b[k] * b[k];
    }
    const double m = s / n;
    e.mean[k] = m;
    e.stderr_[k] = n > 1.0 ? std::sqrt(std::max(0.0, (s2 / n - m * m)) / (n - 1.0)) : 0.0;
  }
  return e;
}

}  // namespace

ReferenceProbe reference_probe(const scene::SceneDesc& scene, const Eigen::Vector3d& point,
                               const std::vector<Eigen::Vector3d>& directions,
                               const ReferenceOptions& options) {
  const Tracer tracer(scene);
  const int nb = scene.wavelengths.size();
  const int batches = std::max(2, options.batches);
  const long long per_batch = std::max<long long>(1, options.paths / batches);
  const std::size_t nd = directions.size();
  // [batch][quantity][band]: quantity 0..2 = E_d, E_u, E_0, then each
  // direction, then the direct part of E_0.
  const std::size_t q_direct = 3 + nd;
  std::vector<std::vector<std::vector<double>>> sums(
      static_cast<std::size_t>(batches),
      std::vector<std::vector<double>>(4 + nd, std::vector<double>(nb, 0.0)));
  // The direct beams are exact in homogeneous and layered water (every
  // periodic copy of a lamp summed); through a plume their transmittance is a
  // ratio-tracking estimate, so each batch averages its own few.
  const int direct_samples = tracer.random_transmittance() ? 16 : 1;
  parallel_for(batches, options.threads, [&](int bt) {
    auto& s = sums[static_cast<std::size_t>(bt)];
    for (int k = 0; k < nb; ++k) {
      Rng rng(stream_seed(options.seed, std::uint64_t(bt), std::uint64_t(k)));
      for (long long i = 0; i < per_batch; ++i) {
        // A direction the light comes from: half uniform, half toward the lights.
        const Vec3 from = tracer.sample_first_direction(k, point, rng);
        const double l =
            tracer.trace(k, point, from, rng, options.max_depth) / tracer.first_direction_density(k, point, from);
        s[2][k] += l;
        if (from.z() > 0)
          s[0][k] += l * from.z();
        else
          s[1][k] -= l * from.z();
        for (std::size_t d = 0; d < nd; ++d)
          s[3 + d][k] += tracer.trace(k, point, directions[d].normalized(), rng, options.max_depth);
      }
      for (auto& q : s) q[k] /= double(per_batch);
      for (int j = 0; j < direct_samples; ++j)
        tracer.each_beam_all_copies(k, point, rng, [&](const Vec3& d, double e) {
          e /= direct_samples;
          s[q_direct][k] += e;
          s[2][k] += e;
          if (d.z() < 0)
            s[0][k] -= e * d.z();
          else
            s[1][k] += e * d.z();
        });
    }
  });

  auto quantity = [&](std::size_t q) {
    std::vector<std::vector<double>> m;
    for (const auto& b : sums) m.push_back(b[q]);
    return finish(m);
  };
  ReferenceProbe r;
  r.point = point;
  r.e_down = quantity(0);
  r.e_up = quantity(1);
  r.e_scalar = quantity(2);
  for (std::size_t d = 0; d < nd; ++d) r.radiance.push_back(quantity(3 + d));
  r.direct_scalar = quantity(q_direct).mean;
  return r;
}

}  // namespace murk::reference
