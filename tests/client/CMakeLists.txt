# The cable tracker, its evaluation, and murk-track on murk's own frames.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(nlohmann_json 3 REQUIRED)
add_library(murk_synthetic_frames STATIC synthetic_frames.cpp)
target_link_libraries(murk_synthetic_frames PUBLIC murk::evaluation murk::tracker PRIVATE opencv_imgproc murk::warnings)

murk_unit_test(camera_intrinsics_test camera_intrinsics_test.cpp murk::tracker opencv_calib3d opencv_imgproc)
murk_unit_test(cable_line_test cable_line_test.cpp murk::tracker)
murk_unit_test(tracker_params_test tracker_params_test.cpp murk::tracker murk::scene)
murk_unit_test(track_filter_test track_filter_test.cpp murk::tracker)
murk_unit_test(cable_tracker_test cable_tracker_test.cpp murk_synthetic_frames opencv_imgproc)
murk_unit_test(frame_truth_test frame_truth_test.cpp murk::evaluation)
murk_unit_test(frame_match_test frame_match_test.cpp murk::evaluation)
murk_unit_test(sequence_metrics_test sequence_metrics_test.cpp murk::evaluation)
murk_unit_test(sequence_evaluator_test sequence_evaluator_test.cpp murk_synthetic_frames)
murk_unit_test(report_writer_test report_writer_test.cpp murk::evaluation nlohmann_json::nlohmann_json)
murk_unit_test(campaign_test campaign_test.cpp murk::evaluation murk::scene)
murk_unit_test(contrast_curve_test contrast_curve_test.cpp murk::evaluation)
murk_unit_test(truth_contract_test truth_contract_test.cpp murk::evaluation murk::render)

# murk-track on frames murk renders: solve -> render -> offline evaluation -> report, in order.
set(client_volume ${CMAKE_CURRENT_BINARY_DIR}/client_coastal.murkvol)
set(client_frames ${CMAKE_CURRENT_BINARY_DIR}/client_frames)
set(client_report ${CMAKE_CURRENT_BINARY_DIR}/client_report)
add_test(NAME client.solve COMMAND murk solve ${CMAKE_SOURCE_DIR}/tests/data/small_coastal.yaml -o ${client_volume} --quiet)
set_tests_properties(client.solve PROPERTIES FIXTURES_SETUP client_volume)
add_test(NAME client.render COMMAND murk render ${client_volume} --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/client_pass.render.yaml
         -o ${client_frames} --quiet)
set_tests_properties(client.render PROPERTIES FIXTURES_REQUIRED client_volume FIXTURES_SETUP client_frames)
add_test(NAME client.track_offline COMMAND murk-track offline ${client_frames} -o ${client_report})
set_tests_properties(client.track_offline PROPERTIES FIXTURES_REQUIRED client_frames FIXTURES_SETUP client_report
  PASS_REGULAR_EXPRESSION "client_frames: 4 frames.*detection rate [01]\\.[0-9][0-9][0-9] \\([0-9]+ of [0-9]+\\).*report: ")
# The report's files exist (md5sum fails on a missing file) and its JSON parses.
add_test(NAME client.report_files COMMAND ${CMAKE_COMMAND} -E md5sum
         ${client_report}/summary.md ${client_report}/summary.json ${client_report}/sequences.csv
         ${client_report}/sequences/client_frames.json ${client_report}/sequences/client_frames.csv
         ${client_report}/plots/detection_vs_water.png ${client_report}/plots/detection_vs_altitude.png
         ${client_report}/plots/detection_vs_contrast.png)
set_tests_properties(client.report_files PROPERTIES FIXTURES_REQUIRED client_report)
add_test(NAME client.report_json_parses COMMAND /usr/bin/python3 -c
         "import json,sys; s=json.load(open(sys.argv[1])); assert s['overall']['visible'] >= 0, s"
         ${client_report}/summary.json)
set_tests_properties(client.report_json_parses PROPERTIES FIXTURES_REQUIRED client_report)
add_test(NAME client.bad_params_named COMMAND murk-track offline ${client_frames}
         --params ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_params.yaml)
set_tests_properties(client.bad_params_named PROPERTIES FIXTURES_REQUIRED client_frames
  PASS_REGULAR_EXPRESSION "broken_params.yaml:3: cable.max_widht: unknown key \\(did you mean \"max_width\"\\?\\)")
add_test(NAME client.not_a_frame_folder COMMAND murk-track offline ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(client.not_a_frame_folder PROPERTIES WILL_FAIL TRUE)
add_test(NAME client.expand_example_campaign COMMAND murk-track expand ${CMAKE_SOURCE_DIR}/scenes/campaigns/example.yaml)
set_tests_properties(client.expand_example_campaign PROPERTIES PASS_REGULAR_EXPRESSION "example: 18 sequences")
