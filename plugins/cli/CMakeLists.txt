# The castel command-line tool. STEP, IGES and BREP files need the OCCT adapter; without it
# the tool reads and writes curve documents only (model_input.cpp is left out). `verify`
# needs both the OCCT and the CGAL adapters (command_verify.cpp).
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)  # batch runs of analyze (Debian's libtbb-dev)

file(GLOB CASTEL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The report's sources are castel_cli_report (report.cmake).
list(FILTER CASTEL_CLI_SOURCES EXCLUDE REGEX "(document_continuity|continuity_text|html_report|svg_drawing)\\.cpp$")
if(NOT TARGET castel_occt)
  list(FILTER CASTEL_CLI_SOURCES EXCLUDE REGEX "(model_input|model_json|command_read_model)\\.cpp$")
endif()
if(NOT (TARGET castel_occt AND TARGET castel_cgal))
  list(FILTER CASTEL_CLI_SOURCES EXCLUDE REGEX "command_verify\\.cpp$")
endif()
# The bundled car-body sample's generator, compiled once for the tool and test_samples.
list(FILTER CASTEL_CLI_SOURCES EXCLUDE REGEX "carbody_sample\\.cpp$")
add_library(castel_cli_sample STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/carbody_sample.cpp)
target_include_directories(castel_cli_sample PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(castel_cli_sample PUBLIC castel::kernel castel::json PRIVATE castel_warnings)
add_executable(castel ${CASTEL_CLI_SOURCES})
target_link_libraries(castel PRIVATE castel_cli_report castel_cli_sample castel::kernel castel::json CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json TBB::tbb castel_warnings)
# CLI11 (header only) is seconds of every command's compile; parsed once here.
target_precompile_headers(castel PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h> <algorithm>
                          <cmath> <filesystem> <iostream> <optional> <string> <vector>)
if(CASTEL_SANITIZE)
  # The commands' own code at -O0 under the sanitizers: a third less instrumented compile
  # (CI builds everything twice); the work they start is the libraries', at -O1.
  target_compile_options(castel PRIVATE -O0)
endif()
# `analyze` with no FILE analyses the bundled sample.
target_compile_definitions(castel PRIVATE CASTEL_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/data/samples")
if(TARGET castel_occt)
  target_link_libraries(castel PRIVATE castel::occt)
  target_compile_definitions(castel PRIVATE CASTEL_CLI_WITH_OCCT=1)
else()
  target_compile_definitions(castel PRIVATE CASTEL_CLI_WITH_OCCT=0)
endif()
if(TARGET castel_occt AND TARGET castel_cgal)
  target_link_libraries(castel PRIVATE castel::cgal)
  target_compile_definitions(castel PRIVATE CASTEL_CLI_WITH_VERIFY=1)
else()
  target_compile_definitions(castel PRIVATE CASTEL_CLI_WITH_VERIFY=0)
endif()
install(TARGETS castel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
