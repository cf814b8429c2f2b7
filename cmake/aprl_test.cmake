# aprl_add_test_suite(NAME DIR): one GoogleTest program per tests/ sub-folder (mirroring src/aprl/DIR),
# built from every *_test.cc in it; each test case is registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

function(aprl_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cc)
  target_link_libraries(${name} PRIVATE aprl_core GTest::gtest GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # GoogleTest's and Eigen's headers, parsed once for every suite (halves a test file's compile time).
  get_property(pch_owner GLOBAL PROPERTY APRL_TEST_PCH_OWNER)
  if(pch_owner)
    target_precompile_headers(${name} REUSE_FROM ${pch_owner})
  else()
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense> <string> <vector>)
    set_property(GLOBAL PROPERTY APRL_TEST_PCH_OWNER ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
