cmake_minimum_required(VERSION 3.25)
project(castel VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "A C++20 curve kernel for CAD: Bezier, Hermite, Lagrange, B-spline and NURBS curves")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Release or Debug" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CASTEL_BUILD_TESTS "Build the Boost.Test suites" ON)
option(CASTEL_BUILD_CLI "Build the castel command-line tool" ON)
option(CASTEL_WARNINGS_AS_ERRORS "Treat warnings in project code as errors" OFF)
option(CASTEL_WITH_CGAL "Build the CGAL exact-reference adapter" ON)
option(CASTEL_WITH_OCCT "Build the OpenCASCADE adapter" ON)
option(CASTEL_BUILD_BENCH "Build the benchmarks (needs the OCCT adapter)" ON)
option(CASTEL_BUILD_FUZZ "Build the libFuzzer targets (clang, its own build directory: scripts/fuzz)" OFF)
# The DRAW plugin (plugins/draw): on by default where OCCT's Test Harness is installed
# (Debian's occt-draw names DRAWEXE occt-draw-7.6; libocct-draw-dev has the headers).
find_program(CASTEL_DRAWEXE NAMES DRAWEXE occt-draw-7.6 occt-draw DOC "OCCT's DRAW Test Harness")
find_path(CASTEL_DRAW_INCLUDE_DIR Draw_PluginMacro.hxx PATH_SUFFIXES opencascade)
if(CASTEL_WITH_OCCT AND CASTEL_DRAWEXE AND CASTEL_DRAW_INCLUDE_DIR)
  set(_castel_draw_default ON)
else()
  set(_castel_draw_default OFF)
endif()
option(CASTEL_BUILD_DRAW "Build the OCCT DRAW plugin (needs the OCCT adapter, DRAWEXE and the Draw headers)"
       ${_castel_draw_default})

# AddressSanitizer and UndefinedBehaviorSanitizer over everything castel builds (the tests'
# second build in scripts/test). OCCT, CGAL and Boost stay uninstrumented; -O1 and line
# tables keep the build and the stack traces affordable. Any UB report fails the test.
option(CASTEL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(CASTEL_SANITIZE)
  # GCC 12 warns of uninitialized reads inside std::function and std::regex under the
  # sanitizers' instrumentation, falsely; the normal build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1
                      -Wno-maybe-uninitialized)
  # Not position-independent: UBSan's check data hold millions of pointers, which in a PIE
  # are as many relative relocations to apply at every start (53 MB of them in castel: half
  # a second a process, most of test_cli's time under the sanitizers).
  add_link_options(-fsanitize=address,undefined -no-pie)
endif()

# Warnings for project code only; third-party headers come in as SYSTEM.
add_library(castel_warnings INTERFACE)
target_compile_options(castel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${CASTEL_WARNINGS_AS_ERRORS}>:-Werror>)

include(GNUInstallDirs)
include(cmake/castel_library.cmake)

add_subdirectory(kernel)
add_subdirectory(adapters/json)
if(CASTEL_WITH_CGAL)
  add_subdirectory(adapters/cgal)
endif()
if(CASTEL_WITH_OCCT)
  add_subdirectory(adapters/occt)
endif()
if(CASTEL_BUILD_CLI OR CASTEL_BUILD_DRAW)
  include(plugins/cli/report.cmake)
endif()
if(CASTEL_BUILD_CLI)
  add_subdirectory(plugins/cli)
endif()
if(CASTEL_BUILD_DRAW)
  add_subdirectory(plugins/draw)
endif()
if(CASTEL_BUILD_BENCH AND CASTEL_WITH_OCCT)
  add_subdirectory(bench)
endif()
if(CASTEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets' corpus replays (ctest fuzz_replay_*) with tests; libFuzzer targets with CASTEL_BUILD_FUZZ.
if(CASTEL_BUILD_TESTS OR CASTEL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# find_package(castel) for other projects: castel::kernel, castel::json, castel::occt, castel::cgal.
include(CMakePackageConfigHelpers)
install(TARGETS castel_warnings EXPORT castelTargets)
install(EXPORT castelTargets NAMESPACE castel:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/castel)
configure_package_config_file(cmake/castelConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/castelConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/castel)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/castelConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/castelConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/castelConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/castel)
