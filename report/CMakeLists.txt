# neumip-report: error against run time (docs/report.md). Needs the reference renderer.
if(NOT NEUMIP_BUILD_REFERENCE)
  message(STATUS "neumip-report needs the reference renderer (NEUMIP_BUILD_REFERENCE): skipped")
  return()
endif()
add_library(neumip_report_lib STATIC ssim.cpp error_measures.cpp reference_cache.cpp shot_level.cpp variants.cpp)
target_include_directories(neumip_report_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_report_lib PUBLIC neumip_imaging neumip_scene neumip_material neumip_reference_lib neumip_json fmt::fmt nlohmann_json::nlohmann_json)

# The run itself: evaluation, timed frames and writers (they need the renderer and the classic bake).
add_library(neumip_report_run STATIC evaluation.cpp sphere_views.cpp timing_runs.cpp writers.cpp)
target_link_libraries(neumip_report_run PUBLIC neumip_report_lib neumip_classic neumip_render)

add_executable(neumip-report main.cpp)
target_link_libraries(neumip-report PRIVATE neumip_report_run CLI11::CLI11)
target_compile_definitions(neumip-report PRIVATE NEUMIP_REFERENCE="$<TARGET_FILE:neumip-reference>" NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(neumip-report neumip-reference)
