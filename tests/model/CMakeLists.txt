add_executable(model_tests horizon_test.cpp light_read_test.cpp offset_march_test.cpp)
target_compile_definitions(model_tests PRIVATE NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(model_tests PRIVATE neumip_model neumip_material GTest::gtest_main)
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)
