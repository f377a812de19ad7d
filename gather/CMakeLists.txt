# The final gather, its baselines, and image output. OpenImageIO stays private here.
file(GLOB gather_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thrifty_gather STATIC ${gather_sources})
target_include_directories(thrifty_gather PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_gather PUBLIC thrifty_solver TBB::tbb PRIVATE PkgConfig::OIIO)

add_subdirectory(cli)
