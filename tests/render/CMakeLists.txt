add_executable(render_tests gl_vs_cpu_test.cpp golden_test.cpp footprint_test.cpp capture_cli_test.cpp specialisation_test.cpp classic_test.cpp
                            program_key_test.cpp gl_objects_test.cpp image_checks_test.cpp passes_test.cpp)
target_compile_definitions(render_tests PRIVATE NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               NEUMIP_CAPTURE="$<TARGET_FILE:neumip-capture>")
target_link_libraries(render_tests PRIVATE neumip_render neumip_model GTest::gtest_main)
add_dependencies(render_tests neumip-capture)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
