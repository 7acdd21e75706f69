# Fuzz targets (fuzz/README.md). In every build with tests: replay_<target> executables that
# feed fuzz/corpus/<target> (and fuzz/crashers/<target> once its crashers are fixed) to the
# target without libFuzzer, as ctest fuzz_replay_<target>. With clang and CASTEL_BUILD_FUZZ:
# fuzz_<target>, real libFuzzer binaries, in a build directory of their own (scripts/fuzz),
# since the libraries they link are then instrumented too.
set(CASTEL_FUZZ_TARGETS document_json kernel_constructors)
if(TARGET castel_occt)
  list(APPEND CASTEL_FUZZ_TARGETS model_reading)
endif()
# Targets whose crashers (fuzz/crashers/<target>/) are fixed and so replay as regressions.
set(CASTEL_FUZZ_FIXED_CRASHERS kernel_constructors document_json)

function(castel_fuzz_link target name)
  target_link_libraries(${target} PRIVATE castel::kernel castel_warnings)
  if(name STREQUAL "document_json")
    target_link_libraries(${target} PRIVATE castel::json)
  elseif(name STREQUAL "model_reading")
    target_link_libraries(${target} PRIVATE castel::occt)
  endif()
endfunction()

if(CASTEL_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CASTEL_BUILD_FUZZ needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure a build directory of its own with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz)")
  endif()
  set(_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  # The libraries: instrumented for coverage and checked, the fuzzer's main left out.
  foreach(lib castel_kernel castel_json castel_occt)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE ${_sanitizers} -fsanitize=fuzzer-no-link)
      target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
    endif()
  endforeach()
  foreach(name ${CASTEL_FUZZ_TARGETS})
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    castel_fuzz_link(fuzz_${name} ${name})
    target_compile_options(fuzz_${name} PRIVATE ${_sanitizers} -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

if(CASTEL_BUILD_TESTS)
  foreach(name ${CASTEL_FUZZ_TARGETS})
    add_executable(replay_${name} replay_main.cpp fuzz_${name}.cpp)
    castel_fuzz_link(replay_${name} ${name})
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(name IN_LIST CASTEL_FUZZ_FIXED_CRASHERS)
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
    endif()
    add_test(NAME fuzz_replay_${name} COMMAND replay_${name} ${dirs})
  endforeach()
endif()
