# What a run leaves in its output folder when it fails or is stopped, and what it does with a
# damaged cache.
#  1. A complete run.
#  2. A run that fails once its work has begun (its scene's folder is blocked by a file) leaves the
#     first run's results.csv and report.md as they were.
#  3. So does a run killed midway; it leaves its lock file behind, naming a process that is gone.
#  4. The next run takes that stale lock over, completes, and leaves no temporary files.
#  5. A cache entry of the right size with garbage inside is recomputed with a warning, never used;
#     the entry written in its place is used by the run after.
file(REMOVE_RECURSE ${BASE})
file(MAKE_DIRECTORY ${BASE})
set(out ${BASE}/out)
function(run expected_code)
  execute_process(COMMAND ${NILE} eval ${ARGN} --out ${out} RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT code STREQUAL expected_code)
    message(FATAL_ERROR "nile eval ${ARGN}: exit ${code}, expected ${expected_code}\n${stderr}")
  endif()
  set(err "${stderr}" PARENT_SCOPE)
endfunction()
function(expect_first_results step)
  file(READ ${out}/results.csv csv)
  file(READ ${out}/report.md report)
  if(NOT csv STREQUAL first_csv OR NOT report STREQUAL first_report)
    message(FATAL_ERROR "${step}: results.csv or report.md changed:\n${csv}")
  endif()
endfunction()

run(0 --quick --scene ${SCENE})
file(READ ${out}/results.csv first_csv)
file(READ ${out}/report.md first_report)

file(READ ${SCENE} text)
file(WRITE ${BASE}/blocked.scene "scene blocked\n${text}")
file(WRITE ${out}/blocked "a file where the scene's folder would be\n")
run(1 --quick --scene ${BASE}/blocked.scene)
expect_first_results("a failed run")

# The default run takes minutes: killed after 3 seconds, it is midway.
execute_process(COMMAND ${NILE} eval --scene ${SCENE} --out ${out} TIMEOUT 3 RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(code EQUAL 0)
  message(FATAL_ERROR "the run to be killed completed")
endif()
expect_first_results("a killed run")

run(0 --quick --scene ${SCENE})
file(GLOB_RECURSE partial ${out}/*.partial)
if(partial)
  message(FATAL_ERROR "temporary files left: ${partial}")
endif()

file(GLOB entries ${out}/cache/*)
if(NOT entries)
  message(FATAL_ERROR "no cache entries in ${out}/cache")
endif()
foreach(entry IN LISTS entries)
  file(SIZE ${entry} size)
  string(REPEAT "x" ${size} garbage)
  file(WRITE ${entry} "${garbage}")
endforeach()
run(0 --quick --scene ${SCENE})
if(NOT err MATCHES "nile eval: warning: the cached reference ${out}/cache/[^\n]* is damaged \\([^\n]*\\): rendering it again"
   OR NOT err MATCHES "reference tiny 16x16 \\[#+\\] 100%" OR NOT err MATCHES "reference tiny 64x64 \\[#+\\] 100%")
  message(FATAL_ERROR "a damaged cache entry was not recomputed with a warning:\n${err}")
endif()
run(0 --quick --scene ${SCENE})
if(err MATCHES "warning" OR err MATCHES "reference tiny")
  message(FATAL_ERROR "the recomputed reference was not cached:\n${err}")
endif()
