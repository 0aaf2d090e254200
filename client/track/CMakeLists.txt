add_executable(murk-track
  main.cpp
  offline_command.cpp
  campaign_command.cpp)
target_link_libraries(murk-track PRIVATE murk::evaluation murk::tracker murk::scene murk::warnings)
target_include_directories(murk-track PRIVATE ${MURK_INCLUDE_ROOT})
# `murk-track campaign` requests frames from the server through the service
# client (client/service); run_campaign() lives in campaign_service.cpp.
if(TARGET murk::service_client AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/campaign_service.cpp)
  target_sources(murk-track PRIVATE campaign_service.cpp)
  target_compile_definitions(murk-track PRIVATE MURK_HAVE_SERVICE_CLIENT=1)
  target_link_libraries(murk-track PRIVATE murk::service_client)
endif()
