#include "murk/core/render/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace murk::render {

namespace {

// The seabed beside a cable: pixels within this many pixels (Chebyshev) of
// its label, a fortieth of the width (8 px at 320) and at least 3.
int ring_width(int width) { return std::max(3, width / 40); }

// For every pixel, whether it lies within r pixels (Chebyshev) of a pixel
// with this label: a row pass then a column pass of the distance.
std::vector<std::uint8_t> near_label(const std::vector<std::uint8_t>& labels, int w, int h, std::uint8_t label, int r) {
  const int far = r + 1;
  std::vector<int> row(std::size_t(w) * h, far);
  for (int y = 0; y < h; ++y) {
    int* d = row.data() + std::size_t(y) * w;
    const std::uint8_t* l = labels.data() + std::size_t(y) * w;
    int last = -far - 1;
    for (int x = 0; x < w; ++x) {
      if (l[x] == label) last = x;
      d[x] = std::min(far, x - last);
    }
    last = w + far + 1;
    for (int x = w - 1; x >= 0; --x) {
      if (l[x] == label) last = x;
      d[x] = std::min(d[x], std::min(far, last - x));
    }
  }
  std::vector<std::uint8_t> out(std::size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool hit = false;
      for (int dy = -r; dy <= r && !hit; ++dy) {
        const int yy = y + dy;
        if (yy >= 0 && yy < h) hit = row[std::size_t(yy) * w + x] <= r;
      }
      out[std::size_t(y) * w + x] = hit;
    }
  return out;
}

std::optional<CableContrast> contrast_of(const GroundTruth& t, std::uint8_t label, const TruthInputs& in) {
  const DevelopedFrame& f = *in.clean;
  const int w = f.width, h = f.height, c = f.channels;
  auto grey = [&](std::size_t px) {
    double v = 0.0;
    for (int k = 0; k < c; ++k) v += double(f.linear[px * c + k]);
    return v / c;
  };
  CableContrast out;
  double cable = 0.0, seabed = 0.0;
  for (std::size_t px = 0; px < t.cable_mask.size(); ++px)
    if (t.cable_mask[px] == label) {
      cable += grey(px);
      ++out.cable_pixels;
    }
  if (out.cable_pixels == 0) return std::nullopt;
  const auto near = near_label(t.cable_mask, w, h, label, ring_width(w));
  for (std::size_t px = 0; px < near.size(); ++px)
    if (near[px] && in.bands->object[px] < 0 && std::isfinite(in.bands->depth[px])) {
      seabed += grey(px);
      ++out.seabed_pixels;
    }
  if (out.seabed_pixels == 0) return std::nullopt;
  out.cable_level = cable / out.cable_pixels;
  out.seabed_level = seabed / out.seabed_pixels;
  out.noise = sensor_noise(0.5 * (out.cable_level + out.seabed_level), in.full_well_e, in.read_noise_e, in.bits);
  out.contrast_to_noise = std::abs(out.seabed_level - out.cable_level) / out.noise;
  return out;
}

}  // namespace

double sensor_noise(double level, double full_well, double read_noise, int bits) {
  const double q = 1.0 / ((std::ldexp(1.0, bits) - 1.0) * std::sqrt(12.0));
  double var = q * q;
  if (full_well > 0.0) var += (std::clamp(level, 0.0, 1.0) * full_well + read_noise * read_noise) / (full_well * full_well);
  return std::sqrt(var);
}

void make_cable_truth(const scene::SceneDesc& s, int followed_object, const TruthInputs& in, GroundTruth& t) {
  const BandFrame& b = *in.bands;
  const int w = b.width, h = b.height;
  const std::vector<std::size_t> cables = scene::cable_objects(s);
  std::vector<std::uint8_t> label_of(s.objects.size(), 0);
  for (std::size_t k = 0; k < cables.size(); ++k) label_of[cables[k]] = static_cast<std::uint8_t>(k + 1);
  t.cable_mask.assign(std::size_t(w) * h, 0);
  for (std::size_t px = 0; px < t.cable_mask.size(); ++px)
    if (b.object[px] >= 0) t.cable_mask[px] = label_of[std::size_t(b.object[px])];
  t.followed_label = followed_object >= 0 ? label_of[std::size_t(followed_object)] : 0;

  const Eigen::Matrix3d camera_from_world = in.world_from_camera.transpose();
  const double seabed_z = s.domain.min.z();
  for (std::size_t k = 0; k < cables.size(); ++k) {
    const auto& cable = std::get<scene::CableDesc>(s.objects[cables[k]].shape);
    CableTruth ct;
    ct.id = cable.id;
    ct.label = int(k + 1);
    const auto label = static_cast<std::uint8_t>(k + 1);
    const bool followed = ct.label == t.followed_label;
    // The centreline, densely: its points in order, each classed by how it
    // lies and kept where it lands in the image; seen where the pixel it
    // lands on (or one beside it, for a grazing ray) sees the cable.
    const scene::CableRoute route = scene::cable_route(cable, 64);
    std::vector<Eigen::Vector2d> seen_run;  // version 1's centreline
    auto close_seen = [&] {
      if (seen_run.size() >= 2) t.centreline.push_back(seen_run);
      seen_run.clear();
    };
    CableRun run;
    double last_s = 0.0;
    auto close_run = [&] {
      if (run.points.size() >= 2) ct.runs.push_back(run);
      run.points.clear();
    };
    for (std::size_t i = 0; i < route.points.size(); ++i) {
      const Eigen::Vector3d p = route.sunk(i);
      // Where the line is drawn: the cable's centre, or where it lies under
      // the sand the seabed above it (where a survey marks a buried line).
      const Eigen::Vector3d drawn(p.x(), p.y(), std::max(p.z(), seabed_z));
      const auto px = in.camera->project(camera_from_world * (drawn - in.camera_position));
      const bool inside = px && px->x() >= 0 && px->y() >= 0 && px->x() < w && px->y() < h;
      bool seen = false;
      if (inside)
        for (int dy = -1; dy <= 1 && !seen; ++dy)
          for (int dx = -1; dx <= 1 && !seen; ++dx) {
            const int xx = int(px->x()) + dx, yy = int(px->y()) + dy;
            if (xx >= 0 && yy >= 0 && xx < w && yy < h) seen = t.cable_mask[std::size_t(yy) * w + xx] == label;
          }
      if (followed) {
        if (seen) seen_run.push_back(*px);
        else close_seen();
      }
      if (!inside) {
        close_run();
        last_s = route.s_m[i];
        continue;
      }
      const scene::CableCover cover = scene::cover_of(scene::exposed_fraction(p.z(), cable.radius_m, seabed_z));
      if (!run.points.empty() && (run.cover != cover || run.seen != seen)) {
        // The next run starts where this one ends, so the runs join up.
        const Eigen::Vector2d join = run.points.back();
        close_run();
        run.points.push_back(join);
        run.s_begin_m = last_s;
      }
      if (run.points.empty()) run.s_begin_m = route.s_m[i];
      run.cover = cover;
      run.seen = seen;
      run.points.push_back(*px);
      run.s_end_m = last_s = route.s_m[i];
    }
    close_run();
    if (followed) close_seen();
    ct.visible = std::any_of(ct.runs.begin(), ct.runs.end(), [](const CableRun& r) { return r.seen; });
    if (in.clean) ct.contrast = contrast_of(t, label, in);
    t.cables.push_back(std::move(ct));
  }
  t.cable_visible = !t.centreline.empty();
}

}  // namespace murk::render
