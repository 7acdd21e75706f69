# castel::kernel needs nothing but the C++ standard library.
file(GLOB CASTEL_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
castel_add_library(kernel ${CASTEL_KERNEL_SOURCES})
target_compile_features(castel_kernel PUBLIC cxx_std_20)
