add_executable(stability_tests stability_test.cpp)
target_compile_definitions(stability_tests PRIVATE NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(stability_tests PRIVATE neumip_render neumip_model GTest::gtest_main)
gtest_discover_tests(stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
