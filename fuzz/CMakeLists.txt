# libFuzzer targets (the fuzz preset: clang-14, -fsanitize=fuzzer,address,undefined), one per
# untrusted input. `./dev fuzz [SECONDS]` builds and runs them (docs/testing.md, "Fuzzing").
add_custom_target(ryan_fuzz)
function(ryan_fuzz_target name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(ryan_fuzz fuzz_${name})
endfunction()

ryan_fuzz_target(gltf ryan_scene)
ryan_fuzz_target(glb ryan_scene)
ryan_fuzz_target(shot ryan_shot)
ryan_fuzz_target(curve ryan_shot)
