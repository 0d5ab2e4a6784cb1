# nile eval: the command line, scene errors, and the harness on a tiny scene.
nile_cli_test(eval_help EXIT 0 STDOUT "--scene.*--quick.*--full.*--out" ARGS eval --help)
nile_cli_test(eval_listed EXIT 0 STDOUT "eval" ARGS --help)
nile_cli_test(eval_quick_and_full EXIT 2 STDERR "Usage" ARGS eval --quick --full)
nile_cli_test(eval_unknown_option EXIT 2 STDERR "Usage" ARGS eval --bogus)
nile_cli_test(eval_scene_without_value EXIT 2 STDERR "Usage" ARGS eval --scene)
nile_cli_test(eval_unknown_scene EXIT 1 STDERR "no built-in scene 'no_such_scene'.*deep" ARGS eval --scene no_such_scene --out ${CMAKE_CURRENT_BINARY_DIR}/eval-none)
nile_cli_test(eval_scene_is_a_directory EXIT 1 STDERR "'tests/cli/scenes' is a directory, not a scene file"
  ARGS eval --scene tests/cli/scenes --out ${CMAKE_CURRENT_BINARY_DIR}/eval-directory)
nile_cli_test(eval_bad_scene EXIT 1 STDERR "bad_effect.scene:3:6: error: unknown pixel filter 'gauss'"
  ARGS eval --quick --scene tests/cli/scenes/bad_effect.scene --out ${CMAKE_CURRENT_BINARY_DIR}/eval-bad)

add_test(NAME cli.eval_quick_tiny
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.scene
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/eval-tiny -P ${CMAKE_CURRENT_SOURCE_DIR}/eval_run.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The same run without gnuplot on PATH: no plots, and a message that says so.
add_test(NAME cli.eval_quick_no_gnuplot
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.scene
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/eval-no-gnuplot -P ${CMAKE_CURRENT_SOURCE_DIR}/eval_no_gnuplot.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# `--quick` on every built-in scene, as the README's main command runs it (about 15 s on 2 cores).
# Labelled smoke: the sanitizer run leaves it out, the tiny scene above covers the same code there.
add_test(NAME cli.eval_quick_builtin
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/eval-quick
    -P ${CMAKE_CURRENT_SOURCE_DIR}/eval_quick_run.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.eval_quick_builtin PROPERTIES LABELS smoke)
# An output folder that cannot be written fails before any work, naming --out.
nile_cli_test(eval_unwritable_out EXIT 1 STDOUT "^$" STDERR "^nile: error: cannot write the output folder /proc/nile-eval \\(--out\\)"
  ARGS eval --quick --scene tests/cli/scenes/tiny.scene --out /proc/nile-eval)
