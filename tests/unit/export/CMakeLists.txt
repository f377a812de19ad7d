thrifty_unit_test(export_test SOURCES lit_mesh_test.cpp LIBS thrifty_export thrifty_lang thrifty_image assimp::assimp)
