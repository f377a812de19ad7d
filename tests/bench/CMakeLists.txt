# Benchmarks: never run by ctest. Each bench_*.cpp here is one executable, built by `cmake --build build --target
# benchmarks`; see docs/performance.md for how to run them and what they printed.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_custom_target(benchmarks)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE thrifty_gather thrifty_lang)
  target_compile_definitions(${name} PRIVATE THRIFTY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(benchmarks ${name})
endforeach()
