thrifty_unit_test(cli_test SOURCES options_test.cpp output_names_test.cpp atomic_file_test.cpp image_io_test.cpp
                  compare_test.cpp LIBS thrifty_cli)
