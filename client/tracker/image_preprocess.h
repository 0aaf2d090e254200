#pragma once
// Frame -> the working images of the tracker: one channel, undistorted and
// lightly blurred; for the edges also stretched and equalised by
// contrast-limited adaptive histogram equalisation (CLAHE: dim, low-contrast,
// vignetted underwater frames). Band contrasts are measured on the linear
// level, relative to the local brightness (Weber contrast), so lamp falloff
// and vignetting cancel, and compared with the seabed's own texture.

#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "murk/client/tracker/camera_intrinsics.h"
#include "murk/client/tracker/tracker_params.h"

namespace murk::tracker {

// One channel of an 8- or 16-bit gray, BGR or BGRA frame (as cv::imread gives
// it), as float in [0, 1]. luma: Rec. 601 weights.
cv::Mat select_channel(const cv::Mat& image, Channel channel);

struct WorkingImage {
  cv::Mat gray;         // CV_8U: stretched, equalised (CLAHE) and blurred; edges are found in it
  cv::Mat level;        // CV_32F: the blurred channel, linear; bands are measured in it
  cv::Mat valid;        // CV_8U, 255 where the undistorted frame has data
  // How much the seabed itself varies, by scale: the 10-90 % spread of
  // level / local mean - 1 (the median over tiles of the frame), the local
  // mean a Gaussian blur of each scale (pixels, doubling). Small scales
  // leave out the lamps' falloff, large ones take in ripples of any length.
  // A spread, not a standard deviation: ripple shading is far from Gaussian.
  std::vector<std::pair<double, double>> textures;
  // The texture at `scale` pixels, interpolated in log scale, clamped to the ends.
  double texture(double scale) const;
};

class Preprocessor {
 public:
  explicit Preprocessor(const PreprocessParams& p) : p_(p) {}
  WorkingImage run(const cv::Mat& image, const CameraIntrinsics& k);

 private:
  PreprocessParams p_;
  Undistorter undistorter_;
};

}  // namespace murk::tracker
