#include "murk/core/render/peak_blur.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "murk/core/optics/forward_peak.h"
#include "murk/core/optics/water_iop.h"
#include "murk/core/render/renderer.h"
#include "murk/core/scene/random.h"

namespace murk::render {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kMaxLevels = 8;
// The peak's angle at this many equal shares, and this many sampled rays
// for the distribution of the apparent angle (level_weights).
constexpr int kQuantiles = 1024, kSamples = 4096;

// An image of `c` floats per pixel.
struct Plane {
  int w = 0, h = 0, c = 0;
  std::vector<float> v;
  Plane(int w_, int h_, int c_) : w(w_), h(h_), c(c_), v(std::size_t(w_) * h_ * c_, 0.0f) {}
  float* at(int x, int y) { return v.data() + (std::size_t(y) * w + x) * c; }
  const float* at(int x, int y) const { return v.data() + (std::size_t(y) * w + x) * c; }
};

// The same layout over memory the caller owns (the frame's own buffer, so the
// full-size level is neither copied in nor out).
struct View {
  float* v;
  int w, h, c;
  View(Plane& p) : v(p.v.data()), w(p.w), h(p.h), c(p.c) {}
  View(float* v_, int w_, int h_, int c_) : v(v_), w(w_), h(h_), c(c_) {}
  float* at(int x, int y) const { return v + (std::size_t(y) * w + x) * c; }
};

// Half the size, each pixel the mean of the (up to) 2 x 2 it covers. With
// up_add's weights (each coarse pixel hands out as many pixels' worth as it
// covers) the pair keeps the image's sum.
Plane halve(const View& in, int threads) {
  Plane out((in.w + 1) / 2, (in.h + 1) / 2, in.c);
  parallel_rows(out.h, threads, [&](int y, int) {
    const int y0 = 2 * y, y1 = std::min(2 * y + 1, in.h - 1);
    for (int x = 0; x < out.w; ++x) {
      const int x0 = 2 * x, x1 = std::min(2 * x + 1, in.w - 1);
      const float *a = in.at(x0, y0), *b = in.at(x1, y0), *c = in.at(x0, y1), *d = in.at(x1, y1);
      float* o = out.at(x, y);
      for (int k = 0; k < in.c; ++k) o[k] = 0.25f * (a[k] + b[k] + c[k] + d[k]);
    }
  });
  return out;
}

// Mirrored about the edge (-1 -> 0, n -> n - 1): with a symmetric kernel
// every pixel then hands out exactly its light, so blurs keep the sum.
int mirror(int i, int n) {
  if (i < 0) i = -i - 1;
  if (i >= n) i = 2 * n - 1 - i;
  return std::clamp(i, 0, n - 1);
}

// The binomial kernel [1 4 6 4 1] / 16 (sigma 1 pixel) along x and y.
void blur5(Plane& p, int threads) {
  Plane tmp(p.w, p.h, p.c);
  constexpr float kw[5] = {1.0f / 16, 4.0f / 16, 6.0f / 16, 4.0f / 16, 1.0f / 16};
  parallel_rows(p.h, threads, [&](int y, int) {
    for (int x = 0; x < p.w; ++x) {
      float* o = tmp.at(x, y);
      for (int t = -2; t <= 2; ++t) {
        const float* s = p.at(mirror(x + t, p.w), y);
        for (int k = 0; k < p.c; ++k) o[k] += kw[t + 2] * s[k];
      }
    }
  });
  std::fill(p.v.begin(), p.v.end(), 0.0f);
  parallel_rows(p.h, threads, [&](int y, int) {
    for (int t = -2; t <= 2; ++t) {
      const int yy = mirror(y + t, p.h);
      for (int x = 0; x < p.w; ++x) {
        const float* s = tmp.at(x, yy);
        float* o = p.at(x, y);
        for (int k = 0; k < p.c; ++k) o[k] += kw[t + 2] * s[k];
      }
    }
  });
}

// The next level down: blurred by a pixel first, so that a point keeps its
// place (its centroid) whichever pixel of a 2 x 2 it is in; halving alone
// moves it to the coarse pixel's centre, up to half a coarse pixel at every
// level, which shifted a lamp's glow by several pixels.
Plane down(const View& in, int threads) {
  Plane copy(in.w, in.h, in.c);
  std::copy(in.v, in.v + copy.v.size(), copy.v.begin());
  blur5(copy, threads);
  return halve(View(copy), threads);
}

// fine = keep * fine + (coarse upsampled bilinearly to fine's size); keep per
// channel, or 1 when null.
void up_add(const Plane& coarse, const View& fine, const float* keep, int threads) {
  auto axis = [](int i, int n, int& j0, int& j1, float& f) {
    const double c = 0.5 * i - 0.25;
    const double fl = std::floor(c);
    j0 = std::clamp(static_cast<int>(fl), 0, n - 1);
    j1 = std::clamp(static_cast<int>(fl) + 1, 0, n - 1);
    f = static_cast<float>(c - fl);
  };
  parallel_rows(fine.h, threads, [&](int y, int) {
    int y0, y1;
    float fy;
    axis(y, coarse.h, y0, y1, fy);
    for (int x = 0; x < fine.w; ++x) {
      int x0, x1;
      float fx;
      axis(x, coarse.w, x0, x1, fx);
      const float *a = coarse.at(x0, y0), *b = coarse.at(x1, y0), *c = coarse.at(x0, y1), *d = coarse.at(x1, y1);
      const float wa = (1 - fx) * (1 - fy), wb = fx * (1 - fy), wc = (1 - fx) * fy, wd = fx * fy;
      float* o = fine.at(x, y);
      for (int k = 0; k < fine.c; ++k) {
        const float u = wa * a[k] + wb * b[k] + wc * c[k] + wd * d[k];
        o[k] = (keep ? keep[k] * o[k] : o[k]) + u;
      }
    }
  });
}

// Level l of the pyramid (l >= 1): down l times, blur, up l times.
Plane level_response(const Plane& in, int level, int threads) {
  std::vector<Plane> chain{in};
  for (int l = 0; l < level; ++l) chain.push_back(down(chain.back(), threads));
  blur5(chain.back(), threads);
  for (int l = level; l > 0; --l) {
    Plane& fine = chain[std::size_t(l - 1)];
    std::fill(fine.v.begin(), fine.v.end(), 0.0f);
    up_add(chain[std::size_t(l)], fine, nullptr, threads);
  }
  return chain.front();
}
}  // namespace

std::vector<double> PeakBlur::level_sigmas(int levels) {
  // Each level's effective Gaussian width, measured once: a line through the
  // chain (the operations are separable, so one axis tells).
  static const std::vector<double> sigmas = [] {
    std::vector<double> s{0.0};
    for (int l = 1; l <= kMaxLevels; ++l) {
      const int n = 64 << l;
      double var = 0.0;
      for (int offset = 0; offset < 2; ++offset) {  // both parities of the line's place
        Plane p(n, 1, 1);
        const int centre = n / 2 + offset;
        p.v[std::size_t(centre)] = 1.0f;
        const Plane r = level_response(p, l, 1);
        double m0 = 0.0, m1 = 0.0, m2 = 0.0;
        for (int i = 0; i < n; ++i) {
          const double w = r.v[std::size_t(i)];
          m0 += w;
          m1 += w * (i - centre);
          m2 += w * (i - centre) * (i - centre);
        }
        var += 0.5 * (m2 / m0 - (m1 / m0) * (m1 / m0));
      }
      s.push_back(std::sqrt(var));
    }
    return s;
  }();
  return std::vector<double>(sigmas.begin(), sigmas.begin() + std::min(levels, kMaxLevels) + 1);
}

PeakBlur::PeakBlur(const solver::SolvedVolume& volume, double pixels_per_radian)
    : pixels_per_radian_(pixels_per_radian) {
  const scene::SceneDesc& sc = volume.scene;
  const optics::WaterIop iop = optics::make_water_iop(sc.water, sc.wavelengths);
  const int order = volume.sh_order;
  const bool delta_m = volume.report.settings.delta_m;
  for (int k = 0; k < sc.wavelengths.size(); ++k) {
    const optics::PhaseFunction& p = iop.phase[std::size_t(k)];
    const std::vector<double> chi = p.legendre_moments(order + 1);
    const double f = delta_m && iop.sigma_s[k] > 0.0 ? std::clamp(chi[std::size_t(order + 1)], 0.0, 1.0 - 1e-9) : 0.0;
    rate_.push_back(f * iop.sigma_s[k]);
    // The peak's scattering angle at kQuantiles equal shares.
    const optics::ForwardPeak peak = optics::forward_peak(optics::DeltaMPeak(p, order, f));
    std::vector<double> quantile(kQuantiles, 0.0);
    std::size_t bin = 0;
    double below = 0.0;
    for (int j = 0; j < kQuantiles && f > 0.0; ++j) {
      const double q = (j + 0.5) / kQuantiles;
      while (bin + 1 < peak.weight.size() && below + peak.weight[bin] < q) below += peak.weight[bin++];
      quantile[std::size_t(j)] = peak.theta[bin];
    }
    theta_quantile_.push_back(std::move(quantile));
  }
}

std::vector<double> PeakBlur::level_weights(int band, double lambda, int levels) const {
  const std::vector<double> sigma = level_sigmas(levels);
  // The apparent angle of light that scattered in the peak n >= 1 times on a
  // ray (n Poisson with mean lambda): each scattering at a uniform fraction u
  // of the way from the camera turns it by theta (1 - u) in a uniform
  // azimuth, and the turns add as small-angle vectors. Sampled, seeded: the
  // same every frame. (Several scatterings both widen the core and, as the
  // peak's tail is heavy, add their tails: n of them reach n times as far
  // out as often.)
  const std::vector<double>& quantile = theta_quantile_[std::size_t(band)];
  std::vector<double> alpha(kSamples, 0.0);
  scene::SplitMix64 rng(0x9e3779b97f4a7c15ULL + std::uint64_t(band));
  const double p_none = std::exp(-lambda);
  for (double& a : alpha) {
    // n from Poisson(lambda) given n >= 1, by its cumulative sum.
    const double u = p_none + (1.0 - p_none) * rng.uniform();
    double term = p_none, cumulative = p_none;
    int n = 0;
    while (cumulative < u && n < 64) {
      ++n;
      term *= lambda / n;
      cumulative += term;
    }
    n = std::max(n, 1);
    double x = 0.0, y = 0.0;
    for (int i = 0; i < n; ++i) {
      const double theta = quantile[std::min<std::size_t>(kQuantiles - 1, std::size_t(rng.uniform() * kQuantiles))];
      const double turn = theta * (1.0 - rng.uniform()), phi = 2.0 * kPi * rng.uniform();
      x += turn * std::cos(phi);
      y += turn * std::sin(phi);
    }
    a = std::hypot(x, y) * pixels_per_radian_;  // in pixels
  }
  std::sort(alpha.begin(), alpha.end());
  auto share_below = [&](double pixels) {
    return double(std::lower_bound(alpha.begin(), alpha.end(), pixels) - alpha.begin()) / double(alpha.size());
  };
  // A Gaussian of width sigma moves light by 1.25 sigma on average: each
  // level takes the apparent angles within its octave around that.
  const int n = static_cast<int>(sigma.size()) - 1;
  std::vector<double> w(std::size_t(n) + 1, 0.0);
  double below = share_below(0.5 * 1.25 * sigma[1]);
  w[0] = below;
  for (int l = 1; l <= n; ++l) {
    const double edge = l < n ? share_below(1.25 * std::sqrt(sigma[std::size_t(l)] * sigma[std::size_t(l + 1)])) : 1.0;
    w[std::size_t(l)] = std::max(0.0, edge - below);
    below = edge;
  }
  return w;
}

void PeakBlur::apply(int width, int height, int stride, std::span<float> light, std::span<const double> lambda,
                     int threads) const {
  int levels = 0;
  for (int w = width, h = height; levels < kMaxLevels && w >= 8 && h >= 8; w = (w + 1) / 2, h = (h + 1) / 2) ++levels;
  if (levels == 0) return;
  // Weights per level and band.
  std::vector<std::vector<float>> weight(std::size_t(levels) + 1, std::vector<float>(std::size_t(stride), 0.0f));
  for (int k = 0; k < bands(); ++k) {
    const std::vector<double> w = level_weights(k, lambda[std::size_t(k)], levels);
    for (int l = 0; l <= levels; ++l) weight[std::size_t(l)][std::size_t(k)] = static_cast<float>(w[std::size_t(l)]);
  }
  // pyramid[l - 1] is level l; level 0 is `light` itself.
  const View full(light.data(), width, height, stride);
  std::vector<Plane> pyramid;
  pyramid.push_back(down(full, threads));
  for (int l = 2; l <= levels; ++l) pyramid.push_back(down(pyramid.back(), threads));
  // Collapse from the coarsest level: acc = w_l blur(level l) + up(acc).
  Plane acc(pyramid.back().w, pyramid.back().h, stride);
  for (int l = levels; l >= 1; --l) {
    Plane& p = pyramid[std::size_t(l) - 1];
    blur5(p, threads);
    const float* wl = weight[std::size_t(l)].data();
    for (std::size_t i = 0; i < p.v.size(); ++i) p.v[i] *= wl[i % std::size_t(stride)];
    if (l < levels) up_add(acc, p, nullptr, threads);
    acc = std::move(p);
  }
  up_add(acc, full, weight[0].data(), threads);
}

}  // namespace murk::render
