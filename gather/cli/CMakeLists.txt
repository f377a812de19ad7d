# The thrifty executable: the only place that calls every stage.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/main\\.cpp$")
add_library(thrifty_cli STATIC ${cli_sources})
target_include_directories(thrifty_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_cli PUBLIC thrifty_lang thrifty_gather thrifty_export TBB::tbb)
target_compile_definitions(thrifty_cli PRIVATE THRIFTY_VERSION="${PROJECT_VERSION}")

add_executable(thrifty main.cpp)
target_link_libraries(thrifty PRIVATE thrifty_cli)
set_target_properties(thrifty PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
