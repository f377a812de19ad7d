thrifty_unit_test(cli_test SOURCES options_test.cpp output_names_test.cpp atomic_file_test.cpp image_io_test.cpp
                  compare_test.cpp progress_test.cpp scene_setup_test.cpp LIBS thrifty_cli)
# Runs the built binary; each case starts thrifty once or a few times.
thrifty_unit_test(cli_end_to_end_test SOURCES end_to_end_test.cpp LIBS thrifty_cli)
add_dependencies(cli_end_to_end_test thrifty)
