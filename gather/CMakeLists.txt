# The gather stage: render.h (its one entry), the path tracer and screen/ (camera, pixels, primary hits,
# coherence, overlays) here; the final gather and the image files in libraries of their own.
add_subdirectory(image)
add_subdirectory(final_gather)

file(GLOB gather_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/screen/*.cpp)
add_library(thrifty_gather STATIC ${gather_sources})
target_include_directories(thrifty_gather PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_gather PUBLIC thrifty_final_gather thrifty_image thrifty_solver thrifty_numerics TBB::tbb)

add_subdirectory(cli)
