# The CUDA example, tests and benchmark (docs/GPU.md). nvcc is run directly, with exactly the flags
# a user needs,
#   nvcc -std=c++20 --expt-relaxed-constexpr --extended-lambda -I<nile>/include
# rather than through CMake's CUDA language, which adds its own (-O3 -DNDEBUG, --generate-code for
# CMAKE_CUDA_ARCHITECTURES, -x cu): so building them is the compile-only test of that promise. A
# command adds -I for the program's own headers, -MD -MF for the build's dependency tracking and,
# for the programs that run, NILE_CUDA_ARCH (empty: nvcc's default code, which a newer GPU runs by
# compiling its PTX as it loads the program).

find_program(NILE_NVCC nvcc PATHS /usr/local/cuda/bin DOC "nvcc, for the CUDA example, tests and benchmark")
if(NILE_NVCC AND PROJECT_IS_TOP_LEVEL)
  set(nile_cuda_default ON)
else()
  set(nile_cuda_default OFF)
endif()
option(NILE_BUILD_CUDA "Build the CUDA example, tests and benchmark (default: on where nvcc is found, in a top-level build)"
       ${nile_cuda_default})
set(NILE_CUDA_ARCH "" CACHE STRING "nvcc flags choosing the GPU code of the CUDA programs that run, e.g. -arch=native")

if(NILE_BUILD_CUDA AND NOT NILE_NVCC)
  message(FATAL_ERROR "nile: NILE_BUILD_CUDA is on but no nvcc was found: set NILE_NVCC to its path")
elseif(NOT NILE_BUILD_CUDA)
  message(STATUS "nile: the CUDA example, tests and benchmark are skipped (no nvcc found, or NILE_BUILD_CUDA=OFF)")
  return()
endif()

get_filename_component(nile_cuda_root ${NILE_NVCC} DIRECTORY)
find_library(NILE_CUDART_STATIC cudart_static HINTS ${nile_cuda_root}/../lib64 ${nile_cuda_root}/../targets/x86_64-linux/lib
             DOC "the CUDA runtime, for test programs that the project's compiler links")
separate_arguments(nile_cuda_arch UNIX_COMMAND "${NILE_CUDA_ARCH}")
set(nile_nvcc_flags -std=c++20 --expt-relaxed-constexpr --extended-lambda -I${PROJECT_SOURCE_DIR}/include)
list(JOIN nile_nvcc_flags " " nile_nvcc_flags_text)
message(STATUS "nile: CUDA programs built by ${NILE_NVCC} ${nile_nvcc_flags_text} ${NILE_CUDA_ARCH}")

# nile_nvcc(<output> SOURCE <file.cu> [OBJECT] [INCLUDES <dir>...] [FLAGS <flag>...] [DEPENDS <file or target>...])
#   <output>, a program (an object with OBJECT), built by nvcc from SOURCE with the flags above.
function(nile_nvcc output)
  cmake_parse_arguments(PARSE_ARGV 1 arg "OBJECT" "SOURCE" "INCLUDES;FLAGS;DEPENDS")
  get_filename_component(source ${arg_SOURCE} ABSOLUTE)
  set(includes "")
  foreach(dir IN LISTS arg_INCLUDES)
    list(APPEND includes -I${dir})
  endforeach()
  set(mode "")
  if(arg_OBJECT)
    set(mode -c)
  endif()
  add_custom_command(OUTPUT ${output}
    COMMAND ${NILE_NVCC} ${nile_nvcc_flags} ${includes} ${arg_FLAGS} ${mode} ${source} -o ${output} -MD -MF ${output}.d
    DEPFILE ${output}.d
    DEPENDS ${source} ${arg_DEPENDS}
    COMMENT "nvcc ${arg_SOURCE}"
    VERBATIM)
endfunction()
