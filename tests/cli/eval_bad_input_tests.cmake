# nile eval on hostile and careless input (docs/BAD_INPUT.md, "nile eval"): scene files the
# generated specs cannot hold, numbers out of range, unbounded input, paths that are shell or
# gnuplot syntax, and output folders that are shared, damaged or cannot be written.
set(eval_bad_dir ${CMAKE_CURRENT_BINARY_DIR}/eval-bad-input)
set(eval_scene_head "camera 0 1.5 4   0 0.4 0   40\nmaterial floor diffuse 0.8\nplane 0 0 0   0 1 0   floor\n")
set(eval_light "quad -0.5 2 -0.5   1 0 0   0 0 1   4")

# nile_eval_scene_error(<name> <scene text after its first three lines> <LINE:COL: error: regex>):
# `nile eval` on the scene exits 1 with that error at the scene file's own line and column, first
# thing on stderr (never in a generated spec file that does not exist).
function(nile_eval_scene_error name body expected)
  file(WRITE ${eval_bad_dir}/${name}.scene "${eval_scene_head}${body}")
  nile_cli_test(bad.eval_${name} EXIT 1 STDOUT "^$" STDERR "^${eval_bad_dir}/${name}.scene:${expected}"
    ARGS eval --quick --scene ${eval_bad_dir}/${name}.scene --out ${eval_bad_dir}/out-${name})
endfunction()

# Names and counts the generated specs cannot hold.
foreach(keyword dim dims as pairs sampler)
  nile_eval_scene_error(light_named_${keyword} "light ${keyword} ${eval_light}\n"
    "4:7: error: a light's name cannot be '${keyword}', a keyword of the spec language")
endforeach()
nile_eval_scene_error(light_name_of_30_characters "light abcdefghijklmnopqrstuvwxyz0123 ${eval_light}\n"
  "4:7: error: a light's name has at most 29 characters")
set(many_lights "")
foreach(i RANGE 69)
  string(APPEND many_lights "light l${i} ${eval_light}\n")
endforeach()
nile_eval_scene_error(seventy_lights "${many_lights}"
  "68:1: error: light 'l64' makes 65 elements, more than the 64 bindings of a generated spec")
nile_eval_scene_error(three_lights_with_64_bounces
  "light a ${eval_light}\nlight b ${eval_light}\nlight c ${eval_light}\nbounces 64\n"
  "4:1: error: light 'a' makes 65 elements, more than the 64 bindings of a generated spec")

# Numbers: beyond the magnitude the simulator can multiply without overflow.
nile_eval_scene_error(emit_1e308 "material hot emit 1.7e308\n"
  "4:19: error: '1.7e308' is out of range: a scene's numbers are at most 1e9 in magnitude")
nile_eval_scene_error(light_edge_1e200 "light sun quad -0.5 2 -0.5   1e200 0 0   0 0 1   4\n"
  "4:30: error: '1e200' is out of range: a scene's numbers are at most 1e9 in magnitude")

# A UTF-8 byte order mark before the first line is skipped (as in spec files): the error below is
# on line 4, not an unknown keyword at 1:1.
string(ASCII 239 187 191 byte_order_mark)
file(WRITE ${eval_bad_dir}/byte_order_mark.scene "${byte_order_mark}${eval_scene_head}film gauss\n")
nile_cli_test(bad.eval_scene_byte_order_mark EXIT 1 STDOUT "^$"
  STDERR "^${eval_bad_dir}/byte_order_mark.scene:4:6: error: unknown pixel filter 'gauss'"
  ARGS eval --quick --scene ${eval_bad_dir}/byte_order_mark.scene --out ${eval_bad_dir}/out-byte_order_mark)

# Unbounded input: a scene file is read up to 16 MiB.
nile_cli_test(bad.eval_scene_unbounded EXIT 1 STDOUT "^$"
  STDERR "^nile: error: the scene file /dev/urandom is larger than 16 MiB"
  ARGS eval --quick --scene /dev/urandom --out ${eval_bad_dir}/out-unbounded)
set_tests_properties(cli.bad.eval_scene_unbounded PROPERTIES TIMEOUT 60)

# Command lines and output folders. nile_eval_script_test(<script>) runs tests/cli/<script>.cmake,
# which says what it checks, with NILE, SCENE (the tiny scene) and BASE (a scratch folder of its own).
function(nile_eval_script_test script)
  add_test(NAME cli.bad.${script}
    COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.scene
      -DBASE=${eval_bad_dir}/${script} -P ${CMAKE_CURRENT_SOURCE_DIR}/${script}.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
foreach(script eval_empty_paths eval_hostile_paths eval_output_folder eval_concurrent_runs eval_long_scene_name
               eval_write_errors)
  nile_eval_script_test(${script})
endforeach()
