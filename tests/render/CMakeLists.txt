add_executable(render_tests gl_vs_cpu_test.cpp)
target_link_libraries(render_tests PRIVATE neumip_render neumip_model GTest::gtest_main)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
