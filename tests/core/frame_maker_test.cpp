#include "murk/core/render/frame_maker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {
const char* kScene = R"(
domain: {size: [8, 6, 4], origin: [-4, -3, 0], lateral: periodic}
water: {preset: coastal}
seabed: {albedo: sand}
objects: [{type: cable, points: [[-4, -0.3, 0.06], [0, 0.1, 0.06], [4, 0.3, 0.06]], radius: 0.06, albedo: 0.05}]
vehicle: {position: [0, 0, 2]}
lights:
  - {type: spot, mount: vehicle, offset: [0.4, 0, -0.15], aim: [0.2, 0, -1], inner_deg: 30, outer_deg: 50, power_w: 20, spectrum: white_led}
solver: {quality: fast, grid: [16, 12, 8]}
)";

const char* kRender = R"(
camera: {width: 96, height: 72, fov_deg: 70, distortion: {k1: -0.1}, tilt_deg: 80,
         noise: {full_well_e: 5000, read_noise_e: 3, seed: 4}}
trajectory:
  frame_rate: 1
  generator: {type: follow_cable, altitude: 2.0, lateral_offset: 0.1, speed: 1.0, seed: 2}
)";

solver::SolvedVolume solve_scene() {
  const scene::SceneDesc s = scene::load_scene_string(kScene);
  return solver::solve(s, solver::resolve_settings(s));
}
}  // namespace

TEST(FrameMaker, CentrelineAgreesWithTheMask) {
  const auto vol = solve_scene();
  const render::FrameMaker maker(vol, scene::load_render_string(kRender));
  ASSERT_GE(maker.frames(), 5);
  const render::Frame f = maker.render(3);
  ASSERT_TRUE(f.truth.cable_visible);
  const int w = f.image.width;
  int checked = 0;
  for (const auto& run : f.truth.centreline)
    for (const auto& p : run) {
      // The mask's run of cable pixels on this row is centred on the centreline.
      const int y = static_cast<int>(p.y());
      int x0 = static_cast<int>(p.x()), x1 = x0;
      if (!f.truth.cable_mask[std::size_t(y) * w + x0]) continue;  // grazing points at the cable's ends
      while (x0 > 0 && f.truth.cable_mask[std::size_t(y) * w + x0 - 1]) --x0;
      while (x1 + 1 < w && f.truth.cable_mask[std::size_t(y) * w + x1 + 1]) ++x1;
      if (x0 == 0 || x1 == w - 1) continue;  // cut by the image edge
      EXPECT_NEAR(0.5 * (x0 + x1 + 1), p.x(), 1.5) << "row " << y;
      ++checked;
    }
  EXPECT_GT(checked, 10);
}

TEST(FrameMaker, FramesAreDeterministicForASeed) {
  const auto vol = solve_scene();
  const auto desc = scene::load_render_string(kRender);
  const render::FrameMaker a(vol, desc, 1), b(vol, desc, 2);
  const auto fa = a.render(2), fb = b.render(2);
  EXPECT_EQ(fa.image.linear, fb.image.linear);
  auto other = desc;
  other.camera.seed = 5;
  const render::FrameMaker c(vol, other);
  EXPECT_NE(c.render(2).image.linear, fa.image.linear);  // the noise changes with the seed
}

TEST(FrameMaker, VehicleLightsMoveWithTheCamera) {
  // The spot lights the seabed under the vehicle: the band radiance at the image
  // centre is about the same at the start and the end of an 8 m pass (a lamp
  // left where the scene was solved would leave one end dark).
  const auto vol = solve_scene();
  auto desc = scene::load_render_string(kRender);
  desc.camera.auto_exposure = false;
  desc.camera.full_well_e = 0.0;
  const render::FrameMaker maker(vol, desc);
  const int last = maker.frames() - 1;
  const auto first = maker.render(0), end = maker.render(last);
  const std::size_t centre = (std::size_t(36) * 96 + 48) * std::size_t(first.bands.bands) + 5;
  const double a = first.bands.radiance[centre], b = end.bands.radiance[centre];
  EXPECT_NEAR(a / b, 1.0, 0.3) << "start " << a << " end " << b;
  EXPECT_GT(b, 0.0);
}

TEST(RenderLoader, ReportsPathsOfBadValues) {
  const std::pair<const char*, const char*> cases[] = {
      {"camera: {width: 2}\ntrajectory: {waypoints: [{t: 0, position: [0, 0, 1]}]}", "camera.width"},
      {"camera: {sensor: infrared}\ntrajectory: {waypoints: [{t: 0, position: [0, 0, 1]}]}", "camera.sensor"},
      {"trajectory: {waypoints: [{t: 1, position: [0, 0, 1]}, {t: 0.5, position: [1, 0, 1]}]}",
       "trajectory.waypoints[1].t"},
      {"trajectory: {generator: {type: spiral}}", "trajectory.generator.type"},
      {"trajectory: {frame_rate: 0, generator: {type: follow_cable}}", "trajectory.frame_rate"},
      {"camera: {bits: 12}\ntrajectory: {generator: {type: follow_cable}}", "camera.bits"},
      {"camera: {}\n", "trajectory"},
      {"trajectory: {generator: {type: crossing_pass, angle_deg: 200}}", "trajectory.generator.angle_deg"},
      {"trajectory: {generator: {type: crossing_pass, length: 0}}", "trajectory.generator.length"},
      {"trajectory: {generator: {type: follow_cable, cable: \"\"}}", "trajectory.generator.cable"},
  };
  for (const auto& [yaml, path] : cases) {
    try {
      scene::load_render_string(yaml);
      ADD_FAILURE() << "loaded: " << yaml;
    } catch (const scene::SceneError& e) {
      EXPECT_EQ(e.errors().front().path, path) << e.report();
    }
  }
}

TEST(FrameMaker, MotionBlurAveragesPosesOverTheExposure) {
  // A vehicle flying at 2 m/s across the cable, 2 m up, exposing for 0.2 s:
  // the frame is the mean of frames at 5 poses spread over the exposure, so
  // the cable's image smears along the motion: its profile's variance grows
  // by that of the 5 sample shifts, (0.4 m fx / 2 m)^2 (5^2 - 1) / (12 5^2).
  // A vehicle standing still gets no blur at all.
  const auto vol = solve_scene();
  const char* film = R"(
camera: {width: 96, height: 72, fov_deg: 70, tilt_deg: 90, auto_exposure: false, exposure_s: 0.2, flat_port: false,
         peak_blur: false, motion_blur: {samples: 5}}
trajectory:
  frame_rate: 2
  waypoints: [{t: 0, position: [-1, -2, 2], yaw_deg: 90}, {t: 2, position: [-1, END, 2], yaw_deg: 90}]
)";
  auto desc_for = [&](const char* end, bool blur) {
    std::string y = film;
    y.replace(y.find("END"), 3, end);
    auto d = scene::load_render_string(y);
    if (!blur) d.camera.motion_blur_samples = 0;
    return d;
  };
  {
    const render::FrameMaker blurred(vol, desc_for("-2", true), 2), sharp(vol, desc_for("-2", false), 2);
    const auto a = blurred.render(2).bands.radiance, b = sharp.render(2).bands.radiance;
    for (std::size_t i = 0; i < a.size(); i += 7) EXPECT_NEAR(a[i], b[i], 1e-5f * b[i]) << "standing still";
  }
  const auto moving = desc_for("2", false);
  const render::FrameMaker blurred(vol, desc_for("2", true), 2), sharp(vol, moving, 2);
  const render::Frame f = blurred.render(2);
  ASSERT_NEAR(f.truth.pose.position.y(), 0.0, 1e-9);
  // The mean of sharp frames at the five times.
  const render::Trajectory traj = render::trajectory_of(vol.scene, moving.trajectory);
  std::vector<double> mean(f.bands.radiance.size(), 0.0);
  for (int s = 0; s < 5; ++s) {
    const render::Pose p = traj.at(f.truth.pose.t + ((s + 0.5) / 5 - 0.5) * 0.2);
    const auto b = render::render_bands(lightfield::LightField(vol).moved(render::vehicle_at(p)), p,
                                        render::PixelRays(sharp.camera()), render::mount_of(moving.camera),
                                        sharp.render_options());
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += double(b.radiance[i]) / 5.0;
  }
  double err = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    err += (double(f.bands.radiance[i]) - mean[i]) * (double(f.bands.radiance[i]) - mean[i]);
    norm += mean[i] * mean[i];
  }
  EXPECT_LT(std::sqrt(err / norm), 1e-5);
  // The cable's dip below the sand down the middle column (the sand's own
  // gradient taken as linear across the 33 rows around the cable): its variance.
  const render::Frame still = sharp.render(2);
  const int w = 96, h = 72, nb = f.bands.bands, k = 5;
  int centre = 0, count = 0;
  for (int y = 0; y < h; ++y)
    if (still.truth.cable_mask[std::size_t(y) * w + w / 2]) centre += y, ++count;
  ASSERT_GT(count, 0);
  centre /= count;
  ASSERT_TRUE(centre >= 16 && centre + 16 < h);
  auto dip_variance = [&](const std::vector<float>& r) {
    auto at = [&](int y) { return double(r[(std::size_t(y) * w + w / 2) * nb + k]); };
    const int y0 = centre - 16, y1 = centre + 16;
    double m0 = 0.0, m1 = 0.0, m2 = 0.0;
    for (int y = y0; y <= y1; ++y) {
      const double sand = at(y0) + (at(y1) - at(y0)) * (y - y0) / double(y1 - y0);
      const double dip = std::max(0.0, sand - at(y));
      m0 += dip;
      m1 += dip * y;
      m2 += dip * y * y;
    }
    return m2 / m0 - (m1 / m0) * (m1 / m0);
  };
  const double shift = sharp.camera().intrinsics().fx * 0.4 / 2.0;
  const double expected = shift * std::sqrt((25.0 - 1.0) / (12.0 * 25.0));
  const double measured = std::sqrt(dip_variance(f.bands.radiance) - dip_variance(still.bands.radiance));
  EXPECT_NEAR(measured / expected, 1.0, 0.25) << "smear " << measured << " px, expected " << expected;
}

// The sensor noise on flat frames: shot noise is Poisson (variance = mean
// electrons) plus Gaussian read noise, for dim pixels (the Poisson draw) and
// bright ones (its normal limit), and no draw leaves [0, 1].
TEST(SensorNoise, MeanAndVarianceAreShotPlusReadNoise) {
  const double well = 10000.0, read = 4.0;
  for (double electrons : {0.5, 3.0, 25.0, 400.0, 5000.0}) {
    render::DevelopedFrame f;
    f.width = 1000;
    f.height = 600;
    f.channels = 3;
    f.linear.assign(std::size_t(f.width) * f.height * f.channels, static_cast<float>(electrons / well));
    render::add_sensor_noise(f, well, read, 12345, 2);
    double sum = 0.0, sum2 = 0.0;
    for (float v : f.linear) {
      ASSERT_FALSE(std::isnan(v)) << "electrons=" << electrons;
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
      const double e = double(v) * well;
      sum += e;
      sum2 += e * e;
    }
    const double n = double(f.linear.size()), mean = sum / n, var = sum2 / n - mean * mean;
    // Clipping at 0 biases the dimmest cases up, so compare where it is rare.
    if (electrons >= 25.0) {
      const double expected = electrons + read * read;
      EXPECT_NEAR(mean, electrons, 5.0 * std::sqrt(expected / n)) << "electrons=" << electrons;
      EXPECT_NEAR(var / expected, 1.0, 0.02) << "electrons=" << electrons;
    } else {
      EXPECT_GT(mean, electrons) << "electrons=" << electrons << ": clipping at 0 can only raise the mean";
      EXPECT_LT(mean, electrons + read) << "electrons=" << electrons;
    }
  }
}
