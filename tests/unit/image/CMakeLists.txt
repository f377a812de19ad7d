thrifty_unit_test(image_test SOURCES cielab_test.cpp image_io_test.cpp compare_test.cpp contact_sheet_test.cpp
                  LIBS thrifty_image)
