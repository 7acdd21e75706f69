# castel's commands in OCCT's DRAW Test Harness: libcastel_draw.so, loaded by `pload -castel`.
#
# pload reads a resource file: `pload -castel` reads the file `castel` in the folder that
# CSF_castelDefaults names, and loads lib<value>.so of its DEFAULT key through the dynamic
# loader (LD_LIBRARY_PATH). Both are generated here: `castel` beside the library, a
# `DrawPlugin` that adds the key CASTEL to OCCT's own (CSF_DrawPluginDefaults: `pload ALL
# CASTEL`), and `castel-draw`, which sets the variables and starts DRAWEXE.
if(NOT TARGET castel_occt)
  message(FATAL_ERROR "CASTEL_BUILD_DRAW needs the OCCT adapter: configure with -DCASTEL_WITH_OCCT=ON")
endif()
find_package(fmt REQUIRED)
find_package(OpenCASCADE 7.6.3 REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
             Visualization ApplicationFramework DataExchange Draw)

# The joint table is measured and printed as `castel analyze` does it: castel_cli_report's
# document_continuity.cpp and continuity_text.cpp (plugins/cli/report.cmake).
file(GLOB CASTEL_DRAW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(castel_draw SHARED ${CASTEL_DRAW_SOURCES})
target_include_directories(castel_draw SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
# Draw, DBRep, DrawTrSurf (TKDraw); BRepTools, BRep_Tool (TKBRep); projection (TKGeomAlgo).
target_link_libraries(castel_draw PRIVATE castel_cli_report castel::occt castel::kernel fmt::fmt castel_warnings TKDraw TKernel
                      TKMath TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo)
if(TARGET castel_cgal)  # castel_verify's exact part
  target_link_libraries(castel_draw PRIVATE castel::cgal)
  target_compile_definitions(castel_draw PRIVATE CASTEL_DRAW_WITH_CGAL=1)
else()
  target_compile_definitions(castel_draw PRIVATE CASTEL_DRAW_WITH_CGAL=0)
endif()
# The resource file's value is the library's name without lib and .so.
set_target_properties(castel_draw PROPERTIES OUTPUT_NAME castel_draw PREFIX "lib")

set(CASTEL_DRAW_LIBRARY castel_draw)
configure_file(castel.in ${CMAKE_CURRENT_BINARY_DIR}/castel @ONLY)
find_file(CASTEL_OCCT_DRAW_PLUGIN DrawPlugin PATHS /usr/share/opencascade/resources/DrawResources
          ${OpenCASCADE_INSTALL_PREFIX}/share/opencascade/resources/DrawResources NO_DEFAULT_PATH)
if(CASTEL_OCCT_DRAW_PLUGIN)
  file(READ ${CASTEL_OCCT_DRAW_PLUGIN} _occt_plugins)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/DrawPlugin
       "${_occt_plugins}\n! castel (plugins/draw): pload CASTEL, or pload castel\n"
       "CASTEL             : castel_draw\ncastel             : castel_draw\n")
endif()
set(CASTEL_DRAW_RESOURCES ${CMAKE_CURRENT_BINARY_DIR})
set(CASTEL_DRAW_LIBRARY_DIR ${CMAKE_CURRENT_BINARY_DIR})
configure_file(castel-draw.in ${CMAKE_CURRENT_BINARY_DIR}/castel-draw @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

install(TARGETS castel_draw LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/castel DESTINATION ${CMAKE_INSTALL_DATADIR}/castel/draw)
set(CASTEL_DRAW_RESOURCES ${CMAKE_INSTALL_FULL_DATADIR}/castel/draw)
set(CASTEL_DRAW_LIBRARY_DIR ${CMAKE_INSTALL_FULL_LIBDIR})
configure_file(castel-draw.in ${CMAKE_CURRENT_BINARY_DIR}/install/castel-draw @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/castel-draw DESTINATION ${CMAKE_INSTALL_BINDIR})
