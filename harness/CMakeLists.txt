# umvr_harness: scene building and result writing shared by umvr and umvr-bench.
add_library(umvr_harness STATIC scene.cpp dataset_scene.cpp timed_frame.cpp footprint.cpp json_report.cpp commands.cpp run_args.cpp perf_counters.cpp
  child_process.cpp cachegrind.cpp matrix_config.cpp run_result.cpp peer_dispatch.cpp matrix_eta.cpp mpi_session.cpp rank_report.cpp cpu_choice.cpp)
add_dependencies(umvr_harness umvr_version)
target_include_directories(umvr_harness PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(umvr_harness PUBLIC umvr_algorithms umvr_datasets nlohmann_json::nlohmann_json CLI11::CLI11)

# Every harness/*_command.cpp is one subcommand, compiled into the executable so that its
# static registrar is kept.
file(GLOB UMVR_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_executable(umvr main.cpp ${UMVR_COMMANDS})
target_link_libraries(umvr PRIVATE umvr_harness)
set_target_properties(umvr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

file(GLOB HARNESS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(HARNESS_TESTS)
  umvr_test(harness_test SOURCES ${HARNESS_TESTS} LIBS umvr_harness)
  # valgrind cannot run sanitizer binaries: the simulated-cache test skips itself there.
  if(UMVR_SANITIZE)
    target_compile_definitions(harness_test PRIVATE UMVR_SANITIZED=1)
  endif()
endif()
if(UMVR_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Preloaded into valgrind children only (see valgrind_shim.cpp); lives beside umvr.
add_library(umvr_valgrind_shim SHARED valgrind_shim.cpp)
set_target_properties(umvr_valgrind_shim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(umvr umvr_valgrind_shim)
if(TARGET harness_test)
  target_compile_definitions(harness_test PRIVATE UMVR_EXE="$<TARGET_FILE:umvr>" UMVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(harness_test umvr)
endif()

# MPI (Open MPI, optional): its calls live in a module that umvr loads only when an MPI
# launcher started it (mpi_session.h), so a plain run neither links nor starts MPI.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(umvr_mpi MODULE mpi_module.cpp)
  target_link_libraries(umvr_mpi PRIVATE MPI::MPI_CXX ${CMAKE_DL_LIBS})
  set_target_properties(umvr_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  add_dependencies(umvr umvr_mpi)
  if(TARGET harness_test)
    target_compile_definitions(harness_test PRIVATE UMVR_HAVE_MPI=1 UMVR_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
else()
  message(STATUS "MPI not found: umvr runs one process per frame (install libopenmpi-dev openmpi-bin)")
endif()

# The accuracy scripts' shared module (Python; runs the built umvr).
add_test(NAME accuracy_common_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/accuracy_common_test.py)
set_tests_properties(accuracy_common_test PROPERTIES ENVIRONMENT "UMVR=$<TARGET_FILE:umvr>")
# make scaling's rerun rule (harness/scaling/scaling_report.py).
add_test(NAME scaling_report_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scaling/scaling_report_test.py)
# make perf's rounds and their ratios (harness/perf/perf_report.py).
add_test(NAME perf_report_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/perf/perf_report_test.py)
# The figures' reader of the committed tables (plots/plot_common.py).
add_test(NAME plot_common_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/plots/plot_common_test.py)
