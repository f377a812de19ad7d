# The image type, CIELAB colour, image files, compare, contact sheets. The only user of OpenImageIO, kept private.
file(GLOB image_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(thrifty_image STATIC ${image_sources})
target_include_directories(thrifty_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_image PUBLIC glm::glm thrifty_numerics PRIVATE PkgConfig::OIIO)
