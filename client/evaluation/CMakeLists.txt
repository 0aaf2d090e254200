add_library(murk_evaluation
  frame_truth.cpp
  frame_match.cpp
  sequence_metrics.cpp
  frame_annotation.cpp
  sequence_evaluator.cpp
  offline_sequence.cpp
  plot.cpp
  report_writer.cpp
  contrast_curve.cpp
  campaign.cpp)
add_library(murk::evaluation ALIAS murk_evaluation)
target_include_directories(murk_evaluation PUBLIC ${MURK_INCLUDE_ROOT} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(murk_evaluation
  PUBLIC murk::tracker opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json murk::scene murk::warnings)
