# The Python module `nile` (docs/PYTHON.md): one extension file, nile.<abi>.so, for Debian's
# /usr/bin/python3, whose numpy comes from Debian (another python3 on PATH may lack it), built
# whenever pybind11 and that Python's headers are found and nile is the top-level project (with
# its tests and examples or without). Sanitized builds leave it out by default: an extension built
# with ASan or TSan cannot be loaded into an interpreter built without. As a subproject, nile
# searches for no Python unless NILE_BUILD_PYTHON asks for the module.
set(nile_python_default OFF)
if(PROJECT_IS_TOP_LEVEL OR NILE_BUILD_PYTHON)
  set(NILE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the nile module is built for")
  set(Python_EXECUTABLE ${NILE_PYTHON_EXECUTABLE})
  find_package(Python 3.6 QUIET COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON) # the Python found above, not pybind11's own search
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(pybind11_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set(nile_python_default ON)
  endif()
endif()
option(NILE_BUILD_PYTHON "Build the Python module nile (pybind11, numpy)" ${nile_python_default})
if(NOT NILE_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "NILE_BUILD_PYTHON needs pybind11 and the headers of ${NILE_PYTHON_EXECUTABLE} "
                      "(Debian: pybind11-dev python3-dev)")
endif()

# NO_EXTRAS: no link-time optimisation (minutes on two cores for no gain in a module that spends
# its time in the sampler) and no stripping; symbols stay hidden as pybind11 wants.
pybind11_add_module(nile_python MODULE NO_EXTRAS ${CMAKE_CURRENT_LIST_DIR}/nile_module.cpp)
set_target_properties(nile_python PROPERTIES
  OUTPUT_NAME nile
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(nile_python PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../cli) # sampling.hpp
target_link_libraries(nile_python PRIVATE nile::runtime nile_warnings)
# The runtime goes into a shared object.
set_target_properties(nile_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed where that Python looks: its platform library folder, relative to the prefix it
# belongs to. Debian's python3 puts what is installed locally in /usr/local/lib/python3.X/
# dist-packages (relative: lib/python3.X/dist-packages, so the default prefix /usr/local is found);
# other Pythons in lib/python3.X/site-packages under their own prefix.
execute_process(COMMAND ${NILE_PYTHON_EXECUTABLE} -c [[
import os, sys, sysconfig
p = sysconfig.get_path('platlib')
print(os.path.relpath(p, '/usr/local' if p.startswith('/usr/local/') else sys.exec_prefix))
]]
  OUTPUT_VARIABLE nile_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(NORMAL_PATH nile_python_platlib)
set(NILE_PYTHON_INSTALL_DIR ${nile_python_platlib} CACHE STRING "Where the nile module is installed, relative to the prefix")
if(NILE_INSTALL)
  install(TARGETS nile_python LIBRARY DESTINATION ${NILE_PYTHON_INSTALL_DIR})
endif()
