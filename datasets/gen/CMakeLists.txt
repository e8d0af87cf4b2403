# umvr-gen: the only target that links TetGen (AGPL, ARCHITECTURE.md §1).
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)
add_executable(umvr-gen umvr_gen_main.cpp plc.cpp scalar_fields.cpp tetgen_mesher.cpp)
target_include_directories(umvr-gen SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
target_link_libraries(umvr-gen PRIVATE umvr_common CLI11::CLI11 ${TETGEN_LIBRARY})
set_target_properties(umvr-gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
