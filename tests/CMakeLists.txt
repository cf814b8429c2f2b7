foreach(module core nn agent limits robot task train eval app)
  aprl_add_test_suite(aprl_${module}_tests ${module})
endforeach()
# The command-line tests run the built binary.
if(TARGET aprl_app_tests)
  target_compile_definitions(aprl_app_tests PRIVATE APRL_BINARY="$<TARGET_FILE:aprl>")
  add_dependencies(aprl_app_tests aprl)
endif()
