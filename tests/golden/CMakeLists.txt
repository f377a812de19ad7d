# Golden-image regression: each tests/golden/scenes/NAME.scene is rendered and compared with
# references/NAME.exr (label golden). Failures leave NAME-actual.exr, NAME-reference.exr and NAME-diff.png in
# <build>/golden-out/. References change only through tests/golden/update-golden.sh (see README.md there).
add_executable(golden_check golden_check.cpp)
target_link_libraries(golden_check PRIVATE thrifty_gather)

file(GLOB golden_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.scene)
foreach(scene ${golden_scenes})
  get_filename_component(name ${scene} NAME_WE)
  set(reference ${CMAKE_CURRENT_SOURCE_DIR}/references/${name}.exr)
  add_test(NAME golden_${name}
           COMMAND golden_check $<TARGET_FILE:thrifty> ${scene} ${reference} ${PROJECT_BINARY_DIR}/golden-out)
  set_tests_properties(golden_${name} PROPERTIES LABELS golden TIMEOUT 300)
endforeach()

add_custom_target(update-golden
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/update-golden.sh $<TARGET_FILE:thrifty>
  DEPENDS thrifty USES_TERMINAL
  COMMENT "Re-rendering the golden references")
