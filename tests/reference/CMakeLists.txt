# Tests of the reference renderer (each a few seconds at tiny resolutions).
foreach(name shading_test shadow_test periodicity_test footprint_blur_test determinism_test source_errors_test scene_render_test sampler_test query_dataset_test sphere_render_test surface_features_test)
  add_executable(reference_${name} ${name}.cpp)
  target_link_libraries(reference_${name} PRIVATE neumip_reference_lib GTest::gtest_main)
  gtest_discover_tests(reference_${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS reference)
endforeach()
# The shipped material sources, for the tests that check them.
target_compile_definitions(reference_periodicity_test PRIVATE NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The classic baseline's maps and shader against the reference's definitions (needs GL too).
add_executable(reference_classic_bake_test classic_bake_test.cpp)
target_include_directories(reference_classic_bake_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_link_libraries(reference_classic_bake_test PRIVATE neumip_classic neumip_render GTest::gtest_main)
gtest_discover_tests(reference_classic_bake_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "reference;gl")
