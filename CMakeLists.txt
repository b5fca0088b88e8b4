cmake_minimum_required(VERSION 3.22)
project(neumip-gl LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The viewer and capture tools need neither LibTorch nor Embree; these switch off the parts
# that do.
option(NEUMIP_BUILD_REFERENCE "Build the Embree reference renderer (reference/)" ON)
option(NEUMIP_BUILD_TRAINER "Build the LibTorch trainer (train/)" ON)

find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4 even when OpenCV is not installed;
# keep only the include folders that exist.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)

enable_testing()

add_subdirectory(json)
add_subdirectory(imaging)
add_subdirectory(material)
add_subdirectory(model)
add_subdirectory(scene)
add_subdirectory(meshes)
add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(viewer)
add_subdirectory(app)
add_subdirectory(report)
if(NEUMIP_BUILD_REFERENCE)
  add_subdirectory(reference)
  add_subdirectory(classic)
endif()
if(NEUMIP_BUILD_TRAINER)
  add_subdirectory(train)
endif()
add_subdirectory(tests)
