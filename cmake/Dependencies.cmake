# Every dependency comes from Debian 12's packages (tools/install-deps.sh).
find_package(embree 3.13 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
find_package(OpenEXR 3.1 CONFIG REQUIRED)
# The PNG preview's view transforms. Debian puts OpenColorIOConfig.cmake straight in
# /usr/share/cmake, where find_package does not look: pkg-config finds it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
# stb_image, the decoder inside Debian's tinygltf: the loader reads image headers with it
# before anything is decoded (a texture memory budget).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# libyaml: the shot parser's strict second reading of the YAML (src/shot/yaml_syntax.h).
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(OpenSubdiv 3.5 REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # --stats JSON; ships with tinygltf
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(RYAN_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(RYAN_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()

# Debian's OpenImageIO target names /usr/include/opencv4, which does not exist
# unless libopencv-dev is installed: drop include directories that are absent.
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_dirs OpenImageIO::OpenImageIO ${_prop})
  if(_dirs)
    set(_kept "")
    foreach(_d IN LISTS _dirs)
      if(EXISTS "${_d}" OR _d MATCHES "^\\$<")
        list(APPEND _kept "${_d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_prop} "${_kept}")
  endif()
endforeach()
