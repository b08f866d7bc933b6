# `cmake --install` into a temporary prefix, and the files it must put there (README
# "Install", cmake/Install.cmake). 77 means skipped: no help2man, so no man page to check.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "install test: no Python 3 interpreter, skipped")
  return()
endif()
if(RYAN_HAVE_MAN_PAGE)
  set(_man yes)
else()
  set(_man no)
endif()
add_test(NAME install.prefix
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.py
    --build ${CMAKE_BINARY_DIR} --source ${CMAKE_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work
    --man ${_man})
set_tests_properties(install.prefix PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 300)
