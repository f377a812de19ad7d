thrifty_unit_test(solver_test SOURCES form_factor_test.cpp closed_box_test.cpp visibility_test.cpp energy_test.cpp
                  determinism_test.cpp parallel_determinism_test.cpp leaf_mesh_test.cpp sphere_light_test.cpp
                  solution_file_test.cpp cluster_sender_test.cpp pressed_probe_test.cpp
                  LIBS thrifty_solver thrifty_lang)
add_subdirectory(tracer)  # the published ray tracer and input geometry (solver/ray_tracer.h), a binary of their own
