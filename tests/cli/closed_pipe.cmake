# `nile sample ... | head -n 1` with SIGPIPE ignored (the shell's `trap '' PIPE`, which the tool
# inherits through exec): once head has gone, the next write fails with EPIPE and the tool must
# stop, quietly, with status 141. The job is 2^52 rows, so a tool that goes on computing runs
# into the timeout instead of hanging the test.
execute_process(
  COMMAND sh -c "trap '' PIPE; exec \"$0\" \"$@\"" ${NILE}
    sample --baseline zsz --dims 2 --width 65536 --height 65536 --spp 1048576
  COMMAND head -n 1
  TIMEOUT 30
  RESULTS_VARIABLE codes OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(failures "")
if(NOT codes STREQUAL "141;0")
  string(APPEND failures "exit codes ${codes} (nile; head), expected 141;0\n")
endif()
if(NOT out STREQUAL "px,py,s,film.x,film.y,d0,d1\n")
  string(APPEND failures "head read: ${out}\n")
endif()
if(NOT err STREQUAL "")
  string(APPEND failures "stderr is not empty\n")
endif()
if(failures)
  string(SUBSTRING "${err}" 0 2000 err)
  message(FATAL_ERROR "${failures}--- stderr:\n${err}")
endif()
