# A scene whose name is 240 characters long: its reference is cached all the same (cache files are
# named by a hash, not by the scene's name), so a second run renders no reference.
file(REMOVE_RECURSE ${BASE})
file(MAKE_DIRECTORY ${BASE})
string(REPEAT "a" 240 name)
file(READ ${SCENE} text)
file(WRITE ${BASE}/long.scene "scene ${name}\n${text}")
foreach(run first second)
  execute_process(COMMAND ${NILE} eval --quick --scene ${BASE}/long.scene --out ${BASE}/out
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${run} run: exit ${code}\n${err}")
  endif()
endforeach()
if(err MATCHES "reference ${name} \\[")
  message(FATAL_ERROR "the second run rendered the reference again: it was not cached\n${err}")
endif()
