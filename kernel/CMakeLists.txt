# castel::kernel needs nothing but the C++ standard library.
file(GLOB CASTEL_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(castel_kernel ${CASTEL_KERNEL_SOURCES})
add_library(castel::kernel ALIAS castel_kernel)
set_target_properties(castel_kernel PROPERTIES EXPORT_NAME kernel OUTPUT_NAME castel_kernel
                                               POSITION_INDEPENDENT_CODE ON)
target_include_directories(castel_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(castel_kernel PUBLIC cxx_std_20)
target_link_libraries(castel_kernel PRIVATE $<BUILD_INTERFACE:castel_warnings>)

install(TARGETS castel_kernel EXPORT castelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/castel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
