foreach(module core nn agent limits robot task train eval app)
  aprl_add_test_suite(aprl_${module}_tests ${module})
endforeach()
