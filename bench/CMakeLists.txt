find_package(benchmark REQUIRED)
add_executable(solver_bench solver_bench.cpp)
target_link_libraries(solver_bench PRIVATE murk::solver benchmark::benchmark murk::warnings)
target_compile_definitions(solver_bench PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The DOM against the Monte Carlo reference on the same view, and seeded random
# scenes (docs/validation.md, docs/tradeoff.md).
add_library(murk_bench_comparison STATIC frame_comparison.cpp random_scene.cpp)
target_link_libraries(murk_bench_comparison PUBLIC murk::reference murk::render murk::lightfield murk::solver
                      PRIVATE murk::warnings)

# The speed-accuracy study (docs/tradeoff.md): a plain program.
add_executable(tradeoff tradeoff.cpp)
target_link_libraries(tradeoff PRIVATE murk_bench_comparison murk::warnings)
target_compile_definitions(tradeoff PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The service under load (docs/server.md): 8 streaming clients, bounded in time.
if(TARGET murk_service_client)
  add_executable(server_load server_load.cpp)
  target_link_libraries(server_load PRIVATE murk::api murk::service_client murk::warnings)
  target_compile_definitions(server_load PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(MURK_BUILD_TESTS)
    # A short run in the test suite: no error, no frame lost or out of order.
    add_test(NAME bench.server_load_short COMMAND server_load --clients 8 --frames 5 --width 64 --height 48 --seconds 120)
  endif()
endif()
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE murk::render murk::lightfield murk::solver murk::reference murk::image benchmark::benchmark murk::warnings)
target_compile_definitions(render_bench PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Published slab problems at every preset (docs/validation.md).
add_executable(validate validate.cpp)
target_link_libraries(validate PRIVATE murk::lightfield murk::solver murk::warnings)
target_compile_definitions(validate PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(MURK_BUILD_TESTS)
  # Every slab problem at default, fluxes to 3 % (its target for them), and at
  # high, fluxes to 1 % and radiances to 3 % (docs/validation.md).
  add_test(NAME bench.validate_slabs_default COMMAND validate --quality default --check 0.03)
  add_test(NAME bench.validate_slabs_high COMMAND validate --quality high --check 0.01 --check-radiance 0.03)
  # Refined past the preset, the Henyey-Greenstein radiances converge (SH 15).
  add_test(NAME bench.validate_radiances_refined
           COMMAND validate --quality high --solver "sh_order: 15, directions: S16" --check-radiance 0.03
                   --problems DISORT3a,DISORT3b)
endif()

# The seeded random-scene campaign against the Monte Carlo reference.
add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE murk_bench_comparison murk::warnings)
if(MURK_BUILD_TESTS)
  # Four of the campaign's training scenes at default against a reference of a
  # fixed number of paths (the same on every machine), each within twice
  # default's 5 % target (docs/validation.md).
  add_test(NAME bench.accuracy_default
           COMMAND accuracy --seeds 1001-1004 --quality default --reference-paths 256 --probe-paths 8000
                   --out accuracy_test --check 0.10,0.10)
endif()

# The Jerlov presets' K_d solved against Solonenko & Mobley's HydroLight and
# Jerlov's tables (docs/water.md).
# Where a point's radiance comes from, against the reference (docs/validation.md).
add_executable(radiance_at radiance_at.cpp)
target_link_libraries(radiance_at PRIVATE murk::lightfield murk::solver murk::reference murk::warnings)
if(MURK_BUILD_TESTS)
  # The lamp box's E_d and E_u within 8 % at `default` (measured +0.7 % and +4.6 %;
  # the reference's standard errors at 20 000 paths are 1.1 % and 2.4 %, and its
  # paths are seeded). A step scheme's transport bias put E_u at +22 %
  # (docs/validation.md).
  add_test(NAME bench.radiance_at_lamp_box
           COMMAND radiance_at --scene ${CMAKE_SOURCE_DIR}/bench/validation/lamp_box_isotropic.yaml
                   --point 15.336,21.13,1.15 --paths 20000 --check 0.08)
endif()

add_executable(water_closure water_closure.cpp)
target_link_libraries(water_closure PRIVATE murk::lightfield murk::solver murk::warnings)
if(MURK_BUILD_TESTS)
  # Two types, three wavelengths, S&M's sun: murk's DOM at high against
  # HydroLight on the same IOPs, to 8 %: the full table (docs/water.md) has
  # 1C-5C within -2.8 / +8.6 % under that sun, and HydroLight's sun and sky are
  # not stated, so a tighter bar would test a guess at them, not the solver.
  # Water with Jerlov's own K_d (1C at 450 nm: 0.25 against 0.162) fails it.
  add_test(NAME bench.water_closure_fast
           COMMAND water_closure --types 1C,5C --nm 450,500,550 --check 0.08)
  # The campaign's plot (docs/validation.md) still reads the committed CSV.
  add_test(NAME bench.accuracy_plot
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_plot.py
                   ${CMAKE_SOURCE_DIR}/docs/validation_random.csv ${CMAKE_CURRENT_BINARY_DIR}/validation_random.png)
  set_tests_properties(bench.accuracy_plot PROPERTIES LABELS python)
endif()
