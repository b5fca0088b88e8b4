# The GLSL files are compiled into the binaries (no install paths to find at run time).
set(GLSL_FILES guards.glsl frame.glsl pyramid.glsl offset.glsl light_read.glsl decoder.glsl surface_point.glsl pass_inputs.glsl brdf.glsl neumip.frag classic.frag surface.frag mesh.vert fullscreen.vert display.frag)
set(GLSL_HEADER "#pragma once\n// Generated from glsl/ by render/CMakeLists.txt.\nnamespace neumip::glsl {\n")
foreach(f ${GLSL_FILES})
  file(READ ${PROJECT_SOURCE_DIR}/glsl/${f} content)
  string(MAKE_C_IDENTIFIER ${f} id)
  string(REGEX REPLACE "_glsl$" "" id ${id})
  string(APPEND GLSL_HEADER "inline constexpr const char* ${id} = R\"glsl(${content})glsl\";\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/${f})
endforeach()
string(APPEND GLSL_HEADER "}  // namespace neumip::glsl\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/glsl_sources.h CONTENT "${GLSL_HEADER}" @ONLY)

# Medians, the process CPU clock and the interleaved timing loop, without GL (render/timing.h).
add_library(neumip_timing STATIC timing.cpp)
target_include_directories(neumip_timing PUBLIC ${PROJECT_SOURCE_DIR})

add_library(neumip_render shader_source.cpp gpu_material.cpp renderer.cpp program_key.cpp)
target_include_directories(neumip_render PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(neumip_render PUBLIC neumip_gl neumip_material neumip_scene neumip_meshes neumip_imaging neumip_timing)
