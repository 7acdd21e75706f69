# One Boost.Test executable per module: tests/test_<module>.cpp.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# The team's real STEP and IGES files (../shared/data/real beside the project). A fresh clone
# elsewhere finds them beside the repository it was cloned from; CASTEL_REAL_DATA (cache or
# environment) names them directly. Without them the tests that read them are skipped, and
# say so.
set(CASTEL_REAL_DATA "$ENV{CASTEL_REAL_DATA}" CACHE PATH "folder of the team's real STEP/IGES files")
if(NOT CASTEL_REAL_DATA)
  set(_candidates ${PROJECT_SOURCE_DIR}/../shared/data/real)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} config --get remote.origin.url
                    OUTPUT_VARIABLE _origin OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_origin AND IS_DIRECTORY "${_origin}")
      list(APPEND _candidates ${_origin}/../shared/data/real)
    endif()
  endif()
  foreach(dir ${_candidates})
    if(IS_DIRECTORY ${dir} AND NOT CASTEL_REAL_DATA)
      get_filename_component(CASTEL_REAL_DATA ${dir} REALPATH)
    endif()
  endforeach()
endif()
if(CASTEL_REAL_DATA)
  message(STATUS "castel: real STEP/IGES files in ${CASTEL_REAL_DATA}")
else()
  message(WARNING "castel: the team's real STEP/IGES files were not found (../shared/data/real); "
                  "the tests that read them are skipped. Set CASTEL_REAL_DATA to their folder.")
endif()

# Every suite's main (main.cpp), compiled once, and the precompiled header every suite
# reuses: Boost.Test's header alone is seconds of each suite's compile, twice over in CI
# (the normal and the sanitizer builds). A suite with other compile options than these
# would make GCC refuse the header, an error under -Werror (-Winvalid-pch), not a slow build.
add_library(castel_test_main STATIC main.cpp)
# Under the sanitizers the suites' own code is built at -O0, half the instrumented compile
# (CI builds everything twice); the code they check is the libraries' (at -O1) or castel's
# processes. The suites whose own code is the heavy part (dense sampling of the truth,
# long double references, OCCT explorations) stay at -O1, without the shared header.
set(CASTEL_TESTS_AT_O1 test_occt_model test_occt_tessellation test_fitting test_occt_continuity
    test_occt_real_files test_numerical_edges)
if(CASTEL_SANITIZE)
  target_compile_options(castel_test_main PRIVATE -O0)
endif()
target_link_libraries(castel_test_main PUBLIC Boost::unit_test_framework PRIVATE castel_warnings)
target_compile_definitions(castel_test_main PUBLIC BOOST_TEST_DYN_LINK)
target_precompile_headers(castel_test_main PRIVATE <boost/test/unit_test.hpp>
                          <algorithm> <array> <cmath> <cstddef> <filesystem> <fstream> <random>
                          <sstream> <string> <vector>)

# GCC 12 gives a false -Wmaybe-uninitialized inside boost::function for this file's
# precondition decorator when Boost.Test comes precompiled (in /usr/include, not this file).
set_source_files_properties(test_occt_real_files.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

file(GLOB CASTEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${CASTEL_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_cgal_" AND NOT TARGET castel_cgal)
    continue()  # CASTEL_WITH_CGAL is off
  endif()
  if(name MATCHES "^test_occt_" AND NOT TARGET castel_occt)
    continue()  # CASTEL_WITH_OCCT is off
  endif()
  if((name STREQUAL "test_cli" OR name STREQUAL "test_html_report" OR name STREQUAL "test_bad_inputs") AND NOT TARGET castel)
    continue()  # CASTEL_BUILD_CLI is off
  endif()
  if(name STREQUAL "test_draw" AND NOT TARGET castel_draw)
    continue()  # CASTEL_BUILD_DRAW is off
  endif()
  if(CASTEL_SANITIZE AND name MATCHES "^test_cgal_(bspline|features)$")
    # Not in the sanitizer build: their time is CGAL's exact arithmetic, instrumented at -O1
    # (over ten minutes together); the castel code they check runs under the sanitizers in
    # the other suites.
    continue()
  endif()
  add_executable(${name} ${src})
  if(name MATCHES "^test_cgal_")
    target_link_libraries(${name} PRIVATE castel::cgal)
  endif()
  if(name MATCHES "^test_occt_")
    # OCCT's own fitting (GeomAPI_PointsToBSpline) is the tests' peer: TKGeomAlgo.
    target_link_libraries(${name} PRIVATE castel::occt TKGeomBase TKGeomAlgo)
  endif()
  target_link_libraries(${name} PRIVATE castel::kernel castel::json castel_test_main castel_warnings)
  if(CASTEL_SANITIZE AND name IN_LIST CASTEL_TESTS_AT_O1)
    set_source_files_properties(${src} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  else()
    target_precompile_headers(${name} REUSE_FROM castel_test_main)
    if(CASTEL_SANITIZE)
      target_compile_options(${name} PRIVATE -O0)
    endif()
  endif()
  target_compile_definitions(${name} PRIVATE CASTEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             CASTEL_REAL_DATA="${CASTEL_REAL_DATA}")
  set(_castel_test_args --log_level=message)
  if(CASTEL_SANITIZE AND name STREQUAL "test_cli")
    # Left out under the sanitizers, for CI's time (test_cli is their longest suite):
    # `castel verify --random 40` and verify on three real files are CGAL's exact arithmetic
    # (290 s and 42 s under ASan); whether --jobs changes analyze's output (27 s) is not a
    # memory question, and the batch of every real file still runs. The README tour still
    # runs verify under the sanitizers.
    list(APPEND _castel_test_args "--run_test=!verify_passes_and_catches_a_perturbed_kernel:!verify_on_real_files:!analyze_jobs_do_not_change_the_output")
  endif()
  add_test(NAME ${name} COMMAND ${name} ${_castel_test_args})
endforeach()

# Links a test to the OCCT adapter where it is built, and says which in
# CASTEL_TEST_WITH_OCCT (1 or 0).
function(castel_test_with_occt target)
  if(TARGET castel_occt)
    target_link_libraries(${target} PRIVATE castel::occt)
  endif()
  target_compile_definitions(${target} PRIVATE CASTEL_TEST_WITH_OCCT=$<BOOL:$<TARGET_EXISTS:castel_occt>>)
endfunction()

# The bundled sample's test rebuilds it with the command-line tool's generator (its library
# where the tool is built) and reads its STEP and IGES files where the OCCT adapter is built.
if(TARGET test_samples)
  if(TARGET castel_cli_sample)
    target_link_libraries(test_samples PRIVATE castel_cli_sample)
  else()
    target_sources(test_samples PRIVATE ${PROJECT_SOURCE_DIR}/plugins/cli/src/carbody_sample.cpp)
    target_include_directories(test_samples PRIVATE ${PROJECT_SOURCE_DIR}/plugins/cli/src)
  endif()
  castel_test_with_occt(test_samples)
endif()

# The HTML report's test builds the page with the command-line tool's report library.
if(TARGET test_html_report)
  target_link_libraries(test_html_report PRIVATE castel_cli_report)
endif()

# The DRAW plugin's test runs DRAWEXE in batch mode through the build's castel-draw launcher
# and measures the same files with the library (and castel_cli_report's document_continuity.cpp).
if(TARGET test_draw)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/draw_tmp)
  target_link_libraries(test_draw PRIVATE castel_cli_report castel::occt)
  target_compile_definitions(test_draw PRIVATE CASTEL_DRAW_LAUNCHER="$<TARGET_FILE_DIR:castel_draw>/castel-draw"
                             CASTEL_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/draw_tmp"
                             CASTEL_TEST_DRAW_WITH_CGAL=$<BOOL:$<TARGET_EXISTS:castel_cgal>>)
  add_dependencies(test_draw castel_draw)
endif()

# The command-line tests run the castel binary itself.
if(TARGET castel AND TARGET test_cli)
  find_package(nlohmann_json 3 REQUIRED)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli_tmp/.json)
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE CASTEL_CLI="$<TARGET_FILE:castel>"
                             CASTEL_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/cli_tmp")
  # With the OCCT adapter, the tests read STEP, IGES and BREP files and explore them with
  # OCCT itself to check what castel prints.
  castel_test_with_occt(test_cli)
  if(TARGET castel_occt AND TARGET castel_cgal)  # castel verify is built
    target_compile_definitions(test_cli PRIVATE CASTEL_TEST_WITH_VERIFY=1)
  else()
    target_compile_definitions(test_cli PRIVATE CASTEL_TEST_WITH_VERIFY=0)
  endif()
  add_dependencies(test_cli castel)
endif()

# The bad-input corpus (tests/bad_inputs) runs the castel binary too, as test_cli does.
if(TARGET castel AND TARGET test_bad_inputs)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs_tmp)
  target_compile_definitions(test_bad_inputs PRIVATE CASTEL_CLI="$<TARGET_FILE:castel>"
                             CASTEL_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/bad_inputs_tmp"
                             CASTEL_TEST_WITH_OCCT=$<BOOL:$<TARGET_EXISTS:castel_occt>>)
  add_dependencies(test_bad_inputs castel)
endif()

# find_package(castel) from an installed tree, as another project would use it; not under
# the sanitizers, where an uninstrumented program would link the instrumented libraries.
if(NOT CASTEL_SANITIZE)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check.cmake)
endif()
