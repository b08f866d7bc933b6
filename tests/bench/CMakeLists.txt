# The benchmark scripts' parsing and tables (bench/*.py): plain-Python unit tests (unittest,
# no timing assertions), so a change to a script's output format fails here, not in the
# middle of a ten-minute ./dev bench.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "bench script tests: no Python 3 interpreter, skipped")
  return()
endif()
add_test(NAME bench.scripts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_scripts.py -v)
set_tests_properties(bench.scripts PROPERTIES LABELS bench TIMEOUT 60)
