add_executable(viewer_unit_tests light_mapping_test.cpp orbit_camera_test.cpp material_catalog_test.cpp rolling_median_test.cpp)
target_link_libraries(viewer_unit_tests PRIVATE neumip_viewer_core GTest::gtest_main)
gtest_discover_tests(viewer_unit_tests DISCOVERY_TIMEOUT 60)

# Starts neumip-view under Xvfb and compares its screenshots with neumip-capture's image.
add_executable(viewer_screenshot_test screenshot_test.cpp)
target_link_libraries(viewer_screenshot_test PRIVATE neumip_material neumip_imaging GTest::gtest_main)
target_compile_definitions(viewer_screenshot_test PRIVATE NEUMIP_VIEW_EXE="$<TARGET_FILE:neumip-view>"
                                                          NEUMIP_CAPTURE_EXE="$<TARGET_FILE:neumip-capture>")
add_dependencies(viewer_screenshot_test neumip-view neumip-capture)
gtest_discover_tests(viewer_screenshot_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "gl;xvfb" TIMEOUT 120)
