# Runs `nile eval --quick --scene SCENE --out OUT` and checks DIR/results.csv (header and one row per
# sampler and spp: 12 samplers x spp 1..64), the progress lines, the spectra's data, report.md, and
# that a second run reuses the cached references.
include(${CMAKE_CURRENT_LIST_DIR}/eval_results.cmake)
nile_run_quick_eval(${OUT} 84 --scene ${SCENE}) # 12 samplers x 7 spp
# The references: the images' (16x16 in --quick) and the spectra's (64x64).
foreach(size 16x16 64x64)
  if(NOT err MATCHES "reference tiny ${size} \\[#+\\] 100%")
    message(FATAL_ERROR "no progress bar of the ${size} reference on stderr:\n${err}")
  endif()
endforeach()
# A progress line per sampler, which names the step running (spp and seed) while it runs.
if(NOT err MATCHES "  tiny: nile-start +\\[[#.]+\\] +[0-9]+% [0-9.]+ s left  [0-9]+ spp, seed [1-4]/4"
   OR NOT err MATCHES "  tiny: zsz +\\[#+\\] 100% [0-9.]+ s")
  message(FATAL_ERROR "no progress line of the samplers on stderr:\n${err}")
endif()
# The spectra are radial curves of 64x64 images: radii 0 .. 32.
file(STRINGS ${OUT}/tiny/nile-start-spectrum.dat spectrum)
list(LENGTH spectrum radii)
if(NOT radii EQUAL 33)
  message(FATAL_ERROR "nile-start-spectrum.dat has ${radii} lines, expected 33 (radii 0 .. 32)")
endif()
foreach(sampler nile-start nile-jg nile-cmj nile-bn nile-o2 nile-whitenet independent stratified sobol zsobol paddedsobol zsz)
  foreach(spp 1 2 4 8 16 32 64)
    set(all "")
    foreach(l IN LISTS lines)
      if(l MATCHES "^tiny,${sampler},${spp},[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+")
        set(all yes)
      endif()
    endforeach()
    if(NOT all)
      message(FATAL_ERROR "results.csv has no row for ${sampler} at ${spp} spp")
    endif()
  endforeach()
endforeach()
if(NOT EXISTS ${OUT}/report.md)
  message(FATAL_ERROR "no report.md")
endif()
file(READ ${OUT}/report.md report)
if(NOT report MATCHES "## tiny" OR NOT report MATCHES "\\| nile-start \\|" OR NOT report MATCHES "\\| independent \\|")
  message(FATAL_ERROR "report.md lacks the scene's table:\n${report}")
endif()
# The second run reads both references from the cache: no progress bar of theirs.
execute_process(COMMAND ${NILE} eval --quick --scene ${SCENE} --out ${OUT}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR err MATCHES "reference tiny")
  message(FATAL_ERROR "second run: exit ${code}, expected the cached reference\n${err}")
endif()
