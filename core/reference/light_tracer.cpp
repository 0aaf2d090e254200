#include "murk/core/reference/light_tracer.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "murk/core/reference/tracer.h"

namespace murk::reference {

std::vector<Estimate> forward_downwelling(const scene::SceneDesc& scene,
                                          const std::vector<Eigen::Vector3d>& points,
                                          const ForwardOptions& options) {
  const Tracer tracer(scene);
  if (!tracer.photons_cover_lights())
    throw std::invalid_argument("forward irradiance: the sun is not traced forward");
  const int nb = tracer.bands(), batches = std::max(2, options.batches);
  const std::size_t np = points.size();
  const double r2 = options.radius_m * options.radius_m;
  const long long per_batch = std::max<long long>(1, options.photons / batches);
  // [batch][point][band]: the weight that crossed each disk downward.
  std::vector<std::vector<std::vector<double>>> crossed(
      static_cast<std::size_t>(batches),
      std::vector<std::vector<double>>(np, std::vector<double>(nb, 0.0)));
  bool any_flux = false;
  for (int k = 0; k < nb; ++k) any_flux = any_flux || tracer.emitted_flux(k) > 0.0;
  if (!any_flux) throw std::invalid_argument("forward irradiance: the scene has no lamp");
  parallel_for(batches * nb, options.threads, [&](int job) {
    const int bt = job / nb, k = job % nb;
    auto& sum = crossed[std::size_t(bt)];
    Rng rng(stream_seed(options.seed, std::uint64_t(bt), std::uint64_t(k)));
    const Tracer::Flight tally = [&](const Vec3& from, const Vec3& dir, double length,
                                     double weight) {
      if (!(dir.z() < 0.0)) return;
      const double z_end = from.z() + length * dir.z();
      for (std::size_t i = 0; i < np; ++i) {
        const Vec3& q = points[i];
        if (!(from.z() > q.z() && z_end <= q.z())) continue;
        const Vec3 c = tracer.wrap(from + (q.z() - from.z()) / dir.z() * dir);
        if ((c.head<2>() - q.head<2>()).squaredNorm() < r2) sum[i][std::size_t(k)] += weight;
      }
    };
    for (long long n = 0; n < per_batch; ++n) tracer.trace_photon(k, rng, options.max_depth, tally);
  });
  std::vector<Estimate> out(np);
  const double area = std::numbers::pi * r2;
  for (std::size_t i = 0; i < np; ++i) {
    out[i].mean.assign(std::size_t(nb), 0.0);
    out[i].stderr_.assign(std::size_t(nb), 0.0);
    for (int k = 0; k < nb; ++k) {
      const double scale = tracer.emitted_flux(k) / (double(per_batch) * area);
      double s = 0.0, s2 = 0.0;
      for (int bt = 0; bt < batches; ++bt) {
        const double e = crossed[std::size_t(bt)][i][std::size_t(k)] * scale;
        s += e;
        s2 += e * e;
      }
      const double m = s / batches;
      out[i].mean[std::size_t(k)] = m;
      out[i].stderr_[std::size_t(k)] =
          std::sqrt(std::max(0.0, s2 / batches - m * m) / (batches - 1));
    }
  }
  return out;
}

}  // namespace murk::reference
