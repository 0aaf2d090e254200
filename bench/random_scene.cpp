#include "murk/bench/random_scene.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "murk/core/scene/random.h"

namespace murk::bench {

namespace {

struct Draw {
  scene::SplitMix64 rng;
  double uniform(double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool chance(double p) { return rng.uniform() < p; }
};

// The ranges of issue 16's campaign. Lights: half the scenes are lit by lamps
// in the water, half by sun and sky (half of those through a flat surface).
// Sides: open or periodic for lamps, periodic for daylight.
struct Drawn {
  double sigma_a, albedo, g_hg, x, y, depth, altitude, lamp_height, sun_zenith, seabed_albedo;
  int phase;  // 0 HG, 1 Petzold, 2 Fournier-Forand
  bool periodic, daylight, surface, spot;
  double lamp_dx, lamp_dy, outer_deg;
};

Drawn draw(Draw& d) {
  Drawn s{};
  s.sigma_a = d.log_uniform(0.01, 3.0);
  s.albedo = d.uniform(0.05, 0.99);
  s.phase = d.chance(0.5) ? 0 : (d.chance(0.5) ? 1 : 2);
  s.g_hg = d.uniform(0.0, 0.95);
  s.x = d.log_uniform(2.0, 30.0);
  s.y = d.log_uniform(2.0, 30.0);
  s.altitude = d.uniform(0.5, 8.0);
  s.daylight = d.chance(0.5);
  s.surface = d.chance(0.5);
  s.lamp_height = d.uniform(0.5, 10.0);
  s.depth = std::max({d.log_uniform(2.0, 30.0), s.altitude + 0.3, s.daylight ? 0.0 : s.lamp_height + 0.3});
  // Daylight comes through the top of a laterally infinite sea: with open
  // sides a box of water in the void would lose the light that reaches its
  // floor through its sides, which no user's daylight scene means.
  s.periodic = d.chance(0.5) || s.daylight;
  s.spot = d.chance(0.5);
  s.lamp_dx = d.uniform(-0.4, 0.4) * std::min(s.x, 4.0);
  s.lamp_dy = d.uniform(-0.4, 0.4) * std::min(s.y, 4.0);
  s.outer_deg = d.uniform(25.0, 70.0);
  s.sun_zenith = d.uniform(0.0, 60.0);
  s.seabed_albedo = d.uniform(0.05, 0.5);
  return s;
}

// Rough attenuation of diffuse light, a + b (1 - g): enough to tell a scene
// whose camera sees something from one it cannot.
double diffuse_attenuation(const Drawn& s) {
  const double b = s.sigma_a * s.albedo / (1.0 - s.albedo);
  const double g = s.phase == 0 ? s.g_hg : 0.92;
  return s.sigma_a + b * (1.0 - g);
}

bool visible(const Drawn& s) {
  const double b = s.sigma_a * s.albedo / (1.0 - s.albedo);
  const double c = s.sigma_a + b;
  const double kd = diffuse_attenuation(s);
  // The seabed under the camera is seen (beam attenuation over the altitude),
  // and some light reaches it (diffuse attenuation over the light's path).
  const double path = s.daylight ? s.depth : s.lamp_height + s.altitude;
  return c * s.altitude < 6.0 && kd * path < 10.0;
}

std::string scene_text(const Drawn& s, std::uint64_t seed, const std::string& quality) {
  const double b = s.sigma_a * s.albedo / (1.0 - s.albedo);
  std::ostringstream y;
  y.precision(6);
  y << "name: random_" << seed << "\nspectrum: {bands: [450, 500, 550]}\n";
  y << "domain: {size: [" << s.x << ", " << s.y << ", " << s.depth << "], lateral: "
    << (s.periodic ? "periodic" : "open") << ", top: " << (s.daylight && s.surface ? "water_surface" : "open")
    << ", bottom: seabed}\n";
  y << "water: {absorption: " << s.sigma_a << ", scattering: " << b << ", phase: ";
  if (s.phase == 0) y << "{type: henyey_greenstein, g: " << s.g_hg << "}";
  else y << (s.phase == 1 ? "petzold" : "fournier_forand");
  y << "}\nseabed: {albedo: " << s.seabed_albedo << "}\n";
  y << "objects:\n  - {type: cable, points: [[0, " << 0.5 * s.y << ", 0.05], [" << s.x << ", " << 0.5 * s.y
    << ", 0.05]], curve: polyline, radius: 0.05, albedo: 0.05}\n";
  y << "lights:\n";
  if (s.daylight) {
    y << "  - {type: sun, zenith_deg: " << s.sun_zenith << ", azimuth_deg: 30, irradiance: 1.5}\n";
    y << "  - {type: sky, model: cardioid, radiance: 0.05}\n";
  } else {
    const double lx = 0.5 * s.x + s.lamp_dx, ly = 0.5 * s.y + s.lamp_dy;
    y << "  - {type: " << (s.spot ? "spot" : "point") << ", position: [" << lx << ", " << ly << ", "
      << s.lamp_height << "], power_w: 100";
    if (s.spot) y << ", direction: [0, 0, -1], inner_deg: " << 0.6 * s.outer_deg << ", outer_deg: " << s.outer_deg;
    y << "}\n";
  }
  y << "solver: {quality: " << quality << "}\n";
  return y.str();
}

}  // namespace

RandomScene random_scene(std::uint64_t seed, const std::string& quality) {
  Draw d{scene::SplitMix64(0x6d75726b00000000ULL ^ seed)};
  Drawn s = draw(d);
  while (!visible(s)) s = draw(d);
  RandomScene r;
  r.seed = seed;
  r.yaml = scene_text(s, seed, quality);
  const char* phase = s.phase == 0 ? "hg" : (s.phase == 1 ? "petzold" : "ff");
  const char* sides = s.periodic ? "periodic" : "open";
  const char* lights =
      s.daylight ? (s.surface ? "sun+sky, surface" : "sun+sky, open top") : (s.spot ? "spot" : "point");
  // The camera over the cable, looking straight down, 320 x 240 at 70 degrees.
  r.view.camera = render::Camera(render::Intrinsics::from_fov(320, 240, 70.0), true);
  r.view.pose.position = Eigen::Vector3d(0.5 * s.x + 0.3, 0.5 * s.y, s.altitude);
  r.probe_point = Eigen::Vector3d(0.5 * s.x + 0.3, 0.5 * s.y + 0.3, 0.5 * s.altitude);
  std::ostringstream sum;
  sum.precision(3);
  sum << "a " << s.sigma_a << " albedo " << s.albedo << " " << phase;
  if (s.phase == 0) sum << " g " << s.g_hg;
  sum << ", " << s.x << " x " << s.y << " x " << s.depth << " m " << sides << ", " << lights << ", altitude "
      << s.altitude;
  if (!s.daylight) sum << ", lamp at " << s.lamp_height << " m";
  r.summary = sum.str();
  return r;
}

}  // namespace murk::bench
