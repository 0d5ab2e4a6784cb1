# `nile plot SPEC --out OUT/picture.png` with no rsvg-convert on PATH (PATH an empty folder): exit 1
# saying what to install, and no picture.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/path)
execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=${OUT}/path ${NILE} plot ${SPEC} --out ${OUT}/picture.png
  RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "exit ${code}, expected 1\n${err}")
endif()
if(NOT err MATCHES "^nile: error: a .png picture needs rsvg-convert \\(Debian package librsvg2-bin\\), which is not on PATH")
  message(FATAL_ERROR "no message that rsvg-convert is missing:\n${err}")
endif()
if(EXISTS ${OUT}/picture.png)
  message(FATAL_ERROR "a picture was written without rsvg-convert")
endif()
