add_library(murk_scene
  scene_desc.cpp
  scene_loader.cpp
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
