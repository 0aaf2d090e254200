#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include "murk/cli/args.h"
#include "murk/cli/commands.h"
#include "murk/core/image/image_io.h"
#include "murk/core/reference/path_tracer.h"
#include "murk/core/reference/reference_frame.h"
#include "murk/core/render/frame_maker.h"
#include "murk/core/scene/render_desc.h"
#include "murk/core/scene/scene_loader.h"

namespace murk::cli {

namespace {
void json_pair(std::ostream& os, const char* name, const reference::Estimate& e) {
  os << "\"" << name << "\": {\"mean\": [";
  for (std::size_t k = 0; k < e.mean.size(); ++k) os << (k ? ", " : "") << e.mean[k];
  os << "], \"stderr\": [";
  for (std::size_t k = 0; k < e.stderr_.size(); ++k) os << (k ? ", " : "") << e.stderr_[k];
  os << "]}";
}

// A camera frame of the reference: band radiances and their standard errors to an EXR.
int reference_frame_command(const scene::SceneDesc& scene, const std::string& camera_path,
                            int frame, const reference::FrameOptions& options,
                            const std::string& out) {
  scene::RenderDesc desc;
  try {
    desc = scene::load_render_file(camera_path);
  } catch (const scene::SceneError& e) {
    std::cerr << e.report();
    return 1;
  }
  std::vector<render::Pose> poses;
  try {
    poses = render::frame_poses(scene, desc.trajectory);
  } catch (const std::invalid_argument& e) {
    std::cerr << "murk reference: " << camera_path << ": " << e.what() << "\n";
    return 1;
  }
  if (frame < 0 || frame >= static_cast<int>(poses.size())) {
    std::cerr << "murk reference: --frame " << frame << " is not in 0.." << int(poses.size()) - 1
              << "\n";
    return 2;
  }
  const render::Camera camera = render::camera_of(desc.camera, scene.domain.water_index);
  reference::ReferenceFrame f;
  try {
    f = reference::reference_frame(scene, poses[std::size_t(frame)], camera,
                                   render::mount_of(desc.camera), options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "murk reference: frame " << frame << ": " << e.what() << "\n";
    return 1;
  }
  std::vector<std::string> names;
  for (int k = 0; k < f.bands; ++k)
    names.push_back(std::to_string(int(std::lround(scene.wavelengths[k]))) + "nm");
  for (int k = 0; k < f.bands; ++k) names.push_back(names[std::size_t(k)] + ".stderr");
  const std::size_t pixels = std::size_t(f.width) * f.height, nb = std::size_t(f.bands);
  std::vector<float> px(pixels * 2 * nb);
  for (std::size_t i = 0; i < pixels; ++i)
    for (std::size_t k = 0; k < nb; ++k) {
      px[i * 2 * nb + k] = f.radiance[i * nb + k];
      px[i * 2 * nb + nb + k] = f.stderr_[i * nb + k];
    }
  image::write_exr(out, f.width, f.height, names, px);
  std::printf(
      "frame %d, %dx%d, %d bands, %lld paths per pixel and band, relative standard error %.3g, "
      "%.1f s -> %s\n",
      frame, f.width, f.height, f.bands, f.paths_per_pixel, f.relative_stderr(), f.seconds,
      out.c_str());
  return 0;
}
}  // namespace

int reference_command(const Args& args) {
  std::string scene_path;
  std::vector<Eigen::Vector3d> points, dirs;
  reference::ReferenceOptions options;
  double target_stderr = 0.0;
  bool json = false;
  std::string camera_path, out;
  int frame = 0;
  reference::FrameOptions frame_options;
  std::vector<double> v;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--at" && has_value && parse_numbers(args[i + 1], v, 3)) {
      points.emplace_back(v[0], v[1], v[2]);
      ++i;
    } else if (a == "--dir" && has_value && parse_numbers(args[i + 1], v, 2)) {
      dirs.push_back(direction_from_degrees(v[0], v[1]));
      ++i;
    } else if (a == "--paths" && has_value) {
      options.paths = std::stoll(args[++i]);
    } else if (a == "--stderr" && has_value) {
      target_stderr = std::stod(args[++i]);
    } else if (a == "--seed" && has_value) {
      options.seed = std::stoull(args[++i]);
    } else if (a == "--camera" && has_value) {
      camera_path = args[++i];
    } else if (a == "--frame" && has_value) {
      frame = std::stoi(args[++i]);
    } else if (a == "--paths-per-pixel" && has_value) {
      frame_options.paths_per_pixel = std::stoi(args[++i]);
    } else if (a == "--threads" && has_value) {
      options.threads = frame_options.threads = std::stoi(args[++i]);
    } else if (a == "-o" && has_value) {
      out = args[++i];
    } else if (a == "--json") {
      json = true;
    } else if (scene_path.empty() && a.rfind("--", 0) != 0) {
      scene_path = a;
    } else {
      std::cerr << "murk reference: bad argument '" << a << "'\n";
      return 2;
    }
  }
  const bool probes = !points.empty(), frames = !camera_path.empty();
  if (scene_path.empty() || probes == frames || options.paths < 2 ||
      frame_options.paths_per_pixel < 1 || (frames && out.empty())) {
    std::cerr
        << "usage: murk reference SCENE --at x,y,z [--at ...] [--dir theta,phi ...]\n"
           "                      [--paths N | --stderr REL] [--seed S] [--threads T] [--json]\n"
           "       murk reference SCENE --camera RENDER.yaml [--frame I] [--paths-per-pixel N | "
           "--stderr REL]\n"
           "                      [--seed S] [--threads T] -o OUT.exr\n"
           "  --stderr REL: probes: double the paths until every band's E_0 has a relative "
           "standard error\n"
           "  below REL; frames: until the RMS standard error over pixels and bands is below REL "
           "times the\n"
           "  RMS radiance\n";
    return 2;
  }
  scene::SceneDesc scene;
  try {
    scene = scene::load_scene_file(scene_path);
  } catch (const scene::SceneError& e) {
    std::cerr << e.report();
    return 1;
  }
  if (frames) {
    frame_options.seed = options.seed;
    frame_options.target_relative_stderr = target_stderr;
    return reference_frame_command(scene, camera_path, frame, frame_options, out);
  }
  std::ostringstream os;
  if (json) os << "{\"scene\": \"" << scene_path << "\", \"probes\": [\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!scene.domain.contains(points[i])) {
      std::cerr << "murk reference: point " << points[i].transpose() << " is outside the domain\n";
      return 2;
    }
    reference::ReferenceOptions o = options;
    reference::ReferenceProbe r;
    for (;;) {
      r = reference::reference_probe(scene, points[i], dirs, o);
      double worst = 0.0;
      for (std::size_t k = 0; k < r.e_scalar.mean.size(); ++k)
        if (r.e_scalar.mean[k] > 0)
          worst = std::max(worst, r.e_scalar.stderr_[k] / r.e_scalar.mean[k]);
      // A fixed budget, or doubling to a target; never adaptive inside one estimate.
      if (target_stderr <= 0.0 || worst <= target_stderr || o.paths > (1LL << 34)) break;
      o.paths *= 2;
    }
    if (json) {
      os << "  {\"at\": [" << r.point.x() << ", " << r.point.y() << ", " << r.point.z()
         << "], \"paths\": " << o.paths << ", ";
      json_pair(os, "e_down", r.e_down);
      os << ", ";
      json_pair(os, "e_up", r.e_up);
      os << ", ";
      json_pair(os, "e_scalar", r.e_scalar);
      os << ", \"radiance\": [";
      for (std::size_t d = 0; d < r.radiance.size(); ++d) {
        os << (d ? ", " : "") << "{";
        json_pair(os, "value", r.radiance[d]);
        os << "}";
      }
      os << "]}" << (i + 1 < points.size() ? "," : "") << "\n";
    } else {
      os << "at [" << r.point.transpose() << "], " << o.paths << " paths per band\n";
      for (std::size_t k = 0; k < r.e_scalar.mean.size(); ++k) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "  %6.1f nm  E_d %10.4g +- %-9.2g E_u %10.4g +- %-9.2g E_0 %10.4g +- %.2g\n",
                      scene.wavelengths[static_cast<int>(k)], r.e_down.mean[k], r.e_down.stderr_[k],
                      r.e_up.mean[k], r.e_up.stderr_[k], r.e_scalar.mean[k], r.e_scalar.stderr_[k]);
        os << buf;
      }
    }
  }
  if (json) os << "]}\n";
  std::cout << os.str();
  return 0;
}

}  // namespace murk::cli
