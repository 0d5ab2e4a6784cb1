# Consumer tests ({fmt}'s find-package and add-subdirectory tests): project/ is built as a separate
# project against nile's installed package and against nile's sources, and its three samplers of one
# spec (C++, spec file through nile_add_sampler, loaded at run time) must agree. Each configures and
# builds a small project, so they hold one lock and use two build jobs.
set(consumer_dir ${CMAKE_CURRENT_BINARY_DIR})
set(consumer_prefix ${consumer_dir}/prefix)
get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(multi_config)
  set(consumer_config $<CONFIG>)
else()
  set(consumer_config ${CMAKE_BUILD_TYPE})
endif()

function(nile_consumer_test mode)
  add_test(NAME consumer.${mode}
    COMMAND ${CMAKE_COMMAND}
      -DMODE=${mode}
      -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
      -DWORK_DIR=${consumer_dir}/${mode}
      -DPREFIX=${consumer_prefix}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DNILE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      "-DGENERATOR=${CMAKE_GENERATOR}"
      -DCONFIG=${consumer_config}
      -DCXX=${CMAKE_CXX_COMPILER}
      "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
      "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(consumer.${mode} PROPERTIES
    LABELS consumer RESOURCE_LOCK nile_consumer TIMEOUT 600)
endfunction()

nile_consumer_test(subdirectory)
if(NILE_INSTALL)
  nile_consumer_test(install)
  set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP nile_installed)
  foreach(mode IN ITEMS package broken)
    nile_consumer_test(${mode})
    set_tests_properties(consumer.${mode} PROPERTIES FIXTURES_REQUIRED nile_installed)
  endforeach()
endif()
