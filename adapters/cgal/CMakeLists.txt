# castel::cgal: an exact reference evaluator over CGAL's exact rationals, for measuring the
# kernel's accuracy. CGAL stays private to src/exact_bezier.cpp; the public header only
# exposes castel types and doubles.
# A Debug build of castel is deliberate; CGAL need not warn about it.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE CACHE INTERNAL "")  # read at top level
find_package(CGAL 5.5 REQUIRED COMPONENTS Core)
castel_add_library(cgal src/exact_bezier.cpp src/exact_bspline.cpp src/exact_features.cpp)
target_link_libraries(castel_cgal PUBLIC castel::kernel PRIVATE CGAL::CGAL CGAL::CGAL_Core)

