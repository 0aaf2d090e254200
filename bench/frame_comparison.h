#pragma once
// A DOM frame and seabed against the Monte Carlo reference of the same view:
// the reference (traced once, cached), the DOM's frame drawn as murk render
// draws it, and the errors, corrected for the reference's own noise. Shared by
// bench/tradeoff (the example scenes) and bench/accuracy (random scenes).

#include <array>
#include <string>
#include <vector>

#include "murk/core/render/camera.h"
#include "murk/core/render/peak_blur.h"
#include "murk/core/render/renderer.h"
#include "murk/core/reference/reference_frame.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/solver/solver.h"

namespace murk::bench {

// What the reference holds: a strip of frame pixels (the lattice first, then
// the cable's), and irradiances at points.
struct Reference {
  reference::ReferenceFrame frame;
  double frame_budget_s = 0.0;  // the time the frame's paths were chosen for (not cached)
  int lattice_pixels = 0;
  std::vector<Eigen::Vector3d> seabed_points;
  std::vector<double> seabed_e, seabed_se;  // E_d and its standard error per point and band
  // Mid-water probes (optional): E_d and E_u per point and band, with errors.
  std::vector<Eigen::Vector3d> probe_points;
  std::vector<double> probe_e, probe_se;  // per point: E_d bands, then E_u bands
  double probe_seconds = 0.0;
};

bool load_cache(const std::string& path, Reference& r);
void save_cache(const std::string& path, const Reference& r);
// The seabed's and probes' values alone (the points are the caller's).
bool load_points_cache(const std::string& path, Reference& r);
void save_points_cache(const std::string& path, const Reference& r);

// The view: where the camera is, what it is, and the pixels the reference traces.
struct View {
  render::Pose pose;
  render::Camera camera;
  render::CameraMount mount;
};

// The lattice (every `step`-th pixel, centred), then every 8th pixel whose
// central ray ends on object `cable` (none when cable < 0).
std::vector<std::array<int, 2>> reference_pixels(const View& view, const scene::ObjectSet& objects, int cable,
                                                 int step, int& lattice_pixels);

// A point 2 cm above the seabed near (x, y), moved in y until nothing lies
// within 15 cm of it: irradiance on the seabed, not inside or beside an object.
Eigen::Vector3d clear_seabed_point(const scene::ObjectSet& objects, double x, double y, double z0);

// The reference frame with the power of two paths per pixel that fills
// `budget_seconds` (two pilot passes time a path).
reference::ReferenceFrame budgeted_reference_frame(const scene::SceneDesc& scene, const View& view,
                                                   reference::FrameOptions options, double budget_seconds);

// The options murk render draws a frame of this quality with: its lattice, its
// surface step and, if it blurs, `blur` (made once per volume).
render::RenderOptions murk_render_options(scene::Quality quality, const render::PeakBlur& blur);

// A band quantity moved onto other bands: per nm at the centres, linear in
// wavelength, times the new widths.
std::vector<double> rebin(const spectral::Wavelengths& from, const std::vector<double>& v,
                          const spectral::Wavelengths& to);

struct Errors {
  double frame = 0.0, frame_raw = 0.0, frame_bias = 0.0, seabed = 0.0, seabed_raw = 0.0, contrast = 0.0,
         contrast_ref = 0.0, contrast_se = 0.0;
  double probe = 0.0, probe_raw = 0.0;  // mid-water E_d and E_u, when the reference has probes
  // The points' references' own relative standard errors (RMS over their values).
  double seabed_se = 0.0, probe_se = 0.0;
};

// The DOM's values at the reference's points, per point and band (probes: E_d
// bands, then E_u bands).
struct DomValues {
  render::BandFrame frame;
  std::vector<double> seabed, probe;
};

Errors compare(const Reference& ref, const spectral::Wavelengths& ref_wl, const DomValues& dom,
               const spectral::Wavelengths& dom_wl, int cable);

// Relative RMS error over values, less the reference's own variance (the
// reference is unbiased and independent of the DOM, so E[(DOM - ref)^2] =
// (DOM - exact)^2 + se^2).
struct ErrorSum {
  double d2 = 0, s2 = 0, r2 = 0;
  void add(double dom, double ref, double se) {
    d2 += (dom - ref) * (dom - ref);
    s2 += se * se;
    r2 += ref * ref;
  }
  double corrected() const;
  double raw() const;
  double relative_stderr() const;
};

}  // namespace murk::bench
