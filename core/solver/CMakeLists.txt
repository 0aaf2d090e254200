add_library(murk_solver
  quadrature.cpp
  spherical_harmonics.cpp
  medium.cpp
  direct_light.cpp
  voxel_closure.cpp
  sweep.cpp
  solver.cpp
  planner.cpp
  memory_plan.cpp
  band_solver.cpp
  iteration.cpp
  volume_file.cpp)
add_library(murk::solver ALIAS murk_solver)
target_include_directories(murk_solver PUBLIC ${MURK_INCLUDE_ROOT})
target_link_libraries(murk_solver PUBLIC murk::base murk::scene murk::optics Eigen3::Eigen PRIVATE murk::warnings)
find_package(Threads REQUIRED)
target_link_libraries(murk_solver PUBLIC Threads::Threads)
