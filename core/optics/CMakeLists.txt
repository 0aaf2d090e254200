add_library(murk_optics
  phase_function.cpp
  forward_peak.cpp
  pure_water.cpp
  bio_optical.cpp
  jerlov.cpp
  published_iops.cpp
  water_iop.cpp)
add_library(murk::optics ALIAS murk_optics)
target_include_directories(murk_optics PUBLIC ${MURK_INCLUDE_ROOT})
target_link_libraries(murk_optics PUBLIC murk::spectral PRIVATE murk::warnings)
