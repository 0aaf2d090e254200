# client/python: the Python client package murk_client (docs/python.md), on Debian's
# python3-grpcio, python3-protobuf and python3-numpy. Its murk.v1 modules are generated here
# by protoc and grpc_python_plugin (never committed); target murk_python assembles the
# importable tree ${MURK_PYTHON_TREE} = <build>/python: the generated murk/v1/ beside a copy of
# murk_client/.
find_package(Protobuf REQUIRED)
find_program(MURK_GRPC_PYTHON_PLUGIN grpc_python_plugin)
# Debian's python3, where apt installs python3-grpcio (not a pyenv or virtualenv python).
set(MURK_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with grpcio, protobuf and numpy, for murk_client")
if(NOT MURK_GRPC_PYTHON_PLUGIN OR NOT EXISTS ${MURK_PYTHON})
  message(STATUS "murk_client: no grpc_python_plugin (protobuf-compiler-grpc) or no ${MURK_PYTHON}; not built")
  return()
endif()

set(tree ${CMAKE_BINARY_DIR}/python)
set(MURK_PYTHON_TREE ${tree} CACHE INTERNAL "The importable murk_client tree (PYTHONPATH)")
set(proto_dir ${CMAKE_SOURCE_DIR}/proto)
set(outputs ${tree}/murk/__init__.py ${tree}/murk/v1/__init__.py)
add_custom_command(
  OUTPUT ${tree}/murk/__init__.py ${tree}/murk/v1/__init__.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${tree}/murk/v1
  COMMAND ${CMAKE_COMMAND} -E touch ${tree}/murk/__init__.py ${tree}/murk/v1/__init__.py
  COMMENT "murk_client: package folders"
  VERBATIM)
# grpc.health.v1 is left out: generated, it would be a package named grpc hiding grpcio's
# (client.py writes the one health message it needs).
foreach(name scene render volume_service render_service stats_service)
  set(src ${proto_dir}/murk/v1/${name}.proto)
  set(out ${tree}/murk/v1/${name}_pb2.py ${tree}/murk/v1/${name}_pb2_grpc.py)
  add_custom_command(
    OUTPUT ${out}
    COMMAND protobuf::protoc --proto_path=${proto_dir} --python_out=${tree} --grpc_out=${tree}
            --plugin=protoc-gen-grpc=${MURK_GRPC_PYTHON_PLUGIN} ${src}
    DEPENDS ${src} protobuf::protoc ${tree}/murk/v1/__init__.py
    COMMENT "protoc --python_out murk/v1/${name}.proto"
    VERBATIM)
  list(APPEND outputs ${out})
endforeach()
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/murk_client/*.py)
foreach(src ${package_sources})
  get_filename_component(file ${src} NAME)
  add_custom_command(
    OUTPUT ${tree}/murk_client/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${src} ${tree}/murk_client/${file}
    DEPENDS ${src}
    VERBATIM)
  list(APPEND outputs ${tree}/murk_client/${file})
endforeach()
add_custom_target(murk_python ALL DEPENDS ${outputs})
