thrifty_unit_test(gather_test
  SOURCES cielab_test.cpp sample_sequence_test.cpp final_gather_test.cpp solved_scene_test.cpp pieces_test.cpp hand_solution.cpp
          curved_object_test.cpp coherence_map_test.cpp
  LIBS thrifty_gather thrifty_lang)
