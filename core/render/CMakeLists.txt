add_library(murk_render
  camera.cpp
  trajectory.cpp
  renderer.cpp
  frame_pipeline.cpp
  frame_maker.cpp
  ground_truth.cpp
  truth_file.cpp
  peak_blur.cpp
  lamp_points.cpp)
add_library(murk::render ALIAS murk_render)
target_include_directories(murk_render PUBLIC ${MURK_INCLUDE_ROOT})
target_link_libraries(murk_render PUBLIC murk::base murk::lightfield murk::solver murk::scene murk::spectral Eigen3::Eigen PRIVATE murk::warnings)
