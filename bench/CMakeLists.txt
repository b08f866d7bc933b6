file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src IN LISTS _bench)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE ryan_render benchmark::benchmark)
  # tests/: the mesh builders the benchmarks share with the tests (tests/support/mesh_shapes.h).
  target_include_directories(${_name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  # bench_shot reads a bundled shot (scenes/).
  target_compile_definitions(${_name} PRIVATE RYAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
