add_executable(json_tests field_reader_test.cpp)
target_link_libraries(json_tests PRIVATE neumip_json GTest::gtest_main)
gtest_discover_tests(json_tests)
