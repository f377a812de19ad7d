# Hierarchical radiosity with clustering. Embree stays private here.
file(GLOB solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thrifty_solver STATIC ${solver_sources})
target_include_directories(thrifty_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_solver PUBLIC thrifty_scene TBB::tbb PRIVATE thrifty_numerics embree)
