# Robustness tests. Always: degenerate scenes run through the thrifty binary (label unit) and the regression
# inputs the fuzzers found, parsed in-process (label unit). With THRIFTY_FUZZ: the libFuzzer targets.

include(GoogleTest)

# Degenerate geometry and absurd settings: each scene in degenerate/ names the exit status and a message
# fragment it expects in its first lines; the script also checks the image holds no NaN or infinity.
add_executable(image_finite_check image_finite_check.cpp)
target_link_libraries(image_finite_check PRIVATE thrifty_gather)
file(GLOB degenerate_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/degenerate/*.scene)
foreach(scene ${degenerate_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME degenerate.${stem}
           COMMAND ${CMAKE_COMMAND} -DTHRIFTY=$<TARGET_FILE:thrifty> -DCHECK=$<TARGET_FILE:image_finite_check>
                   -DSCENE=${scene} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/degenerate/${stem}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_degenerate.cmake)
  set_tests_properties(degenerate.${stem} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

# Every input a fuzzer once crashed or hung on must now give a clean result.
thrifty_unit_test(fuzz_regression_test SOURCES regression_test.cpp LIBS thrifty_lang thrifty_solver)

option(THRIFTY_FUZZ "Build the libFuzzer targets fuzz_scene_parser, fuzz_mesh_file, fuzz_solution_file (clang only)"
       OFF)
if(THRIFTY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "THRIFTY_FUZZ needs clang: configure with CC=clang CXX=clang++ (see tests/fuzz/run.sh)")
  endif()
  # The libraries under test must carry coverage and sanitizer checks: ASan and UBSan (THRIFTY_SANITIZE), or, for
  # the long runs, LSan and UBSan in trap mode alone in the flags (run.sh --fast; much faster: under ASan assimp's
  # OBJ and PLY readers map 32 MB afresh for every file).
  if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link" OR
     NOT (THRIFTY_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,-]*leak"))
    message(FATAL_ERROR "THRIFTY_FUZZ needs -DTHRIFTY_SANITIZE=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link, "
                        "or -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,leak,undefined -fsanitize-trap=undefined, so the libraries under "
                        "test carry coverage and sanitizer checks (see tests/fuzz/run.sh)")
  endif()
  foreach(target fuzz_scene_parser fuzz_mesh_file fuzz_solution_file)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE thrifty_lang thrifty_solver)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,-]*leak")
    # The parser and mesh targets on glibc's allocator (no LSan, which needs nothing at compile time): assimp's
    # OBJ and PLY readers allocate and clear two 16 MB buffers per file, which a sanitizer's allocator maps afresh
    # every time (page faults were 80% of the profile: 15 inputs a second) and glibc reuses (1500 a second).
    # Leaks are left to the LSan and ASan runs.
    foreach(target fuzz_scene_parser fuzz_mesh_file)
      add_executable(${target}_glibc ${target}.cpp)
      target_link_libraries(${target}_glibc PRIVATE thrifty_lang thrifty_solver)
      target_compile_options(${target}_glibc PRIVATE -fsanitize=fuzzer)
      target_link_options(${target}_glibc PRIVATE -fsanitize=fuzzer -fno-sanitize=leak)
    endforeach()
  endif()
endif()

# Saved inputs that once ran without end (timeouts) must stop at a parse-wide budget with a clear error.
file(GLOB timeout_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*-timeout-*.scene)
foreach(scene ${timeout_inputs})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME fuzz_timeout.${stem}
           COMMAND ${CMAKE_COMMAND} -DTHRIFTY=$<TARGET_FILE:thrifty> -DSCENE=${scene}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect_error.cmake)
  set_tests_properties(fuzz_timeout.${stem} PROPERTIES LABELS slow TIMEOUT 120)
endforeach()
