# Runs `thrifty check SCENE` and passes only if it ends with exit status 2 and an "error:" line within the
# time ctest allows: a saved fuzzer input that once hung must now stop at one of the parse-wide budgets.
# Usage: cmake -DTHRIFTY=<binary> -DSCENE=<file> -P run_expect_error.cmake
execute_process(COMMAND ${THRIFTY} check ${SCENE} RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got '${status}'\n${err}")
endif()
if(NOT err MATCHES ": error: ")
  message(FATAL_ERROR "expected an error diagnostic, got:\n${err}")
endif()
message(STATUS "${err}")
