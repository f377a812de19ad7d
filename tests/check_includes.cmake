# Fails if an #include crosses a forbidden edge of the one-way flow:
#   lang/scene : std and GLM only (and lang/scene itself)
#   lang       : lang/..., GLM, std; PEGTL and assimp only in .cpp files
#   solver     : solver/, lang/scene/; Embree only in .cpp files
#   gather     : gather/, solver/ (public headers), lang/scene/; never Embree, PEGTL, or lang/ internals
#   gather/cli : anything of the project; never Embree or PEGTL directly
# Usage: cmake -DROOT=<source dir> -P check_includes.cmake
if(NOT ROOT)
  message(FATAL_ERROR "set -DROOT")
endif()
set(bad 0)

function(check_dir dir forbidden_regex header_forbidden_regex)
  file(GLOB_RECURSE files ${ROOT}/${dir}/*.h ${ROOT}/${dir}/*.cpp)
  foreach(f ${files})
    file(RELATIVE_PATH rel ${ROOT} ${f})
    # gather/cli is checked on its own; lang/scene too.
    if(dir STREQUAL "gather" AND rel MATCHES "^gather/cli/")
      continue()
    endif()
    if(dir STREQUAL "lang" AND rel MATCHES "^lang/scene/")
      continue()
    endif()
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*" "\\1" inc "${line}")
      if(inc MATCHES "${forbidden_regex}")
        message(SEND_ERROR "${rel}: #include <${inc}> crosses a forbidden edge")
        set(bad 1 PARENT_SCOPE)
      elseif(f MATCHES "\\.h$" AND NOT "${header_forbidden_regex}" STREQUAL "" AND inc MATCHES "${header_forbidden_regex}")
        message(SEND_ERROR "${rel}: public header includes <${inc}>, which must stay private to a .cpp")
        set(bad 1 PARENT_SCOPE)
      endif()
    endforeach()
  endforeach()
endfunction()

check_dir(lang/scene "^(lang/[^s]|lang/s[^c]|solver/|gather/|tao/|embree|assimp/|OpenImageIO/|tbb/)" "")
check_dir(lang "^(solver/|gather/|embree|OpenImageIO/|tbb/)" "^(tao/|assimp/)")
check_dir(solver "^(lang/[^s]|lang/s[^c]|gather/|tao/|assimp/|OpenImageIO/)" "^embree")
check_dir(gather "^(lang/[^s]|lang/s[^c]|tao/|embree|assimp/)" "^OpenImageIO/")
check_dir(gather/cli "^(tao/|embree)" "")

if(bad)
  message(FATAL_ERROR "include edges violated")
endif()
message(STATUS "include edges hold")
