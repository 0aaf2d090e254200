# client/: the OpenCV cable tracker, its evaluation against ground truth and
# the murk-track program. Only client/ links OpenCV (core does not).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d video)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(tracker)
add_subdirectory(evaluation)
# The service client library (issue 6) is added by the service work.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()
add_subdirectory(track)
# The Python client package (generated stubs and murk_client, no C++).
add_subdirectory(python)
