# One folder per library, named for it (numerics, scene, lang, solver, image, final_gather, gather, cli, export); a
# part of a library tested apart is a subfolder of its library's folder (lang/shapes/, solver/tracer/). Each adds its
# own GoogleTest binaries with thrifty_unit_test().
foreach(part scene numerics lang solver image final_gather gather cli export)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
