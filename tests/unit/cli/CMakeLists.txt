thrifty_unit_test(cli_test SOURCES options_test.cpp output_names_test.cpp atomic_file_test.cpp
                  progress_test.cpp scene_setup_test.cpp comparison_sheet_test.cpp command_line_test.cpp
                  LIBS thrifty_cli)
# command_line_test includes the private json_text.h
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)

# Runs the built binary, starting thrifty once or a few times per case (each start loads OpenImageIO's ~260 shared
# libraries, about 0.3 s of CPU): labelled end_to_end rather than unit.
add_executable(cli_end_to_end_test end_to_end_test.cpp)
target_link_libraries(cli_end_to_end_test PRIVATE thrifty_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_end_to_end_test PRIVATE THRIFTY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       THRIFTY_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(cli_end_to_end_test thrifty)
gtest_discover_tests(cli_end_to_end_test PROPERTIES LABELS end_to_end DISCOVERY_TIMEOUT 60)

# Hostile or careless input to the built binary (issue 15): exit statuses, messages, nothing written.
add_executable(cli_hostile_test hostile_cli_test.cpp)
target_link_libraries(cli_hostile_test PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(cli_hostile_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_hostile_test PRIVATE THRIFTY_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(cli_hostile_test thrifty)
# RUN_SERIAL: some cases time how fast a signal stops the run, which other tests running beside them upset.
gtest_discover_tests(cli_hostile_test PROPERTIES LABELS end_to_end RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)

# thrifty solve, render --solution and --cache through the built binary (issue 11).
add_executable(cli_solution_test solution_cli_test.cpp)
target_link_libraries(cli_solution_test PRIVATE thrifty_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_solution_test PRIVATE THRIFTY_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(cli_solution_test thrifty)
gtest_discover_tests(cli_solution_test PROPERTIES LABELS end_to_end DISCOVERY_TIMEOUT 60)

# Farm tiles: render --tile I/N and thrifty merge through the built binary (issue 12).
add_executable(cli_tiles_test tiles_cli_test.cpp)
target_link_libraries(cli_tiles_test PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(cli_tiles_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tiles_test PRIVATE THRIFTY_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(cli_tiles_test thrifty)
gtest_discover_tests(cli_tiles_test PROPERTIES LABELS end_to_end DISCOVERY_TIMEOUT 60)

# mpirun -n 2 through the built binary (issue 12), label mpi; without MPI one test says so and is skipped.
get_property(have_mpi GLOBAL PROPERTY THRIFTY_HAVE_MPI)
if(have_mpi AND MPIEXEC_EXECUTABLE)
  add_executable(cli_mpi_test mpi_cli_test.cpp)
  target_link_libraries(cli_mpi_test PRIVATE GTest::gtest GTest::gtest_main)
  target_include_directories(cli_mpi_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(cli_mpi_test PRIVATE THRIFTY_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                  THRIFTY_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(cli_mpi_test thrifty)
  # RUN_SERIAL: each case starts two ranks on the two cores.
  gtest_discover_tests(cli_mpi_test PROPERTIES LABELS "mpi;end_to_end" RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
else()
  add_test(NAME mpi_not_built COMMAND sh -c "echo 'MPI is not built in (not found, or -DTHRIFTY_MPI=OFF): the mpirun tests are skipped'; exit 77")
  set_tests_properties(mpi_not_built PROPERTIES LABELS mpi SKIP_RETURN_CODE 77)
endif()
