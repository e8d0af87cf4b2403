# Cross-algorithm tests: agreement, degeneracy, memory, CLI.
file(GLOB CROSS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM CROSS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.cpp)
# The .vtu tests write their files with VTK's own writer.
list(REMOVE_ITEM CROSS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/vtu_test.cpp)
if(VTK_FOUND)
  list(APPEND CROSS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/vtu_test.cpp)
endif()
if(CROSS_TESTS)
  # umvr_validate: the folded-mesh test checks that its mesh folds.
  umvr_test(cross_test SOURCES ${CROSS_TESTS} LIBS umvr_algorithms umvr_validate)
  if(VTK_FOUND)
    target_link_libraries(cross_test PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
  endif()
endif()

# The bad-input corpus (tests/data/bad) and the CLI's handling of bad files and options; it
# runs the built umvr binary, and lists the corpus at test discovery (so it needs the source
# dir compiled in: discovery does not get ctest's environment).
umvr_test(bad_input_test SOURCES bad_input_test.cpp LIBS umvr_algorithms)
target_compile_definitions(bad_input_test PRIVATE UMVR_BIN="$<TARGET_FILE:umvr>"
                           UMVR_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
add_dependencies(bad_input_test umvr)

# `make help` lists every target (a shell check of the Makefiles; needs make, not the build).
add_test(NAME make_help COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_help_test.sh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# No tracked result nor README names a folder of the machine it was made on.
add_test(NAME no_machine_paths COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/no_machine_paths_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
