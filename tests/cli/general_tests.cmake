# The tool itself: help, version, and a missing or unknown command.
nile_cli_test(help EXIT 0 STDOUT "Usage.*check.*sample.*matrices" ARGS --help)
nile_cli_test(command_help EXIT 0 STDOUT "--baseline" ARGS sample --help)
nile_cli_test(version EXIT 0 STDOUT "^nile [0-9]+\\.[0-9]+\\.[0-9]+" ARGS --version)
nile_cli_test(no_command EXIT 2 STDERR "Usage" ARGS)
nile_cli_test(unknown_command EXIT 2 STDOUT "^$" STDERR "^nile: error: unknown command 'frobnicate'.*Usage" ARGS frobnicate)
# --help and --version take no other arguments: an extra word is a usage error, not ignored.
nile_cli_test(bad.version_with_an_extra_argument EXIT 2 STDOUT "^$"
  STDERR "^nile: error: The following argument was not expected: extra\n\n.*Usage" ARGS --version extra)
nile_cli_test(bad.help_with_an_extra_argument EXIT 2 STDOUT "^$"
  STDERR "^nile: error: The following argument was not expected: extra\n\n.*Usage" ARGS --help extra)
nile_cli_test(bad.command_help_with_an_extra_argument EXIT 2 STDOUT "^$"
  STDERR "^nile: error: The following argument was not expected: extra\n\n.*Usage: nile matrices" ARGS matrices --help extra)
