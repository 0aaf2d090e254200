#pragma once
// The stages of render_bands (renderer.h, docs/renderer.md) over one frame
// (namespace detail; not for use outside core/render). A BandFramePipeline
// holds what the stages share: the frame, the camera's origin and rotation,
// the lattices and their buffers, and the workers' times. render_bands runs,
// in this order:
// - with the peak blur: place_lamps (the lamps in view, drawn as points);
// - with a surface step > 1: trace_surfaces (every pixel's ray to its
//   surface), light_lattice when interpolating whole (the in-scattered light
//   at the lattice nodes), light_surface_nodes (end radiance, and what they
//   receive in all, at the surface-lattice nodes), mark_smooth_cells (which
//   surface-lattice cells may be interpolated);
// - shade_pixels: every pixel's surface, lit and attenuated;
// - unless interpolating whole: light_lattice, then add_in_scattered (every
//   pixel's in-scattered light; with the peak blur, the lamps' veil's peak
//   share goes to the blur's buffer instead);
// - with the peak blur: blur_peak (the peak's share, blurred and added).

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/render/lamp_points.h"
#include "murk/core/render/peak_blur.h"
#include "murk/core/render/renderer.h"
#include "murk/core/render/trajectory.h"

namespace murk::render::detail {

// Lattice points along one axis: 0, s, 2s, ... and the last pixel.
struct LatticeAxis {
  int step = 1, n = 1, pixels = 1;
  LatticeAxis(int pixel_count, int s) : step(s), pixels(pixel_count) { n = (pixel_count - 1 + s - 1) / s + 1; }
  int pixel(int i) const { return std::min(i * step, pixels - 1); }
  // The lattice point at pixel p, or -1 where there is none.
  int point_at(int p) const { return p % step == 0 ? p / step : p == pixels - 1 ? n - 1 : -1; }
  // The cell holding pixel p and the weight of its upper end.
  void cell(int p, int& i, float& f) const {
    if (n < 2) {
      i = 0;
      f = 0.0f;
      return;
    }
    i = std::min(p / step, n - 2);
    const int p0 = pixel(i), p1 = pixel(i + 1);
    f = p1 > p0 ? float(p - p0) / float(p1 - p0) : 0.0f;
  }
};

// The lattice cell of every column (and its upper end's weight), once per frame.
struct ColumnCells {
  std::vector<int> i;
  std::vector<float> f;
  ColumnCells(const LatticeAxis& axis, int width) : i(std::size_t(width)), f(std::size_t(width)) {
    for (int x = 0; x < width; ++x) axis.cell(x, i[std::size_t(x)], f[std::size_t(x)]);
  }
};

class BandFramePipeline {
 public:
  // Keeps references to field and rays (which must outlive it); allocates the frame and the buffers.
  BandFramePipeline(const lightfield::LightField& field, const Pose& pose, const PixelRays& rays,
                    const CameraMount& mount, const RenderOptions& options);

  // Surfaces lit on a lattice of pixels and interpolated (surface step > 1).
  bool surface_lattice() const { return ss_ > 1; }
  // With a surface lattice and no peak blur: what the lattice pixels receive
  // in all is interpolated, in-scattered light included.
  bool interpolates_whole() const { return whole_; }
  bool blurs_peak() const { return blur_ != nullptr; }

  // The stages, in render_bands' order (the file's comment).
  void place_lamps();
  void trace_surfaces();
  void light_lattice();
  void light_surface_nodes();
  void mark_smooth_cells();
  void shade_pixels();
  void blur_peak();
  void add_in_scattered();
  void add_sharp_lamps();

  // Adds the workers' thread seconds to `times`.
  void add_times(RenderTimes& times) const;
  // The frame, once the stages have run (leaves this pipeline's empty).
  BandFrame take_frame() { return std::move(f_); }

 private:
  // Pixel px's ray, in the world.
  Eigen::Vector3d ray(std::size_t px) const {
    return (world_from_camera_ * rays_.direction[px].cast<double>()).normalized();
  }
  void in_scattered(std::size_t px, float* out, float* rate, float* peak, RenderTimes& t) const;
  void light_at(int x, int y, float* light, float* peak, RenderTimes& t) const;
  bool surface_from_corners(int x, std::size_t px, int j, float fy, float* out, float* end) const;

  const lightfield::LightField& field_;
  const PixelRays& rays_;
  const int w_, h_, nb_, st_;
  const std::size_t pixels_;
  BandFrame f_;
  const Eigen::Matrix3d world_from_vehicle_;
  const Eigen::Matrix3d world_from_camera_;
  const Eigen::Vector3d origin_;
  const int workers_;
  std::vector<RenderTimes> spent_;  // per worker

  // In-scattered light on a lattice of pixels, with its rate of change along
  // the ray (computed once every ray's length is known).
  std::vector<float> length_;
  const LatticeAxis ax_, ay_;
  const std::size_t nodes_;
  std::vector<float> node_light_, node_rate_, node_length_;
  std::vector<float> node_sum_;  // node_light_ summed over the bands (where the lattice is smooth)
  // With the peak blur: the share of node_light_ that is the lamps' veil
  // scattered in the peak on its way to the camera (LightField::add_lamp_veil).
  std::vector<float> node_peak_;
  const ColumnCells light_columns_;

  const PeakBlur* blur_;
  // What scattered in the peak, per pixel (st_ floats), with the peak blur.
  const std::unique_ptr<float[]> peak_;
  // With the peak blur: how far the blur's canvas reaches past the frame, and
  // the lamps in view within it (drawn as points, lamp_points.h).
  const int margin_;
  LampsInView lamps_;
  // The surface lattice (render_bands says how it is used).
  const int ss_;
  const bool whole_;
  const LatticeAxis sx_, sy_;
  // The first pass keeps every pixel's surface (as an id: the end, or the
  // object) and the lattice pixels' whole stops; a pixel that then lights
  // itself traces its ray again (few do: a stop per pixel is more memory
  // traffic than that costs).
  std::vector<int> surface_;
  std::vector<lightfield::RayStop> node_stop_;
  std::vector<float> node_end_;
  std::vector<float> node_total_;
  // Per cell of that lattice (indexed by its lower corner): whether its
  // pixels may take their corners' lighting, as far as that depends on the
  // cell alone: every pixel ends on the same surface (a silhouette in the cell
  // can cast a contact shadow into it), and the corners' lighting is within
  // 25 % (a shadow or cone edge crosses the cell otherwise).
  std::vector<std::uint8_t> cell_smooth_;
  const ColumnCells surface_columns_;
};

}  // namespace murk::render::detail
