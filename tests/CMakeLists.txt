foreach(module core nn agent limits robot robot/go1 task train eval app)
  string(REPLACE "/" "_" suite ${module})
  aprl_add_test_suite(aprl_${suite}_tests ${module})
endforeach()
# The command-line tests run the built binary.
if(TARGET aprl_app_tests)
  target_compile_definitions(aprl_app_tests PRIVATE APRL_BINARY="$<TARGET_FILE:aprl>")
  add_dependencies(aprl_app_tests aprl)
endif()

# The state decoder's fuzz target, built with clang's libFuzzer (Debian's clang and libclang-rt-14-dev);
# `make fuzz` runs it for a fixed time, CTest for a fixed number of inputs from a fixed seed.
find_program(APRL_CLANGXX NAMES clang++-14 clang++)
if(APRL_CLANGXX)
  set(fuzz_sources
    ${PROJECT_SOURCE_DIR}/src/aprl/robot/go1/link_crc.cc
    ${PROJECT_SOURCE_DIR}/src/aprl/robot/go1/packet_check.cc
    ${PROJECT_SOURCE_DIR}/src/aprl/robot/go1/low_state.cc
    ${PROJECT_SOURCE_DIR}/src/aprl/robot/go1/low_command.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/low_state_fuzzer.cc)
  set(fuzzer ${CMAKE_BINARY_DIR}/low_state_fuzzer)
  add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${APRL_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -I${PROJECT_SOURCE_DIR}/src ${fuzz_sources} -o ${fuzzer}
    DEPENDS ${fuzz_sources}
    COMMENT "Building the low-state fuzz target with clang")
  add_custom_target(build_low_state_fuzzer ALL DEPENDS ${fuzzer})
  add_test(NAME LowStateFuzzer.FixedRun COMMAND ${fuzzer} -seed=1 -runs=1000000 -max_len=1024)
else()
  message(WARNING "clang++ not found: the fuzz target is not built (scripts/install_deps.sh installs clang)")
endif()
