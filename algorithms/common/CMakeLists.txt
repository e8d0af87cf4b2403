add_library(umvr_common STATIC
  cell_topology.h error.h face_params.h parallel.h vec.h
  hard_scenes.cpp image.cpp integrator.cpp memory.cpp mesh.cpp mesh_info.cpp options.cpp predicates.cpp
  stats.cpp synthetic.cpp transfer_function.cpp use_set.cpp view.cpp
  mesh_io.cpp mesh_io_off.cpp mesh_io_vtk.cpp mesh_io_tetgen.cpp mesh_io_plot3d.cpp text_reader.cpp
  data_files.cpp sha256.cpp)
# The raw-data lookup falls back to the configured source tree when UMVR_SOURCE_DIR is unset.
set_source_files_properties(data_files.cpp PROPERTIES COMPILE_DEFINITIONS "UMVR_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\"")
target_include_directories(umvr_common PUBLIC ${PROJECT_SOURCE_DIR}/algorithms)
find_package(TBB REQUIRED)
target_link_libraries(umvr_common PUBLIC umvr_oiio Threads::Threads TBB::tbb)

file(GLOB COMMON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(COMMON_TESTS)
  umvr_test(common_test SOURCES ${COMMON_TESTS} LIBS umvr_common)
endif()
