add_library(murk_scene
  scene_desc.cpp
  scene_loader.cpp
  water_loader.cpp
  object_loader.cpp
  light_loader.cpp
  solver_loader.cpp
  geometry.cpp
  cable_route.cpp
  cable_loader.cpp
  boundaries.cpp
  render_loader.cpp
  map_reader.cpp
  scene_archive.cpp
  quality.cpp
  node.cpp
  yaml_document.cpp)
add_library(murk::scene ALIAS murk_scene)
target_include_directories(murk_scene PUBLIC ${MURK_INCLUDE_ROOT})
target_link_libraries(murk_scene PUBLIC murk::spectral murk::optics Eigen3::Eigen PRIVATE murk::warnings yaml-cpp)

# The scene-file fuzz target (clang only; scripts/test.sh builds it with the
# request fuzzer in its own tree and runs it for a bounded number of inputs).
if(MURK_FUZZ)
  add_executable(scene_fuzzer fuzz/scene_fuzzer.cpp)
  target_link_libraries(scene_fuzzer PRIVATE murk::scene murk::warnings)
  target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
