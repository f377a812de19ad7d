# The lit leaf mesh as a file (thrifty export): assimp's glTF exporter stays private here; the PLY is our own writer
# (ply_file.cpp), as assimp's writes no float colours. Used by the CLI only.
add_library(thrifty_export STATIC ${CMAKE_CURRENT_SOURCE_DIR}/lit_mesh.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ply_file.cpp)
target_include_directories(thrifty_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_export PUBLIC thrifty_solver PRIVATE thrifty_image assimp::assimp)
