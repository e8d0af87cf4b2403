add_library(umvr_common STATIC
  cell_topology.h error.h face_params.h fast_exp.h parallel.h screen_order.h vec.h
  cell_split.cpp hard_scenes.cpp image.cpp irregular_scenes.cpp integrator.cpp memory.cpp mesh.cpp mesh_info.cpp options.cpp orientation.cpp predicates.cpp coverage.cpp
  stats.cpp synthetic.cpp transfer_function.cpp paraview_tf.cpp use_set.cpp view.cpp orbit.cpp
  atomic_file.cpp diagnostics.cpp mesh_io.cpp mesh_io_off.cpp mesh_io_vtk.cpp mesh_io_tetgen.cpp mesh_io_plot3d.cpp text_reader.cpp
  mesh_io_vtu.cpp module_loader.cpp data_files.cpp sha256.cpp mesh_order.cpp)
# The raw-data lookup falls back to the configured source tree when UMVR_SOURCE_DIR is unset.
set_source_files_properties(data_files.cpp PROPERTIES COMPILE_DEFINITIONS "UMVR_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\"")
target_include_directories(umvr_common PUBLIC ${PROJECT_SOURCE_DIR}/algorithms)
find_package(TBB REQUIRED)
target_link_libraries(umvr_common PUBLIC Threads::Threads TBB::tbb ${CMAKE_DL_LIBS} PRIVATE nlohmann_json::nlohmann_json)
# Exact orientation (orientation.cpp, the one file of umvr_common that includes CGAL).
find_package(CGAL CONFIG REQUIRED)
target_link_libraries(umvr_common PRIVATE CGAL::CGAL)

# OpenImageIO (about 260 shared libraries on Debian) in a module loaded on the first image
# written or read, so start-up does not pay for it (image_module.h).
add_library(umvr_image_io MODULE image_module.cpp)
target_include_directories(umvr_image_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(umvr_image_io PRIVATE umvr_oiio)
set_target_properties(umvr_image_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(umvr_common umvr_image_io)
set_source_files_properties(module_loader.cpp PROPERTIES COMPILE_DEFINITIONS "UMVR_MODULE_DIR_DEFAULT=\"${PROJECT_BINARY_DIR}/bin\"")

# .vtu files are read by VTK in a module loaded on first use (module_loader.h): VTK stays
# optional (found in the top CMakeLists.txt), and costs nothing to a run that reads no .vtu.
if(VTK_FOUND)
  add_library(umvr_vtu MODULE vtu_module.cpp)
  target_include_directories(umvr_vtu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(umvr_vtu PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
  set_target_properties(umvr_vtu PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set_property(SOURCE mesh_io_vtu.cpp APPEND PROPERTY COMPILE_DEFINITIONS UMVR_HAVE_VTK=1)
  add_dependencies(umvr_common umvr_vtu)
else()
  message(STATUS "VTK not found: .vtu files will be refused (install libvtk9-dev)")
endif()

file(GLOB COMMON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(COMMON_TESTS)
  umvr_test(common_test SOURCES ${COMMON_TESTS} LIBS umvr_common umvr_oiio)  # image_test reads PNGs with OpenImageIO directly
endif()
