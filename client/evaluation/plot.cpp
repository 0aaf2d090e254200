#include "murk/client/evaluation/plot.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace murk::evaluation {

namespace {

void centred_text(cv::Mat& img, const std::string& s, cv::Point centre, double scale, const cv::Scalar& colour) {
  int base = 0;
  const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  cv::putText(img, s, {centre.x - size.width / 2, centre.y + size.height / 2}, cv::FONT_HERSHEY_SIMPLEX, scale, colour,
              1, cv::LINE_AA);
}

}  // namespace

cv::Mat bar_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
                  const std::vector<Bar>& bars) {
  const int n = std::max<int>(1, int(bars.size()));
  const int left = 70, right = 20, top = 50, bottom = 80;
  const int slot = std::clamp(560 / n, 60, 140);
  const int plot_w = slot * n, plot_h = 300;
  cv::Mat img(top + plot_h + bottom, left + plot_w + right, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar ink(40, 40, 40), grid(220, 220, 220), fill(170, 110, 40);
  centred_text(img, title, {img.cols / 2, 20}, 0.6, ink);
  // Axes and grid every 0.2.
  for (int k = 0; k <= 5; ++k) {
    const int y = top + plot_h - plot_h * k / 5;
    cv::line(img, {left, y}, {left + plot_w, y}, k == 0 ? ink : grid, 1);
    char tick[8];
    std::snprintf(tick, sizeof tick, "%.1f", k / 5.0);
    cv::putText(img, tick, {left - 34, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  }
  cv::line(img, {left, top}, {left, top + plot_h}, ink, 1);
  // The y label, written sideways.
  int base = 0;
  const cv::Size ys = cv::getTextSize(y_label, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &base);
  cv::Mat label(ys.height + base + 4, ys.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, y_label, {2, ys.height + 1}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int ly = std::max(0, top + plot_h / 2 - label.rows / 2);
  if (ly + label.rows <= img.rows && label.cols + 4 <= left) label.copyTo(img(cv::Rect(4, ly, label.cols, label.rows)));
  for (int i = 0; i < int(bars.size()); ++i) {
    const Bar& b = bars[std::size_t(i)];
    const double v = std::clamp(b.value, 0.0, 1.0);
    const int x0 = left + slot * i + slot / 6, x1 = left + slot * (i + 1) - slot / 6;
    const int y = top + plot_h - int(std::lround(plot_h * v));
    cv::rectangle(img, {x0, y}, {x1, top + plot_h}, fill, cv::FILLED);
    char value[16];
    std::snprintf(value, sizeof value, "%.2f", b.value);
    centred_text(img, value, {(x0 + x1) / 2, y - 10}, 0.45, ink);
    centred_text(img, b.label, {(x0 + x1) / 2, top + plot_h + 16}, 0.45, ink);
    if (!b.note.empty()) centred_text(img, b.note, {(x0 + x1) / 2, top + plot_h + 34}, 0.4, {120, 120, 120});
  }
  centred_text(img, x_label, {left + plot_w / 2, top + plot_h + 62}, 0.5, ink);
  return img;
}

}  // namespace murk::evaluation
