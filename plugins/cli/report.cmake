# The continuity table and the HTML report, compiled once for everything that shows them:
# the castel tool, the DRAW plugin (the table only; a static library brings in only the
# objects used) and the tests that check them (test_html_report, test_draw).
find_package(fmt REQUIRED)
set(_report ${PROJECT_SOURCE_DIR}/plugins/cli/src)
add_library(castel_cli_report STATIC ${_report}/document_continuity.cpp ${_report}/continuity_text.cpp
            ${_report}/html_report.cpp ${_report}/svg_drawing.cpp)
set_target_properties(castel_cli_report PROPERTIES POSITION_INDEPENDENT_CODE ON)  # in libcastel_draw.so
target_include_directories(castel_cli_report PUBLIC ${_report})
target_link_libraries(castel_cli_report PUBLIC castel::kernel castel::json PRIVATE fmt::fmt castel_warnings)
