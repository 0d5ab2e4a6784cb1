# Output that cannot be written: a results.csv that is a folder fails the run with
# `nile: error writing FILE: REASON` (exit 1); a cache that cannot be written is a warning, and
# the run goes on without it.
file(REMOVE_RECURSE ${BASE})
file(MAKE_DIRECTORY ${BASE}/out/results.csv)
execute_process(COMMAND ${NILE} eval --quick --scene ${SCENE} --out ${BASE}/out
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 1 OR NOT err MATCHES "\nnile: error writing ${BASE}/out/results.csv: [^\n]+\n$")
  message(FATAL_ERROR "results.csv a folder: exit ${code}, expected 1 and 'nile: error writing'\n${err}")
endif()

file(MAKE_DIRECTORY ${BASE}/no-cache)
file(WRITE ${BASE}/no-cache/cache "a file where the cache folder would be\n")
execute_process(COMMAND ${NILE} eval --quick --scene ${SCENE} --out ${BASE}/no-cache
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT err MATCHES "nile eval: warning: cannot cache the reference of tiny in ${BASE}/no-cache/cache/[^\n]*: ")
  message(FATAL_ERROR "cache a file: exit ${code}, expected 0 and a warning\n${err}")
endif()
