thrifty_unit_test(gather_test
  SOURCES cielab_test.cpp sample_sequence_test.cpp
  LIBS thrifty_gather)
