# The light field: radiance anywhere in a solved volume for any vehicle pose,
# what the renderer and the probes read (between the solver and render).
add_library(murk_lightfield
  light_field.cpp
  shared_data.cpp
  clearance.cpp
  in_scattering.cpp
  lamp_veil.cpp
  sun_veil.cpp
  surfaces.cpp
  seabed_first.cpp
  glow_occlusion.cpp
  probe.cpp
  error_estimate.cpp)
add_library(murk::lightfield ALIAS murk_lightfield)
target_include_directories(murk_lightfield PUBLIC ${MURK_INCLUDE_ROOT})
target_link_libraries(murk_lightfield PUBLIC murk::solver murk::scene murk::optics murk::base
  PRIVATE murk::warnings)
