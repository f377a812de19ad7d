# Fails if an #include crosses a forbidden edge of the one-way flow lang -> solver -> gather -> cli.
# Each library publishes a few headers; everything else in its folder is internal to it.
#   lang/scene : std and GLM only (and lang/scene itself)
#   lang       : never solver/ or gather/; its public headers never name PEGTL or assimp
#   solver     : from lang only lang/scene/; never gather/; its public headers never name Embree
#   gather     : from lang only lang/scene/; from solver only its public headers; never Embree, PEGTL, assimp;
#                its headers never name OpenImageIO
#   gather/cli : lang and solver through their public headers only; never Embree, PEGTL, assimp, OpenImageIO
# Usage: cmake -DROOT=<source dir> -P check_includes.cmake
if(NOT ROOT)
  message(FATAL_ERROR "set -DROOT")
endif()
set(bad 0)

set(lang_public "^lang/(parse|shapes)\\.h$|^lang/scene/")
set(solver_public "^solver/(solution|input_geometry|ray_tracer|form_factor)\\.h$")
set(lang_any "^lang/")
set(solver_any "^solver/")

# check(dir skip_regex forbidden_regex header_forbidden_regex [allowed_lang] [allowed_solver])
function(check dir skip forbidden header_forbidden allowed_lang allowed_solver)
  file(GLOB_RECURSE files ${ROOT}/${dir}/*.h ${ROOT}/${dir}/*.cpp)
  foreach(f ${files})
    file(RELATIVE_PATH rel ${ROOT} ${f})
    if(NOT "${skip}" STREQUAL "" AND rel MATCHES "${skip}")
      continue()
    endif()
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*" "\\1" inc "${line}")
      set(why "")
      if(inc MATCHES "${forbidden}")
        set(why "crosses a forbidden edge")
      elseif(rel MATCHES "\\.h$" AND NOT "${header_forbidden}" STREQUAL "" AND inc MATCHES "${header_forbidden}")
        set(why "puts a private dependency in a header")
      elseif(inc MATCHES "${lang_any}" AND NOT inc MATCHES "${allowed_lang}")
        set(why "reaches into the language's internals")
      elseif(inc MATCHES "${solver_any}" AND NOT inc MATCHES "${allowed_solver}")
        set(why "reaches into the solver's internals")
      endif()
      if(NOT why STREQUAL "")
        message(SEND_ERROR "${rel}: #include <${inc}> ${why}")
        set(bad 1 PARENT_SCOPE)
      endif()
    endforeach()
  endforeach()
endfunction()

check(lang/scene "" "^(solver/|gather/|tao/|embree|assimp/|OpenImageIO/|tbb/)" "" "^lang/scene/" "^$")
check(lang "^lang/scene/" "^(solver/|gather/|embree|OpenImageIO/)" "" "^lang/" "^$")
check(solver "" "^(gather/|tao/|assimp/|OpenImageIO/)" "" "^lang/scene/" "^solver/")
check(gather "^gather/cli/" "^(tao/|embree|assimp/)" "^OpenImageIO/" "^lang/scene/" "${solver_public}")
check(gather/cli "" "^(tao/|embree|assimp/|OpenImageIO/)" "" "${lang_public}" "${solver_public}")

# Public headers of lang and solver must not name their private dependencies, directly.
foreach(h lang/parse.h lang/shapes.h solver/solution.h solver/input_geometry.h solver/ray_tracer.h
          solver/form_factor.h)
  if(EXISTS ${ROOT}/${h})
    file(STRINGS ${ROOT}/${h} lines REGEX "^[ \t]*#[ \t]*include.*(tao/|assimp/|embree|OpenImageIO/)")
    if(lines)
      message(SEND_ERROR "${h}: a public header names a private dependency: ${lines}")
      set(bad 1)
    endif()
    file(STRINGS ${ROOT}/${h} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"(lang|solver)/")
    foreach(line ${lines})
      if(NOT line MATCHES "lang/scene/|lang/(parse|shapes)\\.h|solver/(solution|input_geometry|ray_tracer|form_factor)\\.h")
        message(SEND_ERROR "${h}: a public header includes an internal one: ${line}")
        set(bad 1)
      endif()
    endforeach()
  endif()
endforeach()

if(bad)
  message(FATAL_ERROR "include edges violated")
endif()
message(STATUS "include edges hold")
