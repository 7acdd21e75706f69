# castel::cgal: an exact reference evaluator over CGAL's exact rationals, for measuring the
# kernel's accuracy. CGAL stays private to src/exact_bezier.cpp; the public header only
# exposes castel types and doubles.
find_package(CGAL 5.5 REQUIRED COMPONENTS Core)
add_library(castel_cgal src/exact_bezier.cpp)
add_library(castel::cgal ALIAS castel_cgal)
set_target_properties(castel_cgal PROPERTIES EXPORT_NAME cgal OUTPUT_NAME castel_cgal
                                             POSITION_INDEPENDENT_CODE ON)
target_include_directories(castel_cgal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(castel_cgal PUBLIC castel::kernel
                      PRIVATE CGAL::CGAL CGAL::CGAL_Core $<BUILD_INTERFACE:castel_warnings>)

install(TARGETS castel_cgal EXPORT castelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/castel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
