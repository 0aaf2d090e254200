#include "murk/client/tracker/image_preprocess.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace murk::tracker {

cv::Mat select_channel(const cv::Mat& image, Channel channel) {
  if (image.empty()) throw std::invalid_argument("empty frame");
  if (image.depth() != CV_8U && image.depth() != CV_16U) throw std::invalid_argument("frames must be 8 or 16-bit");
  const double scale = image.depth() == CV_8U ? 1.0 / 255.0 : 1.0 / 65535.0;
  cv::Mat one;
  if (image.channels() == 1) {
    one = image;
  } else if (image.channels() == 3 || image.channels() == 4) {
    if (channel == Channel::luma) {
      cv::Mat bgr;
      if (image.channels() == 4) cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
      else bgr = image;
      cv::Mat f;
      bgr.convertTo(f, CV_32F, scale);
      cv::Mat out;
      cv::transform(f, out, cv::Matx13f(0.114f, 0.587f, 0.299f));  // B, G, R weights (Rec. 601)
      return out;
    }
    const int index = channel == Channel::blue ? 0 : channel == Channel::green ? 1 : 2;  // OpenCV stores BGR
    cv::extractChannel(image, one, index);
  } else {
    throw std::invalid_argument("frames must have 1, 3 or 4 channels");
  }
  cv::Mat out;
  one.convertTo(out, CV_32F, scale);
  return out;
}

namespace {

// Values of `img` (CV_32F or CV_8U) under the mask.
std::vector<float> masked_values(const cv::Mat& img, const cv::Mat& mask) {
  std::vector<float> v;
  v.reserve(img.total());
  for (int y = 0; y < img.rows; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < img.cols; ++x) {
      if (!m[x]) continue;
      v.push_back(img.depth() == CV_32F ? img.ptr<float>(y)[x] : float(img.ptr<std::uint8_t>(y)[x]));
    }
  }
  return v;
}

float quantile(std::vector<float>& v, double q) {
  const auto k = static_cast<std::size_t>(q * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

double WorkingImage::texture(double scale) const {
  if (textures.empty()) return 1.0;
  if (scale <= textures.front().first) return textures.front().second;
  for (std::size_t i = 1; i < textures.size(); ++i) {
    if (scale > textures[i].first) continue;
    const auto [s0, t0] = textures[i - 1];
    const auto [s1, t1] = textures[i];
    const double f = std::log(scale / s0) / std::log(s1 / s0);
    return t0 * std::pow(t1 / t0, f);
  }
  return textures.back().second;
}

WorkingImage Preprocessor::run(const cv::Mat& image, const CameraIntrinsics& k) {
  WorkingImage w;
  const cv::Mat channel = undistorter_.apply(select_channel(image, p_.channel), k);
  w.valid = undistorter_.valid_mask();
  const double sigma_px = p_.blur_sigma * k.width;
  if (sigma_px > 0.3) cv::GaussianBlur(channel, w.level, {0, 0}, sigma_px);
  else w.level = channel;
  // Stretch the 0.5-99.5 % range to 8 bits: dim frames use a sliver of the range.
  std::vector<float> values = masked_values(w.level, w.valid);
  if (values.size() < 16) throw std::invalid_argument("frame too small for the tracker");
  const double lo = quantile(values, 0.005), hi = quantile(values, 0.995);
  const double gain = hi > lo ? 255.0 / (hi - lo) : 1.0;
  w.level.convertTo(w.gray, CV_8U, gain, -lo * gain);
  if (p_.clahe_clip > 0) {
    const int tiles_y = std::max(1, int(std::lround(p_.clahe_tiles * double(k.height) / k.width)));
    cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE(p_.clahe_clip, {p_.clahe_tiles, tiles_y});
    clahe->apply(w.gray, w.gray);
  }
  // The seabed's relative texture around its local mean brightness, at
  // scales from 2 px to a quarter of the width: the median over 4 x 3 tiles
  // of each tile's 10-90 % spread, so that a few tiles of uneven light
  // (the edge of a lamp's cone, a hot spot) do not count as texture.
  constexpr int tiles_x = 4, tiles_y = 3;
  for (double scale = 2.0; scale <= std::max(2.0, 0.25 * k.width); scale *= 2.0) {
    cv::Mat local, relative;
    cv::GaussianBlur(w.level, local, {0, 0}, scale);
    cv::divide(w.level, cv::max(local, 1e-6), relative);
    std::vector<float> per_tile;
    for (int ty = 0; ty < tiles_y; ++ty)
      for (int tx = 0; tx < tiles_x; ++tx) {
        const cv::Rect tile(tx * k.width / tiles_x, ty * k.height / tiles_y, k.width / tiles_x, k.height / tiles_y);
        std::vector<float> r = masked_values(relative(tile), w.valid(tile));
        if (r.size() < std::size_t(tile.area()) / 4) continue;  // mostly outside the undistorted frame
        const double q10 = quantile(r, 0.1), q90 = quantile(r, 0.9);
        per_tile.push_back(float(q90 - q10));
      }
    if (per_tile.empty()) continue;
    w.textures.emplace_back(scale, std::max(1e-4, double(quantile(per_tile, 0.5))));
  }
  return w;
}

}  // namespace murk::tracker
