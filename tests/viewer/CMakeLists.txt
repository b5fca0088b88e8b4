# Test names start with "viewer." (ctest -R viewer runs them all).
# The math tests need none of the image libraries: --as-needed drops the ~270 shared libraries
# OpenImageIO would load at every start (about a second each on this machine, per test).
add_executable(viewer_math_tests input_test.cpp light_mapping_test.cpp orbit_camera_test.cpp rolling_median_test.cpp
               interaction_scale_test.cpp frame_log_test.cpp input_script_test.cpp refine_cost_test.cpp)
target_link_libraries(viewer_math_tests PRIVATE neumip_viewer_core GTest::gtest_main)
target_link_options(viewer_math_tests PRIVATE -Wl,--as-needed)
gtest_discover_tests(viewer_math_tests TEST_PREFIX viewer. DISCOVERY_TIMEOUT 60)

add_executable(viewer_material_tests material_catalog_test.cpp)
target_link_libraries(viewer_material_tests PRIVATE neumip_viewer_core GTest::gtest_main)
gtest_discover_tests(viewer_material_tests TEST_PREFIX viewer. DISCOVERY_TIMEOUT 60)

# Starts neumip-view under Xvfb and compares its screenshots with neumip-capture's image. One at a
# time: two "xvfb-run -a" started together can pick the same display number.
add_executable(viewer_screenshot_test screenshot_test.cpp)
target_link_libraries(viewer_screenshot_test PRIVATE neumip_material neumip_imaging GTest::gtest_main)
target_compile_definitions(viewer_screenshot_test PRIVATE NEUMIP_VIEW_EXE="$<TARGET_FILE:neumip-view>"
                                                          NEUMIP_CAPTURE_EXE="$<TARGET_FILE:neumip-capture>")
add_dependencies(viewer_screenshot_test neumip-view neumip-capture)
gtest_discover_tests(viewer_screenshot_test TEST_PREFIX viewer. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl TIMEOUT 120 RESOURCE_LOCK xvfb)

# neumip-view --input-script under Xvfb (reduced frames, refine, background compile, frame log).
add_executable(viewer_interaction_test interaction_test.cpp)
target_link_libraries(viewer_interaction_test PRIVATE neumip_material GTest::gtest_main)
target_compile_definitions(viewer_interaction_test PRIVATE NEUMIP_VIEW_EXE="$<TARGET_FILE:neumip-view>")
add_dependencies(viewer_interaction_test neumip-view)
gtest_discover_tests(viewer_interaction_test TEST_PREFIX viewer. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl TIMEOUT 120 RESOURCE_LOCK xvfb)
