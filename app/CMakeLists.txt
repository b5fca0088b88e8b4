add_executable(neumip-capture capture.cpp)
target_link_libraries(neumip-capture PRIVATE neumip_render CLI11::CLI11)

add_executable(neumip-make-test-material make_test_material.cpp)
target_link_libraries(neumip-make-test-material PRIVATE neumip_material CLI11::CLI11)
