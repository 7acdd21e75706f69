# castel::occt converts castel curves to and from OpenCASCADE (OCCT 7.6.3, Debian package).
# OCCT's CMake package matches its version exactly and its targets carry no include
# directories (see the team notes, occt-cgal.md §0): both are handled here.
find_package(OpenCASCADE 7.6.3 REQUIRED COMPONENTS FoundationClasses ModelingData
             ModelingAlgorithms Visualization ApplicationFramework DataExchange)
file(GLOB CASTEL_OCCT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
castel_add_library(occt ${CASTEL_OCCT_SOURCES})
# The public header includes OCCT headers: SYSTEM, so that their warnings never count.
target_include_directories(castel_occt SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
# Geom_* (TKG3d), Geom2d_* (TKG2d), gp/TColgp (TKMath), Standard_Failure (TKernel),
# GeomConvert (TKGeomBase), edges and BREP files (TKBRep, TKTopAlgo), healing (TKShHealing),
# STEP and IGES (TKXSBase, TKSTEPBase, TKSTEP, TKIGES). Listed one by one: Debian links
# --as-needed.
target_link_libraries(castel_occt PUBLIC castel::kernel TKernel TKMath TKG2d TKG3d TKGeomBase
                      TKGeomAlgo TKBRep TKTopAlgo TKShHealing TKXSBase TKSTEPBase TKSTEP TKIGES)

