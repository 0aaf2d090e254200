#include "murk/core/render/peak_blur.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "murk/core/render/frame_maker.h"
#include "murk/core/scene/random.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;

namespace {
solver::SolvedVolume solve_text(const std::string& yaml) {
  const scene::SceneDesc s = scene::load_scene_string(yaml);
  return solver::solve(s, solver::resolve_settings(s));
}

std::string scene_with(const std::string& water) {
  return "domain: {size: [6, 6, 4], origin: [-3, -3, 0], lateral: periodic}\nwater: " + water +
         "\nseabed: {albedo: sand}\n"
         "objects: [{type: cable, points: [[-3, 0, 0.05], [3, 0, 0.05]], radius: 0.05, albedo: 0.05}]\n"
         "lights: [{type: point, position: [0, 0.5, 3], power_w: 100}]\n"
         "solver: {grid: [6, 6, 4], directions: S4, sh_order: 3}\n";
}

// Sum per band and the RMS distance from (cx, cy) of band k's light.
double band_sum(const std::vector<float>& img, int stride, int k) {
  double s = 0.0;
  for (std::size_t i = std::size_t(k); i < img.size(); i += std::size_t(stride)) s += double(img[i]);
  return s;
}
double rms_radius(const std::vector<float>& img, int w, int h, int stride, int k, double cx, double cy) {
  double m0 = 0.0, m2 = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = img[(std::size_t(y) * w + x) * stride + k];
      m0 += v;
      m2 += v * ((x - cx) * (x - cx) + (y - cy) * (y - cy));
    }
  return std::sqrt(m2 / m0);
}
}  // namespace

TEST(PeakBlur, KeepsTheLightOfTheImage) {
  // Light is moved, not made or lost. Every band's sum over a random image is
  // unchanged at any peak depth when the image halves evenly down the pyramid
  // (here 160 x 96: its edges then reflect). Otherwise the odd levels' last
  // pixels stand for half a pixel, and some of the light the blur carries
  // there leaves the frame, as it would through a window: with the image
  // bright only in its middle, about 1 % at lambda = 3 (three scatterings'
  // tails reach far).
  const auto vol = solve_text(scene_with("{preset: coastal}"));
  const render::PeakBlur blur(vol, 300.0);
  const int stride = 12;
  for (const auto& [w, h, margin, tolerance] : {std::tuple{160, 96, 0, 1e-5}, std::tuple{157, 101, 30, 2e-2}}) {
    std::vector<float> img(std::size_t(w) * h * stride, 0.0f);
    scene::SplitMix64 rng(3);
    for (int y = margin; y < h - margin; ++y)
      for (int x = margin; x < w - margin; ++x)
        for (int k = 0; k < blur.bands(); ++k) img[(std::size_t(y) * w + x) * stride + k] = static_cast<float>(rng.uniform());
    for (double lambda : {0.05, 0.5, 3.0}) {
      std::vector<float> out = img;
      blur.apply(w, h, stride, out, std::vector<double>(std::size_t(blur.bands()), lambda), 2);
      for (int k = 0; k < blur.bands(); ++k)
        EXPECT_NEAR(band_sum(out, stride, k) / band_sum(img, stride, k), 1.0, tolerance)
            << w << " x " << h << " band " << k << " lambda " << lambda;
      EXPECT_NE(out, img);
    }
  }
}

TEST(PeakBlur, SpreadsFurtherWithDistance) {
  // A point of light: the blurred part spreads wider as more peak
  // scatterings pile up (lambda = f b D grows with the distance D), and the
  // whole of what a surface sends, e^-lambda sharp plus (1 - e^-lambda)
  // blurred, spreads wider still. Turbid water, where lambda reaches several.
  const auto vol = solve_text(scene_with("{preset: turbid_harbor}"));
  const render::PeakBlur blur(vol, 200.0);
  const int w = 257, h = 257, stride = 12, k = 5;
  ASSERT_GT(blur.peak_rate(k), 0.5);
  double last_blurred = 0.0, last_total = 0.0;
  for (double distance : {0.5, 1.0, 2.0, 4.0, 8.0}) {
    const double lambda = blur.peak_rate(k) * distance;
    std::vector<float> img(std::size_t(w) * h * stride, 0.0f);
    img[(std::size_t(h / 2) * w + w / 2) * stride + k] = 1.0f;
    blur.apply(w, h, stride, img, std::vector<double>(std::size_t(blur.bands()), lambda), 2);
    const double blurred = rms_radius(img, w, h, stride, k, w / 2, h / 2);
    const double total = std::sqrt(-std::expm1(-lambda)) * blurred;
    EXPECT_GT(blurred, last_blurred * 1.01) << "D = " << distance << " m";
    EXPECT_GT(total, last_total * 1.05) << "D = " << distance << " m";
    last_blurred = blurred;
    last_total = total;
  }
}

TEST(PeakBlur, NothingToBlurWithoutWater) {
  // No scattering, no peak: the blur leaves an image as it is, and frames
  // through clear "water" are the same with and without it.
  const std::string clear = scene_with("{absorption: 0.05, scattering: 0, phase: isotropic}");
  const auto vol = solve_text(clear);
  const render::PeakBlur blur(vol, 300.0);
  for (int k = 0; k < blur.bands(); ++k) EXPECT_EQ(blur.peak_rate(k), 0.0);
  const int w = 40, h = 30, stride = 12;
  std::vector<float> img(std::size_t(w) * h * stride);
  for (std::size_t i = 0; i < img.size(); ++i) img[i] = int(i % stride) < blur.bands() ? float(i % 17) : 0.0f;
  std::vector<float> out = img;
  blur.apply(w, h, stride, out, std::vector<double>(std::size_t(blur.bands()), 0.0), 1);
  for (std::size_t i = 0; i < img.size(); ++i) EXPECT_NEAR(out[i], img[i], 1e-5f * (1.0f + img[i]));
  const char* film = R"(
camera: {width: 48, height: 36, fov_deg: 70, auto_exposure: false, peak_blur: PEAK}
trajectory: {frame_rate: 1, generator: {type: straight_pass, from: [-1, 0], to: [1, 0], altitude: 1.5, speed: 1.0}}
)";
  auto with = [&](const char* on) {
    std::string y = film;
    y.replace(y.find("PEAK"), 4, on);
    return render::FrameMaker(vol, scene::load_render_string(y), 1).render(1).bands.radiance;
  };
  const auto a = with("true"), b = with("false");
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6f * b[i]) << i;
}

TEST(PeakBlur, BlursAPointWhereItIs) {
  // A point (a lamp in view) spreads evenly about itself, whichever pixel of
  // the pyramid's 2 x 2 blocks it is in: left and right of it the blurred
  // light agrees within 5 % out to 80 pixels, on both parities.
  const auto vol = solve_text(scene_with("{absorption: 0.331, scattering: 0.243, phase: petzold}"));
  const render::PeakBlur blur(vol, 300.0);
  const int w = 480, h = 400, stride = 12;
  for (int x0 : {224, 225}) {
    std::vector<float> img(std::size_t(w) * h * stride, 0.0f);
    img[(std::size_t(176) * w + x0) * stride + 1] = 1.0f;
    const std::vector<double> lambda(std::size_t(stride), 1.0);
    blur.apply(w, h, stride, img, lambda, 1);
    for (int dx : {2, 8, 16, 40, 80}) {
      const double left = img[(std::size_t(176) * w + x0 - dx) * stride + 1];
      const double right = img[(std::size_t(176) * w + x0 + dx) * stride + 1];
      EXPECT_NEAR(left / right, 1.0, 0.05) << "at " << dx << " pixels from a point at x = " << x0;
    }
  }
}
