# Two runs started together on one output folder: one holds it (its lock file names its pid), the
# other is refused at once with a message naming the holder, and the folder holds the first run's
# complete results.
if(RUN_ONE)
  # One of the two runs. Its stdout stays here: in the pipeline below, the first run's stdout is
  # the second's stdin, a pipe that closes when the second ends.
  execute_process(COMMAND ${NILE} eval --quick --scene ${SCENE} --out ${BASE}/out
    RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message("${err}") # as it is: a FATAL_ERROR message is wrapped
    message(FATAL_ERROR "nile eval exited ${code}")
  endif()
  return()
endif()
file(REMOVE_RECURSE ${BASE})
file(MAKE_DIRECTORY ${BASE})
# Commands of one execute_process run at the same time (as a pipeline).
set(one_run ${CMAKE_COMMAND} -DRUN_ONE=1 -DNILE=${NILE} -DSCENE=${SCENE} -DBASE=${BASE} -P ${CMAKE_CURRENT_LIST_FILE})
execute_process(COMMAND ${one_run} COMMAND ${one_run} RESULTS_VARIABLE codes OUTPUT_VARIABLE out ERROR_VARIABLE err)
list(SORT codes)
if(NOT codes STREQUAL "0;1")
  message(FATAL_ERROR "exit codes ${codes}, expected one run to succeed and one to be refused\n${err}")
endif()
if(NOT err MATCHES "nile: error: the output folder ${BASE}/out is in use by another nile eval \\(pid [0-9]+, lock file [^\n]*\\)")
  message(FATAL_ERROR "no message naming the holder:\n${err}")
endif()
file(STRINGS ${BASE}/out/results.csv csv)
list(LENGTH csv count)
if(NOT count EQUAL 92)
  message(FATAL_ERROR "results.csv has ${count} lines, expected a header and 91 rows (13 samplers x 7 spp)")
endif()
