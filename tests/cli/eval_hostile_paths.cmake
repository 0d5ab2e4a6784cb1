# `nile eval` with an output folder and a scene file whose names are shell and gnuplot syntax
# (quotes, semicolons, a newline, backquotes): no command in them runs, nothing is written outside
# --out, and the plots are made all the same (when gnuplot is installed).
file(REMOVE_RECURSE ${BASE})
file(MAKE_DIRECTORY ${BASE})
set(out "${BASE}/out'; touch HACKED; echo '\n\"double\" `backquoted`")
set(scene "${BASE}/o'brien.scene")
configure_file(${SCENE} ${scene} COPYONLY)
execute_process(COMMAND ${NILE} eval --quick --scene ${scene} --out "${out}" WORKING_DIRECTORY ${BASE}
  RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "exit ${code}\n${err}")
endif()
# Anything the shell was made to run would have written HACKED into its working folder (BASE),
# or into the folder gnuplot changed to.
file(GLOB_RECURSE hacked "${BASE}/*HACKED")
if(hacked)
  message(FATAL_ERROR "a command in a path ran: it wrote ${hacked}")
endif()
# BASE holds the scene file and the output folder and nothing else. The names hold semicolons,
# which split CMake lists: joined again the glob gives back the two names exactly.
file(GLOB top LIST_DIRECTORIES true RELATIVE ${BASE} ${BASE}/*)
string(JOIN ";" top "${top}")
if(NOT top STREQUAL "o'brien.scene;out'; touch HACKED; echo '\n\"double\" `backquoted`")
  message(FATAL_ERROR "files outside --out: ${top}")
endif()
if(NOT EXISTS "${out}/results.csv" OR NOT EXISTS "${out}/report.md")
  message(FATAL_ERROR "no results.csv or report.md in --out")
endif()
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  foreach(plot rmse_vs_spp rmse_vs_time errors spectra images)
    file(GLOB png "${out}/*/${plot}.png")
    if(NOT png)
      message(FATAL_ERROR "no ${plot}.png for the scene o'brien:\n${err}")
    endif()
  endforeach()
  if(NOT EXISTS "${out}/discrepancy.png")
    message(FATAL_ERROR "no discrepancy.png:\n${err}")
  endif()
endif()
