# Farm and preview tests (docs/farm.md, docs/preview.md): the Open Job Description template
# run by openjd-cli, the Slurm array script, the contact sheet and the MP4 preview. One
# Python script, one ctest case each; 77 means skipped (openjd-cli not installable offline,
# ffmpeg absent). openjd-cli goes into a venv under this build folder on first use.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "farm tests: no Python 3 interpreter, skipped")
  return()
endif()
foreach(_case openjd slurm contact-sheet mp4)
  add_test(NAME farm.${_case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.py ${_case}
      --cli $<TARGET_FILE:ryanrender> --source ${CMAKE_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(farm.${_case} PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
