cmake_minimum_required(VERSION 3.20)
project(umvr LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Release builds: -O2 -g, no fast-math (ARCHITECTURE.md, README).
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -g -DNDEBUG")

option(UMVR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UMVR_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(UMVR_BENCH "Build umvr-bench (Google Benchmark)" ON)
option(UMVR_GEN "Build umvr-gen (links TetGen, AGPL)" ON)
option(UMVR_PEERS "Build the VTK peer renderers when VTK 9.1 is found" ON)
# The benchmark build (make build-native, its own build directory): code generated for this
# machine's CPU (FMA, AVX where present). Off by default so that the default build stays
# portable. Still -std=c++20, hence -ffp-contract=off: no multiply-add is fused behind the
# source's back, and no -ffast-math.
option(UMVR_NATIVE "Benchmark build: -march=native (not portable)" OFF)

add_compile_options(-Wall -Wextra)
if(UMVR_NATIVE)
  add_compile_options(-march=native)
endif()
if(UMVR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
set(UMVR_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE}}")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(UMVR_FLAGS "${CMAKE_CXX_FLAGS_${_bt}} -Wall -Wextra")
if(UMVR_SANITIZE)
  string(APPEND UMVR_FLAGS " -fsanitize=address,undefined")
endif()
set(UMVR_BUILD_KIND portable)
if(UMVR_NATIVE)
  string(APPEND UMVR_FLAGS " -march=native")
  set(UMVR_BUILD_KIND native)
endif()

# OpenImageIO's CMake package on Debian 12 names OpenCV's include directory even when OpenCV
# is not installed, so use the library directly.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(umvr_oiio INTERFACE)
target_include_directories(umvr_oiio SYSTEM INTERFACE ${OIIO_INCLUDE_DIR})
target_link_libraries(umvr_oiio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# Optional: reads .vtu files (algorithms/common/vtu_module.cpp) and, with UMVR_PEERS, the VTK
# peer renderers (peers/vtk). One find_package for both: VTK's imported targets are made in the
# scope of the first call, so its rendering dependencies (X11, GLEW) must be found there too.
set(UMVR_VTK_COMPONENTS CommonCore CommonDataModel IOXML)
if(UMVR_PEERS)
  list(APPEND UMVR_VTK_COMPONENTS RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2)
endif()
find_package(VTK 9 QUIET COMPONENTS ${UMVR_VTK_COMPONENTS})
include(GoogleTest)
enable_testing()

# umvr_test(NAME SOURCES... LIBS ...): a GoogleTest executable whose cases become ctest tests.
function(umvr_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT "UMVR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# The git sha is refreshed at every build; version.h only changes when the sha does.
add_custom_target(umvr_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/harness/version.h.in -DDST=${PROJECT_BINARY_DIR}/generated/version.h
          -DGIT_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID}
          -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION} "-DUMVR_FLAGS=${UMVR_FLAGS}"
          -DUMVR_BUILD_KIND=${UMVR_BUILD_KIND} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/version.h)

add_subdirectory(algorithms)
add_subdirectory(harness)
add_subdirectory(datasets)
add_subdirectory(tests)
if(UMVR_PEERS)
  add_subdirectory(peers/vtk)
endif()
if(UMVR_FUZZ)
  add_subdirectory(fuzz)
endif()
