#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "murk/cli/commands.h"
#include "murk/core/image/image_io.h"
#include "murk/core/render/frame_maker.h"
#include "murk/core/render/truth_file.h"
#include "murk/core/solver/volume_file.h"
#include "murk/core/spectral/sensor.h"

namespace murk::cli {

int render_command(const Args& args) {
  std::string volume_path, trajectory_path, out_dir;
  bool exr = false, quiet = false;
  int threads = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--trajectory" && i + 1 < args.size()) trajectory_path = args[++i];
    else if (args[i] == "-o" && i + 1 < args.size()) out_dir = args[++i];
    else if (args[i] == "--exr") exr = true;
    else if (args[i] == "--quiet") quiet = true;
    else if (args[i] == "--threads" && i + 1 < args.size()) threads = std::stoi(args[++i]);
    else if (volume_path.empty()) volume_path = args[i];
    else {
      std::cerr << "murk render: unexpected argument '" << args[i] << "'\n";
      return 2;
    }
  }
  if (volume_path.empty() || trajectory_path.empty() || out_dir.empty()) {
    std::cerr << "usage: murk render VOLUME --trajectory RENDER.yaml -o DIR [--exr] [--threads N] [--quiet]\n";
    return 2;
  }
  const solver::SolvedVolume vol = solver::read_volume(volume_path);
  scene::RenderDesc desc;
  try {
    desc = scene::load_render_file(trajectory_path);
  } catch (const scene::SceneError& e) {
    std::cerr << e.report();
    return 1;
  }
  const render::FrameMaker maker(vol, desc, threads);
  std::filesystem::create_directories(out_dir);
  const int n = maker.frames();
  // The contact sheet: every frame at a quarter size, 6 to a row.
  const int tw = std::max(1, maker.camera().intrinsics().width / 4), th = std::max(1, maker.camera().intrinsics().height / 4);
  const int cols = std::min(6, std::max(1, n)), rows = (n + cols - 1) / cols;
  std::vector<std::uint8_t> sheet(std::size_t(tw) * cols * th * rows * 3, 0);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const render::Frame f = maker.render(i);
    char name[64];
    const int w = f.image.width, h = f.image.height, c = f.image.channels;
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    if (desc.camera.bits == 16) {
      image::write_png16(out_dir + "/" + name, w, h, c, render::encode_srgb16(f.image));
    } else {
      image::write_png8(out_dir + "/" + name, w, h, c, render::encode_srgb8(f.image));
    }
    if (exr) {
      std::vector<std::string> names;
      for (const auto& b : vol.bands) names.push_back(std::to_string(int(std::lround(b.medium.nm))) + "nm");
      std::snprintf(name, sizeof name, "bands_%05d.exr", i);
      image::write_exr(out_dir + "/" + name, w, h, names, f.bands.radiance);
    }
    std::snprintf(name, sizeof name, "depth_%05d.exr", i);
    image::write_exr(out_dir + "/" + name, w, h, {"Z"}, f.truth.depth);
    // mask: the followed cable, as version 1 had it; labels: every cable.
    std::vector<std::uint8_t> mask(f.truth.cable_mask.size());
    for (std::size_t k = 0; k < mask.size(); ++k)
      mask[k] = f.truth.followed_label > 0 && f.truth.cable_mask[k] == f.truth.followed_label ? 255 : 0;
    std::snprintf(name, sizeof name, "mask_%05d.png", i);
    image::write_png8(out_dir + "/" + name, w, h, 1, mask);
    std::snprintf(name, sizeof name, "labels_%05d.png", i);
    image::write_png8(out_dir + "/" + name, w, h, 1, f.truth.cable_mask);
    std::snprintf(name, sizeof name, "truth_%05d.json", i);
    std::ofstream(out_dir + "/" + name) << render::truth_json(f.truth);
    const auto enc = render::encode_srgb8(f.image);
    const int ox = (i % cols) * tw, oy = (i / cols) * th;
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x)
        for (int ch = 0; ch < 3; ++ch)
          sheet[(std::size_t(oy + y) * tw * cols + ox + x) * 3 + ch] =
              enc[(std::size_t(y * h / th) * w + x * w / tw) * c + (c == 1 ? 0 : ch)];
    if (!quiet) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\rframe %d/%d  %.2f frames/s ", i + 1, n, (i + 1) / s);
    }
  }
  if (!quiet) std::fprintf(stderr, "\n");
  image::write_png8(out_dir + "/contact_sheet.png", tw * cols, th * rows, 3, sheet);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << n << " frames -> " << out_dir << " (" << (s > 0 ? n / s : 0.0) << " frames/s)\n";
  return 0;
}

}  // namespace murk::cli
