# The command line on the example scenes and the water presets.
file(GLOB example_scenes ${CMAKE_SOURCE_DIR}/scenes/*.yaml)
add_test(NAME cli.scene_check_examples COMMAND murk scene check ${example_scenes})
add_test(NAME cli.broken_scene_fails
         COMMAND murk scene check ${CMAKE_SOURCE_DIR}/tests/data/broken/unknown_key.yaml)
set_tests_properties(cli.broken_scene_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.broken_scene_names_the_key
         COMMAND murk scene check ${CMAKE_SOURCE_DIR}/tests/data/broken/unknown_key.yaml)
set_tests_properties(cli.broken_scene_names_the_key PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown_key.yaml:4: lihgts: unknown key \\(did you mean \"lights\"\\?\\)")

foreach(preset jerlov_i jerlov_ia jerlov_ib jerlov_ii jerlov_iii jerlov_1c jerlov_3c jerlov_5c
               jerlov_7c jerlov_9c clear_ocean coastal turbid_harbor)
  add_test(NAME cli.water_${preset} COMMAND murk water ${preset})
  # 11 bands: the 600 nm row is the last one printed.
  set_tests_properties(cli.water_${preset} PROPERTIES PASS_REGULAR_EXPRESSION "\n +600\\.0 +[0-9.]+ +[0-9.]+")
endforeach()
add_test(NAME cli.water_of_a_scene COMMAND murk water ${CMAKE_SOURCE_DIR}/scenes/turbid_plume.yaml)
set_tests_properties(cli.water_of_a_scene PROPERTIES PASS_REGULAR_EXPRESSION "bio-optical")

# solve -> probe -> seabed on a small scene, in order.
set(small_volume ${CMAKE_CURRENT_BINARY_DIR}/small_coastal.murkvol)
add_test(NAME cli.solve COMMAND murk solve ${CMAKE_SOURCE_DIR}/tests/data/small_coastal.yaml -o ${small_volume} --quiet)
set_tests_properties(cli.solve PROPERTIES FIXTURES_SETUP small_volume PASS_REGULAR_EXPRESSION "balance")
add_test(NAME cli.probe_json COMMAND murk probe ${small_volume} --at 0,0,0.5 --dir 0,0 --json)
set_tests_properties(cli.probe_json PROPERTIES FIXTURES_REQUIRED small_volume
  PASS_REGULAR_EXPRESSION "\"e_down\": \\[[0-9]")
add_test(NAME cli.probe_outside_fails COMMAND murk probe ${small_volume} --at 0,0,9)
set_tests_properties(cli.probe_outside_fails PROPERTIES FIXTURES_REQUIRED small_volume WILL_FAIL TRUE)
add_test(NAME cli.seabed COMMAND murk seabed ${small_volume} -o ${CMAKE_CURRENT_BINARY_DIR}/small_seabed.exr)
set_tests_properties(cli.seabed PROPERTIES FIXTURES_REQUIRED small_volume PASS_REGULAR_EXPRESSION "small_seabed.png")
add_test(NAME cli.probe_corrupt_volume_fails COMMAND murk probe ${CMAKE_SOURCE_DIR}/tests/data/small_coastal.yaml --at 0,0,1)
set_tests_properties(cli.probe_corrupt_volume_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.reference_json
         COMMAND murk reference ${CMAKE_SOURCE_DIR}/tests/data/small_coastal.yaml --at 0.5,0.5,1 --paths 2000 --json)
set_tests_properties(cli.reference_json PROPERTIES PASS_REGULAR_EXPRESSION "\"e_scalar\": {\"mean\": \\[[0-9]")
add_test(NAME cli.render COMMAND murk render ${small_volume} --trajectory ${CMAKE_SOURCE_DIR}/tests/data/small_pass.render.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/small_frames --quiet)
set_tests_properties(cli.render PROPERTIES FIXTURES_REQUIRED small_volume PASS_REGULAR_EXPRESSION "3 frames")
add_test(NAME cli.reference_frame
         COMMAND murk reference ${CMAKE_SOURCE_DIR}/tests/data/small_coastal.yaml --camera ${CMAKE_SOURCE_DIR}/tests/data/small_pass.render.yaml
                 --frame 1 --paths-per-pixel 2 -o ${CMAKE_CURRENT_BINARY_DIR}/small_reference.exr)
set_tests_properties(cli.reference_frame PROPERTIES PASS_REGULAR_EXPRESSION "48x36, 11 bands, 2 paths per pixel")
add_test(NAME cli.reference_frame_out_of_range
         COMMAND murk reference ${CMAKE_SOURCE_DIR}/tests/data/small_coastal.yaml --camera ${CMAKE_SOURCE_DIR}/tests/data/small_pass.render.yaml
                 --frame 9 -o ${CMAKE_CURRENT_BINARY_DIR}/x.exr)
set_tests_properties(cli.reference_frame_out_of_range PROPERTIES WILL_FAIL TRUE)
