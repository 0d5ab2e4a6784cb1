# One consumer test (see CMakeLists.txt in this folder), run with cmake -P:
#   MODE install       install nile's build tree BUILD_DIR into a fresh PREFIX
#   MODE package       build project/ against the package in PREFIX
#   MODE subdirectory  build project/ with nile's sources NILE_SOURCE_DIR added as a subdirectory
#   MODE broken        like package, with CONSUMER_BROKEN_SPEC: the build must fail with the
#                      tool's FILE:LINE:COL message
# The project is copied to WORK_DIR first, so a test may edit its spec file.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(code "${code}" PARENT_SCOPE)
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

function(require_success what)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${output}")
  endif()
endfunction()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" --config "${CONFIG}")
  require_success("cmake --install")
  return()
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(COPY "${PROJECT_DIR}/" DESTINATION "${WORK_DIR}/src")
set(configure_args -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=${CONFIG} "-DCMAKE_CXX_COMPILER=${CXX}"
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
if(MODE STREQUAL "subdirectory")
  list(APPEND configure_args "-DNILE_SOURCE_DIR=${NILE_SOURCE_DIR}")
else()
  list(APPEND configure_args "-DCMAKE_PREFIX_PATH=${PREFIX}")
endif()
if(MODE STREQUAL "broken")
  list(APPEND configure_args -DCONSUMER_BROKEN_SPEC=ON)
endif()
run("${CMAKE_COMMAND}" -S "${WORK_DIR}/src" -B "${WORK_DIR}/build" ${configure_args})
require_success("configure")

set(build "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" --config "${CONFIG}" --parallel 2)
if(MODE STREQUAL "broken")
  run(${build} --target broken)
  if(code EQUAL 0)
    message(FATAL_ERROR "the build with a bad spec succeeded:\n${output}")
  endif()
  if(NOT output MATCHES "specs/broken\\.nile:3:11: error: unknown element 'strat': did you mean 'start'\\? \\(elements: [^\n]*\\)\n  dim 0 = strat as light;\n")
    message(FATAL_ERROR "the failed build does not show the spec's FILE:LINE:COL message:\n${output}")
  endif()
  return()
endif()

run(${build})
require_success("build")
set(consumer "${WORK_DIR}/build/consumer")
run("${consumer}")
require_success("consumer")
if(NOT output MATCHES "agree: [1-9][0-9]* values\nspec file seed: 3\n")
  message(FATAL_ERROR "unexpected output of the consumer:\n${output}")
endif()

# An edited spec file must reach the header at the next build.
file(READ "${WORK_DIR}/src/specs/consumer.nile" spec)
string(REPLACE "seed 3;" "seed 11;" spec "${spec}")
file(WRITE "${WORK_DIR}/src/specs/consumer.nile" "${spec}")
run(${build})
require_success("rebuild after editing the spec")
run("${consumer}")
require_success("consumer after editing the spec")
if(NOT output MATCHES "spec file seed: 11\n")
  message(FATAL_ERROR "the header was not regenerated from the edited spec:\n${output}")
endif()
