cmake_minimum_required(VERSION 3.25)
project(ryanrender VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(RYAN_WERROR "Treat warnings as errors (CI builds with it on)" ON)
option(RYAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RYAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RYAN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RYAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)

include(cmake/Dependencies.cmake)

add_library(ryan_warnings INTERFACE)
target_compile_options(ryan_warnings INTERFACE -Wall -Wextra $<$<BOOL:${RYAN_WERROR}>:-Werror>)
# The vector loops combine boolean masks with `&` on purpose (no branch, so they vectorise).
target_compile_options(ryan_warnings INTERFACE
                       $<$<CXX_COMPILER_ID:Clang>:-Wno-bitwise-instead-of-logical>)
if(RYAN_SANITIZE)
  target_compile_options(ryan_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s std::regex/std::function once the
  # sanitizers instrument them (GCC bug 105562); the release build keeps the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(ryan_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  target_link_options(ryan_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(RYAN_FUZZ)
  target_compile_options(ryan_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Public headers (include/ryan/), one concept a header.
add_library(ryan_headers INTERFACE)
target_include_directories(ryan_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ryan_headers INTERFACE glm::glm fmt::fmt ryan_warnings)
target_compile_definitions(ryan_headers INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL
                                                  RYAN_VERSION="${PROJECT_VERSION}")

# One static library per pipeline stage (README.md "Layout"). Linking is the layering:
# only ryan_trace sees Embree, only ryan_io sees OpenImageIO and OpenColorIO (in its module,
# ryan_oiio), only ryan_scene tinygltf.
function(ryan_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT _src)  # a stage still being written
    set(_src ${CMAKE_CURRENT_SOURCE_DIR}/cmake/empty.cpp)
  endif()
  add_library(ryan_${name} STATIC ${_src})
  target_include_directories(ryan_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(ryan_${name} PUBLIC ryan_headers ${ARG_DEPS})
endfunction()

if(RYAN_FUZZ)
  # tinygltf's implementation compiled with coverage (fuzz/tinygltf.cpp), not Debian's .so.
  add_library(ryan_tinygltf STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/tinygltf.cpp)
  target_compile_options(ryan_tinygltf PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_libraries(ryan_tinygltf PUBLIC PkgConfig::STB nlohmann_json::nlohmann_json)
  set(RYAN_TINYGLTF ryan_tinygltf)
else()
  set(RYAN_TINYGLTF TinyGLTF::TinyGLTF)
endif()
ryan_stage(scene DEPS ${RYAN_TINYGLTF} PkgConfig::STB)
ryan_stage(projection DEPS ryan_scene Eigen3::Eigen OpenMP::OpenMP_CXX)
# The deformation's vertex loops (src/projection/deform.cpp, weights.cpp) vectorise only when
# sqrt need not set errno and a comparison or division may run where its result is discarded.
# Neither changes a value (no reassociation, no contraction, no finite-math assumption).
target_compile_options(ryan_projection PRIVATE -fno-math-errno -fno-trapping-math)
ryan_stage(geometry DEPS ryan_scene OpenSubdiv::osdCPU OpenMP::OpenMP_CXX)
ryan_stage(shot DEPS ryan_scene ryan_projection ryan_geometry yaml-cpp PkgConfig::LIBYAML)
ryan_stage(trace DEPS ryan_scene embree TBB::tbb)
ryan_stage(shade DEPS ryan_scene ryan_trace ryan_io)
# The 8-lane BRDF (src/shade/bsdf_lanes.cpp) vectorises on the same terms as the
# deformation's loops above: no value changes.
target_compile_options(ryan_shade PRIVATE -fno-math-errno -fno-trapping-math)
ryan_stage(io DEPS OpenEXR::OpenEXR nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# OpenImageIO and OpenColorIO in a module loaded on first use (src/io/oiio_module.h,
# docs/rendering.md "Start-up"): linking OpenImageIO would cost every process ~0.3 s of
# relocations before main(), and only a PNG preview or a textured material calls them.
file(GLOB _oiio_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/oiio/*.cpp)
add_library(ryan_oiio MODULE ${_oiio_src})
target_link_libraries(ryan_oiio PRIVATE OpenImageIO::OpenImageIO PkgConfig::OpenColorIO
                                        ryan_warnings)
target_include_directories(ryan_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(ryan_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden
                                           LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
include(GNUInstallDirs)  # cmake/Install.cmake installs the module there
file(RELATIVE_PATH _oiio_rel ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/ryanrender/libryan_oiio.so)
target_compile_definitions(ryan_io PRIVATE RYAN_OIIO_MODULE_INSTALLED="${_oiio_rel}"
                                           RYAN_OIIO_MODULE_BUILT="$<TARGET_FILE:ryan_oiio>")
add_dependencies(ryan_io ryan_oiio)
ryan_stage(render DEPS ryan_scene ryan_shot ryan_projection ryan_geometry ryan_trace ryan_shade
                       ryan_io OpenMP::OpenMP_CXX)
# The packets' camera rays (src/render/camera_rays.h): as ryan_shade.
target_compile_options(ryan_render PRIVATE -fno-math-errno -fno-trapping-math)

# The command line: its string parsers in ryan_cli (the tests link them), main() beside them.
add_library(ryan_cli STATIC src/cli/arguments.cpp)
target_include_directories(ryan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ryan_cli PUBLIC ryan_render)
add_executable(ryanrender src/cli/main.cpp)
target_link_libraries(ryanrender PRIVATE ryan_cli CLI11::CLI11)
include(cmake/Install.cmake)

if(RYAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RYAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(tools)
if(RYAN_FUZZ)
  add_subdirectory(fuzz)
endif()
