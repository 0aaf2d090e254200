#include "murk/core/reference/path_tracer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "murk/core/reference/tracer.h"

namespace murk::reference {

namespace {
constexpr double kPi = std::numbers::pi;

// A uniform direction on the sphere.
Vec3 uniform_direction(Rng& rng) {
  const double z = 1.0 - 2.0 * rng.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * rng.uniform();
  return {s * std::cos(phi), s * std::sin(phi), z};
}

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
  // [batch][quantity][band]: quantity 0..2 = E_d, E_u, E_0, then each direction.
  std::vector<std::vector<std::vector<double>>> sums(
      static_cast<std::size_t>(batches),
      std::vector<std::vector<double>>(3 + nd, std::vector<double>(nb, 0.0)));
  parallel_for(batches, options.threads, [&](int bt) {
    auto& s = sums[static_cast<std::size_t>(bt)];
    for (int k = 0; k < nb; ++k) {
      Rng rng(stream_seed(options.seed, std::uint64_t(bt), std::uint64_t(k)));
      for (long long i = 0; i < per_batch; ++i) {
        // A uniform direction on the sphere; the light comes from it.
        const Vec3 from = uniform_direction(rng);
        const double l = tracer.trace(k, point, from, rng, options.max_depth) * 4.0 * kPi;
        s[2][k] += l;
        if (from.z() > 0)
          s[0][k] += l * from.z();
        else
          s[1][k] -= l * from.z();
        for (std::size_t d = 0; d < nd; ++d)
          s[3 + d][k] += tracer.trace(k, point, directions[d].normalized(), rng, options.max_depth);
      }
      for (auto& q : s) q[k] /= double(per_batch);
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
  // The direct beams, exactly (no randomness for homogeneous and layered water;
  // every periodic copy of a lamp summed).
  r.direct_scalar.assign(static_cast<std::size_t>(nb), 0.0);
  Rng rng(options.seed ^ 0xabcdefULL);
  for (int k = 0; k < nb; ++k)
    tracer.each_beam_all_copies(k, point, rng, [&](const Vec3& d, double e) {
      r.direct_scalar[k] += e;
      r.e_scalar.mean[k] += e;
      if (d.z() < 0)
        r.e_down.mean[k] -= e * d.z();
      else
        r.e_up.mean[k] += e * d.z();
    });
  return r;
}

}  // namespace murk::reference
