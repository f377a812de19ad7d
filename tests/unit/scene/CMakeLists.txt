thrifty_unit_test(scene_test SOURCES settings_test.cpp diagnostic_test.cpp LIBS thrifty_scene)
