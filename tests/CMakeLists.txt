# One Boost.Test executable per module: tests/test_<module>.cpp.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

file(GLOB CASTEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${CASTEL_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_cgal_" AND NOT TARGET castel_cgal)
    continue()  # CASTEL_WITH_CGAL is off
  endif()
  if(name MATCHES "^test_occt_" AND NOT TARGET castel_occt)
    continue()  # CASTEL_WITH_OCCT is off
  endif()
  if(name STREQUAL "test_cli" AND NOT TARGET castel)
    continue()  # CASTEL_BUILD_CLI is off
  endif()
  add_executable(${name} ${src})
  if(name MATCHES "^test_cgal_")
    target_link_libraries(${name} PRIVATE castel::cgal)
  endif()
  if(name MATCHES "^test_occt_")
    # OCCT's own fitting (GeomAPI_PointsToBSpline) is the tests' peer: TKGeomAlgo.
    target_link_libraries(${name} PRIVATE castel::occt TKGeomBase TKGeomAlgo)
  endif()
  target_link_libraries(${name} PRIVATE castel::kernel castel::json Boost::unit_test_framework
                        castel_warnings)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                             CASTEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} --log_level=message)
endforeach()

# The command-line tests run the castel binary itself.
if(TARGET castel AND TARGET test_cli)
  find_package(nlohmann_json 3 REQUIRED)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli_tmp/.json)
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE CASTEL_CLI="$<TARGET_FILE:castel>"
                             CASTEL_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/cli_tmp")
  # With the OCCT adapter, the tests read STEP, IGES and BREP files and explore them with
  # OCCT itself to check what castel prints.
  if(TARGET castel_occt)
    target_link_libraries(test_cli PRIVATE castel::occt)
    target_compile_definitions(test_cli PRIVATE CASTEL_TEST_WITH_OCCT=1)
  else()
    target_compile_definitions(test_cli PRIVATE CASTEL_TEST_WITH_OCCT=0)
  endif()
  add_dependencies(test_cli castel)
endif()

# find_package(castel) from an installed tree, as another project would use it.
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check.cmake)
