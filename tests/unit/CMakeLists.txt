# One folder per library; each adds its own GoogleTest binaries with thrifty_unit_test().
foreach(part scene lang shapes tracer solver gather render cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
