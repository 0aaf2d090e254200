cmake_minimum_required(VERSION 3.25)
project(murk VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MURK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MURK_BUILD_TESTS "Build the unit tests" ON)
option(MURK_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(MURK_BUILD_CLIENT "Build the tracker client in client/" ON)
option(MURK_FUZZ "Instrument everything for libFuzzer and build the fuzz targets (clang)" OFF)

# Warning flags travel with this INTERFACE target; every murk target links it.
add_library(murk_warnings INTERFACE)
add_library(murk::warnings ALIAS murk_warnings)
target_compile_options(murk_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wimplicit-fallthrough)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 false positive on std::string concatenation at -O3 (GCC bug 105329).
  target_compile_options(murk_warnings INTERFACE -Wno-restrict)
endif()
if(MURK_FUZZ)
  target_compile_options(murk_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(murk_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(MURK_SANITIZE)
  target_compile_options(murk_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(murk_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Rooted includes: "murk/core/optics/phase_function.h" resolves through a link
# named murk that points at the source tree.
set(MURK_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${MURK_INCLUDE_ROOT})
if(NOT EXISTS ${MURK_INCLUDE_ROOT}/murk)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR} ${MURK_INCLUDE_ROOT}/murk SYMBOLIC)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

if(MURK_BUILD_TESTS)
  enable_testing()  # before any folder that adds tests (bench/ adds a short load test)
endif()

add_subdirectory(core)
add_subdirectory(cli)
# The service and the client (each folder carries its own find_package calls).
foreach(dir proto server client)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt AND (MURK_BUILD_CLIENT OR NOT dir STREQUAL "client"))
    add_subdirectory(${dir})
  endif()
endforeach()
# Installed beside the programs: the example scenes, render files and campaigns.
install(DIRECTORY scenes/ DESTINATION share/murk/scenes)
if(TARGET murk-track)
  install(TARGETS murk-track RUNTIME DESTINATION bin)
endif()

if(MURK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(MURK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
