# Google Benchmark suite: every figure is read as a ratio against OCCT measured in the same
# run (scripts/bench). Built with the project so that it keeps compiling; never a test.
find_package(benchmark REQUIRED)
add_executable(bench_bezier bench_bezier.cpp)
target_link_libraries(bench_bezier PRIVATE castel::kernel castel::occt benchmark::benchmark castel_warnings)

# Continuity analysis against OCCT reading the real files; $CASTEL_REAL_DATA at run time, else
# the folder found here (as tests/CMakeLists.txt: the cache variable, else ../shared/data/real).
add_executable(bench_analysis bench_analysis.cpp)
target_link_libraries(bench_analysis PRIVATE castel::kernel castel::occt benchmark::benchmark castel_warnings)
set(_castel_bench_real "${CASTEL_REAL_DATA}")
if(NOT _castel_bench_real)
  get_filename_component(_castel_bench_real ${PROJECT_SOURCE_DIR}/../shared/data/real REALPATH)
endif()
target_compile_definitions(bench_analysis PRIVATE CASTEL_REAL_DATA_DEFAULT="${_castel_bench_real}")

# Tessellation against GCPnts_TangentialDeflection and GCPnts_QuasiUniformDeflection on the
# real files' B-spline edges; the same folder of real files.
add_executable(bench_tessellation bench_tessellation.cpp)
target_link_libraries(bench_tessellation PRIVATE castel::kernel castel::occt TKGeomBase benchmark::benchmark castel_warnings)
target_compile_definitions(bench_tessellation PRIVATE CASTEL_REAL_DATA_DEFAULT="${_castel_bench_real}")

# Evaluation against OCCT, SISL (Debian's libsisl-dev: the static /usr/lib/libsisl.a) and
# Boost.Math's cardinal_cubic_b_spline (header-only).
find_library(CASTEL_SISL_LIBRARY NAMES sisl REQUIRED)
add_executable(bench_evaluation bench_evaluation.cpp)
target_link_libraries(bench_evaluation PRIVATE castel::kernel castel::occt ${CASTEL_SISL_LIBRARY} m
                      benchmark::benchmark castel_warnings)

# Continuity (LocalAnalysis_CurveContinuity, TKGeomAlgo), interpolation (GeomAPI_Interpolate,
# TKGeomAlgo) and Bézier decomposition (GeomConvert_BSplineCurveToBezierCurve, TKGeomBase)
# against OCCT on generated curves; castel::occt links both toolkits.
add_executable(bench_operations bench_operations.cpp)
target_link_libraries(bench_operations PRIVATE castel::kernel castel::occt TKGeomBase TKGeomAlgo
                      benchmark::benchmark castel_warnings)
