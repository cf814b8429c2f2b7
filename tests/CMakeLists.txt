foreach(module core nn agent limits robot robot/go1 task train eval app)
  string(REPLACE "/" "_" suite ${module})
  aprl_add_test_suite(aprl_${suite}_tests ${module})
endforeach()
# The command-line tests run the built binary.
if(TARGET aprl_app_tests)
  target_compile_definitions(aprl_app_tests PRIVATE APRL_BINARY="$<TARGET_FILE:aprl>")
  add_dependencies(aprl_app_tests aprl)
endif()
