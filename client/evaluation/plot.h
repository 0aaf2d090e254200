#pragma once
// Bar charts drawn with OpenCV for the report: one bar per group, values in
// [0, 1] (rates), each bar labelled with its value and group size.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace murk::evaluation {

struct Bar {
  std::string label;
  double value = 0.0;  // in [0, 1]
  std::string note;    // printed under the label, e.g. "3 seq."
};

cv::Mat bar_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
                  const std::vector<Bar>& bars);

}  // namespace murk::evaluation
