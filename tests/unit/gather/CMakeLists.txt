thrifty_unit_test(gather_test
  SOURCES camera_test.cpp path_tracer_test.cpp leaf_mesh_view_test.cpp overlays_test.cpp coherence_map_test.cpp
          render_methods_test.cpp furnace_methods_test.cpp determinism_test.cpp
          texture_render_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/final_gather/hand_solution.cpp
  LIBS thrifty_gather)
target_include_directories(gather_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/final_gather)

# Whole scenes against exact answers (the light-is-right issue): a few seconds, labelled slow.
add_executable(light_is_right_test light_is_right_test.cpp)
target_link_libraries(light_is_right_test PRIVATE thrifty_gather thrifty_lang GTest::gtest GTest::gtest_main)
target_include_directories(light_is_right_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/final_gather)
target_compile_definitions(light_is_right_test PRIVATE THRIFTY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(light_is_right_test PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)

# POV-Ray scenes of the project's own, solved and rendered whole (no_shadow, patterned textures): labelled slow.
add_executable(povray_render_test povray_render_test.cpp)
target_link_libraries(povray_render_test PRIVATE thrifty_gather thrifty_lang GTest::gtest GTest::gtest_main)
target_compile_definitions(povray_render_test PRIVATE THRIFTY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(povray_render_test PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
