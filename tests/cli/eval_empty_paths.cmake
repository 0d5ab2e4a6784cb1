# `--out ""` and `--scene ""` are bad command lines (exit 2, the message, then usage), checked
# before any scene is read or anything written: an empty --out is not the current folder, an empty
# --scene is not "every scene".
file(REMOVE_RECURSE ${BASE})
file(MAKE_DIRECTORY ${BASE})
function(expect_usage_error option)
  if(NOT code EQUAL 2 OR NOT out STREQUAL "" OR NOT err MATCHES "^nile: error: [^\n]*${option}[^\n]*empty.*Usage")
    message(FATAL_ERROR "nile eval ${option} \"\": exit ${code}, expected 2 and a usage error naming ${option}\n"
                        "--- stdout:\n${out}--- stderr:\n${err}")
  endif()
endfunction()
# (An empty argument must be written out here: CMake drops empty elements when it expands a list.)
execute_process(COMMAND ${NILE} eval --quick --scene ${SCENE} --out "" WORKING_DIRECTORY ${BASE}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_usage_error(--out)
execute_process(COMMAND ${NILE} eval --quick --scene "" --out ${BASE}/out WORKING_DIRECTORY ${BASE}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_usage_error(--scene)
file(GLOB written ${BASE}/*)
if(written)
  message(FATAL_ERROR "a bad command line wrote ${written}")
endif()
