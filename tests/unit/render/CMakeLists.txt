thrifty_unit_test(render_test
  SOURCES camera_test.cpp path_tracer_test.cpp radiosity_view_test.cpp overlays_test.cpp render_methods_test.cpp furnace_methods_test.cpp determinism_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/gather/hand_solution.cpp
  LIBS thrifty_gather)
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/gather)
