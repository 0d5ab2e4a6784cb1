# What both eval tests check of a run: `nile eval --quick ARGS... --out OUT` exits 0, and
# OUT/results.csv has the documented header and `rows` data rows. Sets `lines` (the CSV's lines) and
# `err` (the run's stderr) in the caller.
function(nile_run_quick_eval out rows)
  file(REMOVE_RECURSE ${out})
  execute_process(COMMAND ${NILE} eval --quick ${ARGN} --out ${out}
    RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "nile eval exited ${code}\n--- stdout:\n${stdout}--- stderr:\n${stderr}")
  endif()
  file(STRINGS ${out}/results.csv csv)
  list(LENGTH csv count)
  list(GET csv 0 header)
  if(NOT header MATCHES "^scene,sampler,spp,rmse,rmse_stderr,sampler_ns_per_sample,total_seconds(,|$)")
    message(FATAL_ERROR "results.csv header: ${header}")
  endif()
  math(EXPR expected "${rows} + 1")
  if(NOT count EQUAL expected)
    message(FATAL_ERROR "results.csv has ${count} lines, expected 1 + ${rows} rows")
  endif()
  set(lines "${csv}" PARENT_SCOPE)
  set(err "${stderr}" PARENT_SCOPE)
endfunction()
