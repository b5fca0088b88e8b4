# neumip-view's library: the parts without a window (mouse mapping, orbit math, material
# catalogue) in neumip_viewer_core for the unit tests; the window, panel and frame loop in
# neumip_viewer.
find_package(PkgConfig REQUIRED)
# Debian's libimgui-dev ships a static libimgui.a that already holds the GLFW and OpenGL 3
# back ends (imgui_impl_glfw.o, imgui_impl_opengl3.o); their headers are in imgui/backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)

add_library(neumip_viewer_core input.cpp light_mapping.cpp orbit_camera.cpp material_catalog.cpp material_slot.cpp
            rolling_median.cpp interaction_scale.cpp input_script.cpp frame_log.cpp)
target_include_directories(neumip_viewer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_viewer_core PUBLIC neumip_scene neumip_material glm::glm fmt::fmt PRIVATE neumip_json)

add_library(neumip_viewer viewer_app.cpp panel.cpp gpu_timer.cpp screenshot.cpp launch_clock.cpp background_compiler.cpp)
target_include_directories(neumip_viewer PRIVATE /usr/include/imgui/backends)
target_compile_definitions(neumip_viewer PRIVATE GLFW_INCLUDE_NONE)
# The OpenGL 3 back end loads its GL functions itself with dlopen (imgui_impl_opengl3_loader.h).
target_link_libraries(neumip_viewer PUBLIC neumip_viewer_core neumip_render PRIVATE PkgConfig::IMGUI glfw Threads::Threads ${CMAKE_DL_LIBS})
