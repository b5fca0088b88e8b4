add_executable(neumip-capture capture.cpp)
target_link_libraries(neumip-capture PRIVATE neumip_render CLI11::CLI11)

add_executable(neumip-make-test-material make_test_material.cpp)
target_link_libraries(neumip-make-test-material PRIVATE neumip_material CLI11::CLI11)

add_executable(neumip-offset-depth offset_depth.cpp)
target_link_libraries(neumip-offset-depth PRIVATE neumip_model neumip_material)

add_executable(neumip-view view.cpp)
target_link_libraries(neumip-view PRIVATE neumip_viewer CLI11::CLI11)
target_compile_definitions(neumip-view PRIVATE NEUMIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(neumip-bench bench.cpp bare_network.cpp)
target_link_libraries(neumip-bench PRIVATE neumip_render CLI11::CLI11)
