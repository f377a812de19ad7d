thrifty_unit_test(render_test SOURCES camera_test.cpp path_tracer_test.cpp radiosity_view_test.cpp overlays_test.cpp
                  LIBS thrifty_gather)
