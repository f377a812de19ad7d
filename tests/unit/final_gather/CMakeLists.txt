thrifty_unit_test(final_gather_test
  SOURCES sobol_sequence_test.cpp sender_variations_test.cpp preparation_test.cpp preparation_split_test.cpp final_gather_test.cpp solved_scene_test.cpp pieces_test.cpp hand_solution.cpp
          curved_object_test.cpp far_emitter_test.cpp povray_window_test.cpp shaft_test.cpp
  LIBS thrifty_final_gather thrifty_lang)
