cmake_minimum_required(VERSION 3.25)
project(aprl LANGUAGES CXX)

# Users build from source, and the network layers are only fast with the machine's own vector units.
option(APRL_NATIVE "Build with -march=native (turn off for portable binaries)" ON)
option(APRL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(APRL_BUILD_BENCH "Build the Google Benchmark programs" ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
# Offscreen rendering for `aprl render` and training clips (Debian's libosmesa6-dev: software OpenGL).
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(APRL_NATIVE)
  add_compile_options(-march=native)
endif()

# The core library: every module below app/.
file(GLOB_RECURSE APRL_CORE_SOURCES CONFIGURE_DEPENDS src/aprl/*.cc)
list(FILTER APRL_CORE_SOURCES EXCLUDE REGEX "/src/aprl/app/")
add_library(aprl_core STATIC ${APRL_CORE_SOURCES})
target_include_directories(aprl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(aprl_core PUBLIC
  APRL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  EIGEN_DONT_PARALLELIZE  # we parallelise across the critic ensemble, not inside products
  # Products of our sizes (up to 256 x 256 x 256) then pack into stack buffers instead of the heap, so an
  # update allocates nothing (perf_notes.md, lesson 1).
  EIGEN_STACK_ALLOCATION_LIMIT=1048576)
target_include_directories(aprl_core PRIVATE ${OSMESA_INCLUDE_DIR})
# Eigen's headers are most of a translation unit's compile time: parsed once, the build takes ~40 % less.
target_precompile_headers(aprl_core PRIVATE <Eigen/Dense> <string> <vector> <memory>)
target_link_libraries(aprl_core PUBLIC
  Eigen3::Eigen mujoco::mujoco tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX Threads::Threads ${OSMESA_LIBRARY})

# oneDNN's matmul, for the agent.matmul kernels onednn and onednn_bf16 (Debian's libdnnl-dev, installed by
# scripts/install_deps.sh); a build without it runs Eigen's products only and says so when asked for more.
find_package(dnnl CONFIG QUIET)
if(dnnl_FOUND)
  target_link_libraries(aprl_core PUBLIC DNNL::dnnl)
  target_compile_definitions(aprl_core PUBLIC APRL_HAVE_DNNL)
  message(STATUS "aprl: oneDNN ${dnnl_VERSION} found, agent.matmul may name it")
else()
  message(STATUS "aprl: no oneDNN (libdnnl-dev): agent.matmul = eigen only")
endif()

file(GLOB APRL_APP_SOURCES CONFIGURE_DEPENDS src/aprl/app/*.cc)
add_executable(aprl ${APRL_APP_SOURCES})
target_link_libraries(aprl PRIVATE aprl_core CLI11::CLI11)
target_precompile_headers(aprl REUSE_FROM aprl_core)
set_target_properties(aprl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(APRL_BUILD_TESTS)
  enable_testing()
  include(cmake/aprl_test.cmake)
  add_subdirectory(tests)
endif()
if(APRL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
