# `nile eval --quick --scene SCENE --out OUT` with no gnuplot on PATH (PATH is an empty folder):
# the run succeeds with results.csv and report.md, says on stderr that there are no plots and why,
# and writes no PNG and no link to one in the report.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}-path)
include(${CMAKE_CURRENT_LIST_DIR}/eval_results.cmake)
set(NILE ${CMAKE_COMMAND} -E env PATH=${OUT}-path ${NILE})
nile_run_quick_eval(${OUT} 91 --scene ${SCENE}) # 13 samplers x 7 spp
if(NOT err MATCHES "nile eval: gnuplot not found: no plots")
  message(FATAL_ERROR "no message on stderr that gnuplot is missing:\n${err}")
endif()
file(GLOB_RECURSE pngs ${OUT}/*.png)
if(pngs)
  message(FATAL_ERROR "PNGs written without gnuplot: ${pngs}")
endif()
file(READ ${OUT}/report.md report)
if(report MATCHES "\\.png")
  message(FATAL_ERROR "report.md links to plots that were not made:\n${report}")
endif()
