# The Blender add-on (docs/blender.md): the plain-Python unit tests of the shot writer
# (pytest) and headless Blender runs of the add-on, one ctest case each, labelled
# "blender". 77 means skipped: pytest or blender is not installed (tools/install-deps.sh
# installs both, so ./dev test runs them).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "blender tests: no Python 3 interpreter, skipped")
  return()
endif()
foreach(_case shot-writer export render lackey-view roundtrip zip-install light-units spot-cone exposure)
  add_test(NAME blender.${_case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blender_test.py ${_case}
      --cli $<TARGET_FILE:ryanrender> --source ${CMAKE_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(blender.${_case} PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
