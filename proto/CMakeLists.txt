# The gRPC API (package murk.v1). Generated code is its own library, murk::proto,
# built without murk's warning flags; its headers are SYSTEM so they do not warn
# in the code that includes them.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_program(MURK_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(murk_protos murk/v1/scene murk/v1/render murk/v1/volume_service murk/v1/render_service murk/v1/stats_service
  grpc/health/v1/health)
set(murk_proto_services murk/v1/volume_service murk/v1/render_service murk/v1/stats_service grpc/health/v1/health)
set(out ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${out})
set(murk_proto_sources)
foreach(name ${murk_protos})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name}.proto)
  set(outputs ${out}/${name}.pb.cc ${out}/${name}.pb.h)
  set(grpc_args)
  if(name IN_LIST murk_proto_services)
    list(APPEND outputs ${out}/${name}.grpc.pb.cc ${out}/${name}.grpc.pb.h)
    set(grpc_args --grpc_out=${out} --plugin=protoc-gen-grpc=${MURK_GRPC_CPP_PLUGIN})
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${out} ${grpc_args} ${src}
    DEPENDS ${src} protobuf::protoc
    COMMENT "protoc ${name}.proto"
    VERBATIM)
  list(FILTER outputs INCLUDE REGEX "\\.cc$")
  list(APPEND murk_proto_sources ${outputs})
endforeach()

add_library(murk_proto ${murk_proto_sources})
add_library(murk::proto ALIAS murk_proto)
target_include_directories(murk_proto SYSTEM PUBLIC ${out})
target_link_libraries(murk_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
