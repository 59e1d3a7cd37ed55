# The ctest Install.ConsumerFindsThePackage: installs the build tree BUILD_DIR to WORK_DIR/prefix,
# builds (with CXX_COMPILER) and runs the project tests/install/consumer against it with
# find_package(fbverify), then runs the installed fbverify: selftest, and --certify GAINS (a path
# under share/fbverify/models/, with BOXES boxes per constant). Any failed step fails the test with
# its output.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR CXX_COMPILER GAINS BOXES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_install.cmake: -D${var}=... is required")
  endif()
endforeach()

# step(WHAT COMMAND...): runs COMMAND; fails the test with WHAT and the output unless it exits 0.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${what} failed (${status}): ${command}\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
step("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
step("run the consumer" ${WORK_DIR}/consumer/consumer)
step("installed fbverify selftest" ${prefix}/bin/fbverify selftest)
step("installed fbverify --certify ${GAINS}" ${prefix}/bin/fbverify --certify ${prefix}/share/fbverify/models/${GAINS}
     --time-limit 0 --max-boxes ${BOXES} --quiet)
