# libFuzzer targets, one per loader (`make fuzz`). Configured with -DUMVR_FUZZ=ON and clang++;
# umvr_common is then instrumented for coverage and built with ASan + UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UMVR_FUZZ=ON needs clang++ (cmake -DCMAKE_CXX_COMPILER=clang++ ...)")
endif()
set(UMVR_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# clang 14 needs -fsized-deallocation for memory.cpp's sized operator delete (gcc has it on).
target_compile_options(umvr_common PRIVATE -fsanitize=fuzzer-no-link -fsized-deallocation ${UMVR_FUZZ_SAN})
foreach(loader off vtk vtu tetgen plot3d tf)
  add_executable(fuzz_${loader} fuzz_${loader}.cpp)
  target_compile_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer ${UMVR_FUZZ_SAN})
  target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer ${UMVR_FUZZ_SAN})
  target_link_libraries(fuzz_${loader} PRIVATE umvr_common)
endforeach()
