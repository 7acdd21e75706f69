# castel_add_library(<short> <sources>...) defines castel_<short> with the alias
# castel::<short>, the public include/ folder beside the calling CMakeLists.txt, the project's
# warnings, and its install and export rules.
function(castel_add_library short)
  set(t castel_${short})
  add_library(${t} ${ARGN})
  add_library(castel::${short} ALIAS ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short} OUTPUT_NAME ${t}
                                        POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:castel_warnings>)
  install(TARGETS ${t} EXPORT castelTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/castel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
