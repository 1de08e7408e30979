# Installs the built tree into a scratch prefix, then configures, builds and runs a consumer that
# uses find_package(taut).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/tests/install/consumer -B ${WORK}/consumer
                -DCMAKE_PREFIX_PATH=${WORK}/prefix RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND ${WORK}/consumer/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "ropelength 6\\.")
  message(FATAL_ERROR "the consumer did not run: ${out}")
endif()
message(STATUS "consumer: ${out}")
# The Python package, where it was built: importable from the installed tree alone.
if(PYTHON)
  file(GLOB site LIST_DIRECTORIES true ${WORK}/prefix/lib/python*/dist-packages)
  if(NOT site)
    message(FATAL_ERROR "the Python package was not installed under ${WORK}/prefix/lib")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
                  "import taut; print('python', taut.__version__, round(taut.measure(taut.make('trefoil'))['ropelength'], 3))"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 0 OR NOT out MATCHES "python 0\\.")
    message(FATAL_ERROR "the installed Python package did not import: ${out}")
  endif()
  message(STATUS "${out}")
endif()
