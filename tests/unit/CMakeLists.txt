# One folder per library; each adds its own GoogleTest binaries with thrifty_unit_test().
foreach(part scene numerics lang shapes tracer solver image final_gather gather cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
