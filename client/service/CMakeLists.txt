# murk::service_client: the C++ client library for the murk service.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
add_library(murk_service_client service_client.cpp)
add_library(murk::service_client ALIAS murk_service_client)
target_include_directories(murk_service_client PUBLIC ${MURK_INCLUDE_ROOT})
find_package(absl CONFIG REQUIRED)  # names the status codes in errors
target_link_libraries(murk_service_client PUBLIC murk::proto gRPC::grpc++ PRIVATE absl::status murk::warnings)

add_executable(murk-health health_main.cpp)
target_link_libraries(murk-health PRIVATE murk::service_client murk::warnings)
install(TARGETS murk-health RUNTIME DESTINATION bin)
