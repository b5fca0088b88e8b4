# Tests of the trainer (LibTorch): lookup gradients, forward pass == model/evaluate, export round
# trip, a smoke run on a synthetic dataset, and the errors of bad datasets.
# Torch's imported targets are local to the directory that finds the package.
find_package(Torch REQUIRED)

add_executable(train_tests
  synthetic_dataset.cpp lookup_test.cpp forward_test.cpp roundtrip_test.cpp smoke_test.cpp dataset_test.cpp
  target_blur_test.cpp query_dataset_test.cpp level_sampler_test.cpp features_test.cpp loss_test.cpp parameter_average_test.cpp
  workers_test.cpp fused_mlp_test.cpp shell_quote_test.cpp)
target_include_directories(train_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(train_tests PRIVATE neumip_train neumip_model neumip_imaging GTest::gtest_main)
target_compile_options(train_tests PRIVATE -Wno-unused-parameter)
gtest_discover_tests(train_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS train)
