#include "murk/client/evaluation/frame_annotation.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace murk::evaluation {

namespace {

void draw_polyline(cv::Mat& img, const std::vector<cv::Point2d>& line, double scale, const cv::Scalar& colour,
                   bool dashed) {
  // murk coordinates put pixel centres at i + 0.5, OpenCV's drawing at i.
  constexpr int shift = 4;  // sub-pixel drawing
  std::vector<cv::Point> pts;
  for (const auto& p : line)
    pts.emplace_back(int(std::lround((p.x * scale - 0.5) * (1 << shift))),
                     int(std::lround((p.y * scale - 0.5) * (1 << shift))));
  const int thickness = std::max(1, int(std::lround(scale)));
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    if (!dashed || i % 2 == 0) cv::line(img, pts[i], pts[i + 1], colour, thickness, cv::LINE_AA, shift);
}

}  // namespace

cv::Mat annotate_frame(const cv::Mat& image, const FrameTruth& truth, const std::vector<cv::Point2d>& detection,
                       const FrameResult& r) {
  cv::Mat bgr8;
  image.convertTo(bgr8, CV_8U, image.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  if (bgr8.channels() == 1) cv::cvtColor(bgr8, bgr8, cv::COLOR_GRAY2BGR);
  else if (bgr8.channels() == 4) cv::cvtColor(bgr8, bgr8, cv::COLOR_BGRA2BGR);
  const int scale = std::max(1, (480 + bgr8.cols - 1) / bgr8.cols);
  cv::Mat out;
  cv::resize(bgr8, out, {}, scale, scale, cv::INTER_NEAREST);
  for (const auto& run : truth.centreline) draw_polyline(out, run, scale, {0, 220, 0}, false);
  if (r.has_centreline()) draw_polyline(out, detection, scale, {0, 0, 255}, r.held);
  char caption[160];
  const char* verdict = r.match.truth == TruthKind::absent
                            ? (r.detected ? "FALSE ALARM" : "no cable")
                            : r.match.truth == TruthKind::marginal ? "marginal"
                            : !r.has_centreline()                  ? "MISSED"
                            : r.match.correct                      ? "correct"
                                                                   : "WRONG";
  if (r.has_centreline() && r.match.overlaps)
    std::snprintf(caption, sizeof caption, "frame %d  t=%.2fs  %s%s  offset %.1f px  angle %.1f deg  overlap %.0f%%",
                  r.index, r.t, verdict, r.held ? " (held)" : "", r.match.offset_px, r.match.angle_deg,
                  100 * r.match.overlap);
  else
    std::snprintf(caption, sizeof caption, "frame %d  t=%.2fs  %s%s", r.index, r.t, verdict, r.held ? " (held)" : "");
  const double font = 0.45;
  cv::rectangle(out, {0, 0}, {out.cols, 20}, {0, 0, 0}, cv::FILLED);
  cv::putText(out, caption, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, font, {255, 255, 255}, 1, cv::LINE_AA);
  return out;
}

}  // namespace murk::evaluation
