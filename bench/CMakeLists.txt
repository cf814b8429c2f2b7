# One Google Benchmark program per bench/*_bench.cc.
find_package(benchmark REQUIRED)
file(GLOB APRL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
# gemm_bench times kernel libraries rather than aprl, and aprl_core's EIGEN_DONT_PARALLELIZE would take away
# Eigen's 2-thread products: it is built below without aprl_core.
list(REMOVE_ITEM APRL_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gemm_bench.cc)
foreach(source ${APRL_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE aprl_core benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()

add_executable(gemm_bench gemm_bench.cc)
target_link_libraries(gemm_bench PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX benchmark::benchmark)
# aprl_core's stack limit, so that Eigen's products are packed as the project's are.
target_compile_definitions(gemm_bench PRIVATE EIGEN_STACK_ALLOCATION_LIMIT=1048576)
set_target_properties(gemm_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Each other kernel library is optional: its benchmarks are compiled only where it is found
# (Debian: libopenblas-dev, libxsmm-dev, libdnnl-dev).
set(APRL_GEMM_KERNELS Eigen)
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OPENBLAS QUIET IMPORTED_TARGET openblas)
  pkg_check_modules(LIBXSMM QUIET IMPORTED_TARGET libxsmm)
endif()
if(OPENBLAS_FOUND)
  target_link_libraries(gemm_bench PRIVATE PkgConfig::OPENBLAS)
  target_compile_definitions(gemm_bench PRIVATE APRL_HAVE_OPENBLAS)
  list(APPEND APRL_GEMM_KERNELS OpenBLAS)
endif()
# libxsmm's static library calls sgemm_ for the products it does not JIT: OpenBLAS's where that is linked,
# libxsmmnoblas's stubs otherwise. Those must come after libxsmm on the link line (libxsmmnoblas.pc lists them
# before it), and CMake would move an imported target's libraries behind them: libxsmm's go in as a plain list.
if(LIBXSMM_FOUND)
  find_library(LIBXSMMNOBLAS_LIBRARY xsmmnoblas HINTS ${LIBXSMM_LIBRARY_DIRS})
endif()
if(LIBXSMM_FOUND AND (OPENBLAS_FOUND OR LIBXSMMNOBLAS_LIBRARY))
  target_include_directories(gemm_bench PRIVATE ${LIBXSMM_INCLUDE_DIRS})
  if(OPENBLAS_FOUND)
    target_link_libraries(gemm_bench PRIVATE ${LIBXSMM_LINK_LIBRARIES} PkgConfig::OPENBLAS)
  else()
    target_link_libraries(gemm_bench PRIVATE ${LIBXSMM_LINK_LIBRARIES} ${LIBXSMMNOBLAS_LIBRARY})
  endif()
  target_compile_definitions(gemm_bench PRIVATE APRL_HAVE_LIBXSMM)
  list(APPEND APRL_GEMM_KERNELS libxsmm)
endif()
find_package(dnnl CONFIG QUIET)
if(dnnl_FOUND)
  target_link_libraries(gemm_bench PRIVATE DNNL::dnnl)
  target_compile_definitions(gemm_bench PRIVATE APRL_HAVE_DNNL)
  list(APPEND APRL_GEMM_KERNELS oneDNN)
endif()
message(STATUS "gemm_bench kernels: ${APRL_GEMM_KERNELS}")
