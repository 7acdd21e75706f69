# The castel command-line tool.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB CASTEL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(castel ${CASTEL_CLI_SOURCES})
target_link_libraries(castel PRIVATE castel::kernel castel::json CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json castel_warnings)
install(TARGETS castel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
