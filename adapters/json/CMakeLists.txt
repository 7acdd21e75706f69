# castel::json reads and writes the curve document of DESIGN.md with nlohmann_json.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB CASTEL_JSON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(castel_json ${CASTEL_JSON_SOURCES})
add_library(castel::json ALIAS castel_json)
set_target_properties(castel_json PROPERTIES EXPORT_NAME json OUTPUT_NAME castel_json
                                             POSITION_INDEPENDENT_CODE ON)
target_include_directories(castel_json PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(castel_json PUBLIC castel::kernel PRIVATE nlohmann_json::nlohmann_json
                      $<BUILD_INTERFACE:castel_warnings>)

install(TARGETS castel_json EXPORT castelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/castel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
