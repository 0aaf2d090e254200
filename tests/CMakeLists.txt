include(GoogleTest)

# murk_unit_test(NAME SOURCE LIBS...): one GoogleTest binary, labelled "unit" so
# the sanitizer build runs it too.
function(murk_unit_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main murk::warnings)
  target_compile_definitions(${name} PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(cli)
foreach(dir server client python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND (MURK_BUILD_CLIENT OR NOT dir STREQUAL "client"))
    add_subdirectory(${dir})
  endif()
endforeach()

# The quick start's flow end to end on a small scene (server, solve, stream, tracker, report).
if(TARGET murk-track AND TARGET murk-server)
  add_test(NAME e2e.quickstart COMMAND bash ${CMAKE_SOURCE_DIR}/tests/e2e/quickstart_test.sh ${CMAKE_BINARY_DIR})
endif()
