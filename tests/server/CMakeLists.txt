# The server: request conversion alone, then the whole service driven over
# loopback by the C++ client library (client/service).
murk_unit_test(conversion_test conversion_test.cpp murk::conversion)
if(TARGET murk_service_client)
  murk_unit_test(server_test server_test.cpp murk::api murk::service_client murk::image)
  target_compile_definitions(server_test PRIVATE MURK_CLI="$<TARGET_FILE:murk>"
                             MURK_SERVER="$<TARGET_FILE:murk-server>")
  add_dependencies(server_test murk murk-server)
endif()
