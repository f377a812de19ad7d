file(GLOB lang_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
thrifty_unit_test(lang_test SOURCES ${lang_test_sources} LIBS thrifty_lang thrifty_image)  # image: image_map files
target_include_directories(lang_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
add_subdirectory(shapes)  # the shapes of thrifty_lang (lang/shapes.h), a binary of their own
