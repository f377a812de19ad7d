# The lit leaf mesh as a file (thrifty export): assimp's exporters stay private here. Used by the CLI only.
add_library(thrifty_export STATIC ${CMAKE_CURRENT_SOURCE_DIR}/lit_mesh.cpp)
target_include_directories(thrifty_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_export PUBLIC thrifty_solver PRIVATE thrifty_image assimp::assimp)
