# What a spec may hold at most, through the tool (docs/SPEC_LANGUAGE.md, "Limits"): elements nest 16
# levels (capacity::nesting), a spec file holds 1 MiB. Past either, exit 1 with FILE:LINE:COL (or
# FILE:) and a message, never a crash or a read without end. The specs are written here, at
# configure time: 40,000 levels take 520 kB.
set(limits_dir ${CMAKE_CURRENT_BINARY_DIR}/limits)
file(MAKE_DIRECTORY ${limits_dir})
string(REPEAT "jg { order = " 40000 levels)
file(WRITE ${limits_dir}/deep_unbalanced.nile "sampler deep_unbalanced { dim 0 = ${levels}start")
string(REPEAT "jg { order = " 29999 levels)
string(REPEAT "; }" 29999 closing)
file(WRITE ${limits_dir}/deep_balanced.nile "sampler deep_balanced { dim 0 = ${levels}start${closing}; }\n")

# The 17th element is a capacity error at its name (column 35 + 13 · 16 after `sampler deep_... {
# dim 0 = `): the parsers stop there, rather than recurse 40,000 levels and overflow the stack.
# limits_options_COMMAND: what each command needs besides the spec file.
set(limits_options_check "")
set(limits_options_sample --width 1 --height 1)
set(limits_options_compile -o /dev/null)
foreach(command check sample compile)
  nile_cli_test(limits.${command}_nesting_too_deep EXIT 1 STDOUT "^$"
    STDERR "deep_unbalanced\\.nile:1:243: error: spec larger than the parser's capacity\n"
    ARGS ${command} ${limits_dir}/deep_unbalanced.nile ${limits_options_${command}})
  nile_cli_test(limits.${command}_balanced_nesting_too_deep EXIT 1 STDOUT "^$"
    STDERR "deep_balanced\\.nile:1:241: error: spec larger than the parser's capacity\n"
    ARGS ${command} ${limits_dir}/deep_balanced.nile ${limits_options_${command}})
endforeach()

# A spec file holds at most 1 MiB: a larger file, and a device that never ends, are one error
# without a position (read no further than the limit).
string(REPEAT "#" 1048576 comment)
file(WRITE ${limits_dir}/over_one_mib.nile "sampler big { dim 0 = start; }\n${comment}\n")
file(WRITE ${limits_dir}/one_mib.nile "sampler big { dim 0 = start; }\n")
file(SIZE ${limits_dir}/one_mib.nile spec_bytes)
math(EXPR fill "1048576 - ${spec_bytes} - 1")
string(REPEAT "#" ${fill} comment)
file(APPEND ${limits_dir}/one_mib.nile "${comment}\n")
nile_cli_test(limits.check_one_mib EXIT 0 STDOUT "one_mib\\.nile: ok\n$" ARGS check ${limits_dir}/one_mib.nile)
nile_cli_test(limits.check_over_one_mib EXIT 1 STDOUT "^$"
  STDERR "over_one_mib\\.nile: error: larger than 1 MiB, the most a spec file holds\n$"
  ARGS check ${limits_dir}/over_one_mib.nile)
foreach(command check sample compile)
  nile_cli_test(limits.${command}_dev_zero EXIT 1 STDOUT "^$" TIMEOUT 20
    STDERR "^/dev/zero: error: larger than 1 MiB, the most a spec file holds\n$"
    ARGS ${command} /dev/zero ${limits_options_${command}})
endforeach()
