# One folder per library, named for it (numerics, scene, lang, solver, image, final_gather, gather, cli, export); two test
# a part of a library apart: shapes/ the shapes of thrifty_lang, tracer/ the solver's published ray tracer and
# input geometry. Each adds its own GoogleTest binaries with thrifty_unit_test().
foreach(part scene numerics lang shapes tracer solver image final_gather gather cli export)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
