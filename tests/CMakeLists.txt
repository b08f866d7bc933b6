include(GoogleTest)

# Paths the tests read. The shared glTF samples sit beside the checkout
# (../shared/gltf-samples); a user's clone has none and those tests skip.
set(RYAN_GLTF_SAMPLES "${CMAKE_SOURCE_DIR}/../shared/gltf-samples" CACHE PATH
    "Folder of the Khronos glTF sample models used by the tests")

add_library(ryan_test_support INTERFACE)
target_include_directories(ryan_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ryan_test_support INTERFACE
  RYAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RYAN_GLTF_SAMPLES="${RYAN_GLTF_SAMPLES}"
  RYAN_BINARY_DIR="${CMAKE_BINARY_DIR}"
  RYAN_CLI="$<TARGET_FILE:ryanrender>")
# The tests read images back with OpenImageIO (the renderer itself only loads it to write PNG).
target_link_libraries(ryan_test_support INTERFACE GTest::gtest_main GTest::gmock
                                                  OpenImageIO::OpenImageIO)

# One unit-test binary per stage: tests/unit/<stage>/*.cpp, labelled "unit".
function(ryan_unit_tests stage)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${stage}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(ryan_${stage}_tests ${_src})
  target_link_libraries(ryan_${stage}_tests PRIVATE ryan_${stage} ryan_test_support ${ARGN})
  target_include_directories(ryan_${stage}_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
  gtest_discover_tests(ryan_${stage}_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

ryan_unit_tests(scene)
ryan_unit_tests(shot)
ryan_unit_tests(projection)
ryan_unit_tests(trace)
ryan_unit_tests(shade)
ryan_unit_tests(geometry)
ryan_unit_tests(io PkgConfig::OpenColorIO)  # view_transform_test validates the config
ryan_unit_tests(render ryan_cli)  # overview_test parses --view
ryan_unit_tests(cli)

# Golden images and end-to-end runs of the CLI: the release build runs them; the
# sanitizer build (RYAN_BUILD_SYSTEM_TESTS=OFF) runs only the unit tests.
option(RYAN_BUILD_SYSTEM_TESTS "Build the golden-image and end-to-end tests" ON)
if(NOT RYAN_BUILD_SYSTEM_TESTS)
  return()
endif()
foreach(_kind golden e2e)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_kind}/*.cpp)
  if(_src)
    add_executable(ryan_${_kind}_tests ${_src})
    target_link_libraries(ryan_${_kind}_tests PRIVATE ryan_render ryan_test_support)
    target_include_directories(ryan_${_kind}_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
    add_dependencies(ryan_${_kind}_tests ryanrender)
    gtest_discover_tests(ryan_${_kind}_tests PROPERTIES LABELS ${_kind} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
# The authoring walkthrough's character (tools/make_character.cpp): the bare-glTF and
# docs/authoring.md tests generate it.
target_compile_definitions(ryan_e2e_tests PRIVATE
  RYAN_MAKE_CHARACTER="$<TARGET_FILE:make_character>")
add_dependencies(ryan_e2e_tests make_character)

# Farm templates and preview tools, driven from Python (tests/farm/).
add_subdirectory(farm)
# cmake --install into a temporary prefix (tests/install/).
add_subdirectory(install)
# The Blender add-on, in a headless Blender and with pytest (tests/blender/).
add_subdirectory(blender)
