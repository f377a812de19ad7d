thrifty_unit_test(gather_test
  SOURCES camera_test.cpp path_tracer_test.cpp leaf_mesh_view_test.cpp overlays_test.cpp coherence_map_test.cpp
          render_methods_test.cpp furnace_methods_test.cpp determinism_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/final_gather/hand_solution.cpp
  LIBS thrifty_gather)
target_include_directories(gather_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/final_gather)
