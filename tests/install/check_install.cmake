# Installs the build tree into a scratch prefix, then configures, builds and runs an outside
# project that uses find_package(blocksim) and blocksim::blocksim.
set(prefix ${BUILD_DIR}/install_check/prefix)
set(consumer_build ${BUILD_DIR}/install_check/consumer)
file(REMOVE_RECURSE ${BUILD_DIR}/install_check)
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${consumer_build}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${consumer_build})
run(${consumer_build}/consumer)
