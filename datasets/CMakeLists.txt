# datasets: converters of the paper's datasets, generated stand-ins, the hard cases, mesh
# validation (CGAL) and umvr-gen (TetGen, in gen/). Loaders live in algorithms/common.

# Dataset building blocks that need no third-party mesher: 1:8 subdivision, stand-ins.
add_library(umvr_datasets STATIC subdivide.cpp standin.cpp manifest.cpp build_datasets.cpp hardcases/hardcases.cpp
            hardcases/hard_scenes_extra.cpp)
target_link_libraries(umvr_datasets PUBLIC umvr_common nlohmann_json::nlohmann_json)

# Exact-predicate validation (CGAL, header-only; kept in one translation unit because it is
# slow to compile). `umvr info --validate` uses it, so umvr links it.
find_package(CGAL CONFIG REQUIRED)
add_library(umvr_validate STATIC validate.cpp validate_json.cpp)
target_link_libraries(umvr_validate PUBLIC umvr_common nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL)
target_link_libraries(umvr PRIVATE umvr_validate)

# Downloads (libcurl) only in umvr-data, so that umvr does not load it.
find_package(CURL REQUIRED)
add_executable(umvr-data umvr_data_main.cpp fetch.cpp)
target_link_libraries(umvr-data PRIVATE umvr_datasets CLI11::CLI11 CURL::libcurl)
set_target_properties(umvr-data PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(UMVR_GEN)
  add_subdirectory(gen)
endif()

file(GLOB DATASETS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(DATASETS_TESTS)
  umvr_test(datasets_test SOURCES ${DATASETS_TESTS} LIBS umvr_datasets umvr_validate)
  target_compile_definitions(datasets_test PRIVATE
    UMVR_DATA_TOOL="$<TARGET_FILE:umvr-data>"
    UMVR_GEN_TOOL="$<$<BOOL:${UMVR_GEN}>:$<TARGET_FILE_DIR:umvr-data>/umvr-gen>")
  add_dependencies(datasets_test umvr-data)
  if(UMVR_GEN)
    add_dependencies(datasets_test umvr-gen)
  endif()
endif()
