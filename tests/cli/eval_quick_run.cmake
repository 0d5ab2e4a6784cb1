# The CI smoke test of the README's main command: `nile eval --quick --out OUT` on every built-in
# scene. Checks that results.csv has the header and one row per scene, sampler and spp (9 scenes x
# 13 samplers x spp 1..64), that every scene has nile-start and independent rows, and report.md.
include(${CMAKE_CURRENT_LIST_DIR}/eval_results.cmake)
nile_run_quick_eval(${OUT} 819) # 9 scenes x 13 samplers x 7 spp
file(READ ${OUT}/report.md report)
foreach(scene combined deep deep_indirect defocus glossy interreflection motion pixel_filter soft_shadows)
  foreach(sampler nile-start independent owensobol)
    if(NOT ";${lines};" MATCHES ";${scene},${sampler},64,[0-9.e+-]+,")
      message(FATAL_ERROR "results.csv has no row for ${scene} / ${sampler} at 64 spp")
    endif()
  endforeach()
  if(NOT report MATCHES "## ${scene}")
    message(FATAL_ERROR "report.md has no section for ${scene}")
  endif()
endforeach()
