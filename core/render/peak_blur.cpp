#include "murk/core/render/peak_blur.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "murk/core/optics/water_iop.h"
#include "murk/core/render/renderer.h"

namespace murk::render {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kMaxLevels = 8;

double legendre(int l, double x) {
  double p0 = 1.0, p1 = x;
  if (l == 0) return p0;
  for (int k = 2; k <= l; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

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
Plane down(const View& in, int threads) {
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
  // Scattering angle (log-spaced through the peak) and apparent angle grids.
  const int n_theta = 3000, n_alpha = 400;
  std::vector<double> theta(n_theta), d_omega(n_theta);
  for (int i = 0; i < n_theta; ++i) theta[i] = 1e-7 * std::pow(kPi / 1e-7, double(i) / (n_theta - 1));
  for (int i = 0; i < n_theta; ++i) {
    const double lo = i ? 0.5 * (theta[i] + theta[i - 1]) : 0.0, hi = i + 1 < n_theta ? 0.5 * (theta[i] + theta[i + 1]) : kPi;
    d_omega[i] = 2.0 * kPi * (std::cos(lo) - std::cos(hi));
  }
  alpha_.resize(n_alpha);
  for (int i = 0; i < n_alpha; ++i) alpha_[i] = 1e-6 * std::pow(kPi / 1e-6, double(i) / (n_alpha - 1));
  for (int k = 0; k < sc.wavelengths.size(); ++k) {
    const optics::PhaseFunction& p = iop.phase[std::size_t(k)];
    const std::vector<double> chi = p.legendre_moments(order + 1);
    const double f = delta_m && iop.sigma_s[k] > 0.0 ? std::clamp(chi[std::size_t(order + 1)], 0.0, 1.0 - 1e-9) : 0.0;
    rate_.push_back(f * iop.sigma_s[k]);
    // The peak: what the truncated series (1 - f) p' leaves of p.
    std::vector<double> peak(n_theta, 0.0);
    double total = 0.0;
    if (f > 0.0)
      for (int i = 0; i < n_theta; ++i) {
        const double mu = std::cos(theta[i]);
        double series = 0.0;
        for (int l = 0; l <= order; ++l) series += (2 * l + 1) / (4 * kPi) * (chi[std::size_t(l)] - f) * legendre(l, mu);
        peak[i] = std::max(0.0, p.eval_angle(theta[i]) - series) * d_omega[i];
        total += peak[i];
      }
    // P(alpha <= a) = sum over theta of P(theta) min(1, a / theta), as u is uniform.
    std::vector<double> cdf(n_alpha, 1.0);
    if (total > 0.0)
      for (int a = 0; a < n_alpha; ++a) {
        double c = 0.0;
        for (int i = 0; i < n_theta; ++i) c += peak[i] * std::min(1.0, alpha_[a] / theta[i]);
        cdf[a] = c / total;
      }
    alpha_cdf_.push_back(std::move(cdf));
  }
}

std::vector<double> PeakBlur::level_weights(int band, double lambda, int levels) const {
  const std::vector<double> sigma = level_sigmas(levels);
  const std::vector<double>& cdf = alpha_cdf_[std::size_t(band)];
  // Several scatterings widen the spread by about sqrt(E[n | n >= 1]).
  const double widen = lambda > 1e-6 ? std::sqrt(lambda / -std::expm1(-lambda)) : 1.0;
  auto share_below = [&](double pixels) {  // P(alpha < pixels)
    const double a = pixels / (pixels_per_radian_ * widen);
    if (a <= alpha_.front()) return cdf.front() * a / alpha_.front();
    if (a >= alpha_.back()) return 1.0;
    const auto it = std::upper_bound(alpha_.begin(), alpha_.end(), a);
    const std::size_t i = std::size_t(it - alpha_.begin());
    const double f = (std::log(a) - std::log(alpha_[i - 1])) / (std::log(alpha_[i]) - std::log(alpha_[i - 1]));
    return cdf[i - 1] + f * (cdf[i] - cdf[i - 1]);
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
