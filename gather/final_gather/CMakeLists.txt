# The final gather over the HR solution, thrifty and brute (paper section 2).
file(GLOB final_gather_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thrifty_final_gather STATIC ${final_gather_sources})
target_include_directories(thrifty_final_gather PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_final_gather PUBLIC thrifty_solver thrifty_image thrifty_numerics TBB::tbb)
