add_executable(material_tests material_test.cpp layout_test.cpp)
target_compile_definitions(material_tests PRIVATE NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(material_tests PRIVATE neumip_material neumip_imaging GTest::gtest_main)
gtest_discover_tests(material_tests DISCOVERY_TIMEOUT 60)
