cmake_minimum_required(VERSION 3.25)
project(meshinv VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Monocular 3D object reconstruction by GAN inversion (MeshInversion) on CPUs")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The MeshLab plugin is a shared module that links our static libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(MESHINV_BUILD_TESTS "Build the test suite (doctest, run by ctest)" ON)
option(MESHINV_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
option(MESHINV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESHINV_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; not for CI)" OFF)
# -march=native and the sanitizers are PUBLIC options of our libraries (geometry/CMakeLists.txt),
# so that everything linking them (tools, tests, the plugin, find_package(meshinv) consumers)
# builds the same way: Eigen objects shared across an alignment mismatch corrupt the heap (seen:
# AVX-512 library, SSE2 caller), and a sanitized library needs the sanitizer runtime at link.
option(MESHINV_NATIVE "Optimise for this machine's CPU (-march=native)" ON)

include(GNUInstallDirs)
include(cmake/meshinv_warnings.cmake)


# OpenMesh before CGAL: CGAL's FindOpenMesh.cmake fails on Debian (docs/build-notes).
find_package(OpenMesh CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenImageIO REQUIRED)

if(MESHINV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESHINV_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(geometry)
add_subdirectory(core)
add_subdirectory(tools)
add_subdirectory(plugin)

# Where the tests make their scratch folders (tests/test_support.h).
set(MESHINV_TEST_SCRATCH_DIR ${PROJECT_BINARY_DIR}/tests/scratch)
if(MESHINV_BUILD_TESTS OR MESHINV_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)  # fixtures of the tests that the benchmarks use too
endif()
if(MESHINV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MESHINV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MESHINV_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Exported CMake package: find_package(meshinv) gives meshinv::geometry (and later meshinv::core).
include(CMakePackageConfigHelpers)
set(MESHINV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/meshinv)
install(EXPORT meshinvTargets NAMESPACE meshinv:: DESTINATION ${MESHINV_CMAKE_DIR})
configure_package_config_file(cmake/meshinvConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/meshinvConfig.cmake INSTALL_DESTINATION ${MESHINV_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/meshinvConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/meshinvConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/meshinvConfigVersion.cmake DESTINATION ${MESHINV_CMAKE_DIR})
