# murk_client's tests (python unittest), each module one test. test_client starts murk-server
# processes itself, each on a port it picks, with a temporary data folder.
if(TARGET murk_python AND TARGET murk-server)
  set(env "PYTHONPATH=${MURK_PYTHON_TREE}" "MURK_SERVER=$<TARGET_FILE:murk-server>" "MURK_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
          PYTHONDONTWRITEBYTECODE=1)  # nothing written into the source tree
  foreach(module test_codecs test_truth test_evaluation test_client)
    add_test(NAME python.${module} COMMAND ${MURK_PYTHON} -m unittest -v ${module}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(python.${module} PROPERTIES ENVIRONMENT "${env}" LABELS python TIMEOUT 600)
  endforeach()
endif()
