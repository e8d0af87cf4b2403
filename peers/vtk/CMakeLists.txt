# The VTK peers (issue 14): built only when CMake finds VTK 9.1 (Debian: libvtk9-dev). Nothing
# else links VTK: umvr reaches them through umvr-vtk-peer (harness/peer_dispatch.h).
# VTK is found once, in the top CMakeLists.txt (with the rendering components when UMVR_PEERS).
if(NOT VTK_FOUND OR VTK_VERSION VERSION_LESS 9.1)
  message(STATUS "VTK 9.1 not found: the peers vtk-bunyk and vtk-zsweep are not built")
  return()
endif()
find_program(UMVR_XVFB_RUN xvfb-run)
message(STATUS "VTK ${VTK_VERSION} found: building umvr-vtk-peer (vtk-bunyk, vtk-zsweep)")

add_library(umvr_vtk_peer STATIC vtk_camera.cpp vtk_peer.cpp)
target_include_directories(umvr_vtk_peer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(umvr_vtk_peer PUBLIC umvr_common ${VTK_LIBRARIES})

add_executable(umvr-vtk-peer vtk_peer_main.cpp)
target_link_libraries(umvr-vtk-peer PRIVATE umvr_vtk_peer umvr_harness)
set_target_properties(umvr-vtk-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
vtk_module_autoinit(TARGETS umvr-vtk-peer umvr_vtk_peer MODULES ${VTK_LIBRARIES})
add_dependencies(umvr umvr-vtk-peer)

# The tests render through VTK, which needs an X display: one ctest under xvfb-run.
add_executable(vtk_peer_test vtk_camera_test.cpp vtk_peer_test.cpp)
target_link_libraries(vtk_peer_test PRIVATE umvr_vtk_peer umvr_harness GTest::gtest GTest::gtest_main)
vtk_module_autoinit(TARGETS vtk_peer_test MODULES ${VTK_LIBRARIES})
target_compile_definitions(vtk_peer_test PRIVATE UMVR_EXE="$<TARGET_FILE:umvr>")
add_dependencies(vtk_peer_test umvr)
if(UMVR_XVFB_RUN)
  # Each run searches for a free display from its own number: xvfb-run -a processes started
  # at once from :99 take the same display (builds of several checkouts test side by side).
  add_test(NAME vtk_peer_test COMMAND sh -c "exec '${UMVR_XVFB_RUN}' -a -n $((100 + $$ % 800)) \"$0\""
           $<TARGET_FILE:vtk_peer_test>)
else()
  add_test(NAME vtk_peer_test COMMAND $<TARGET_FILE:vtk_peer_test>)
endif()
set_tests_properties(vtk_peer_test PROPERTIES ENVIRONMENT "UMVR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(UMVR_SANITIZE)
  # Mesa and Xlib keep allocations until exit; LeakSanitizer would report them as ours.
  set_tests_properties(vtk_peer_test PROPERTIES ENVIRONMENT "UMVR_SOURCE_DIR=${PROJECT_SOURCE_DIR};ASAN_OPTIONS=detect_leaks=0")
endif()
