# Output that cannot be written (docs/REFERENCE.md, "Output"): a full disk or a failed flush is exit
# 1 with "nile: error writing WHAT: REASON"; a reader gone away (EPIPE, with SIGPIPE ignored) ends
# the command at once, quietly, with status 141 as if SIGPIPE had ended it. /dev/full fails every
# write with ENOSPC.
set(write_error "^nile: error writing standard output: No space left on device\n$")
nile_cli_test(output.sample_to_a_full_disk EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --spp 4)
nile_cli_test(output.sample_spec_to_a_full_disk EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}"
  ARGS sample examples/specs/fig1.nile --width 2 --height 2)
nile_cli_test(output.matrices_to_a_full_disk EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}"
  ARGS matrices --sequence sz --dims 4)
nile_cli_test(output.check_to_a_full_disk EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}"
  ARGS check examples/specs/fig1.nile)
nile_cli_test(output.help_to_a_full_disk EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}" ARGS --help)
nile_cli_test(output.version_to_a_full_disk EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}" ARGS --version)
# The first failed write ends the command: 2^52 rows would take days.
nile_cli_test(output.sample_stops_at_the_first_failed_write EXIT 1 STDOUT_FILE /dev/full STDERR "${write_error}"
  TIMEOUT 30 ARGS sample --baseline zsz --dims 2 --width 65536 --height 65536 --spp 1048576)
nile_cli_test(output.compile_to_a_full_disk EXIT 1 STDOUT "^$"
  STDERR "^nile: error writing /dev/full: No space left on device\n$"
  ARGS compile examples/specs/fig1.nile -o /dev/full)

# A reader that closes the pipe after one line, SIGPIPE ignored: the same 2^52-row job ends
# within the timeout, with status 141 and nothing on stderr.
add_test(NAME cli.output.sample_into_a_closed_pipe_stops
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -P ${CMAKE_CURRENT_SOURCE_DIR}/closed_pipe.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
