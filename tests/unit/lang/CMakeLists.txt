file(GLOB lang_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
thrifty_unit_test(lang_test SOURCES ${lang_test_sources} LIBS thrifty_lang)
