# One Boost.Test executable per module: tests/test_<module>.cpp.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

file(GLOB CASTEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${CASTEL_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE castel::kernel castel::json Boost::unit_test_framework
                        castel_warnings)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                             CASTEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} --log_level=message)
endforeach()
