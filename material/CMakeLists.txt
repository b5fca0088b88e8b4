add_library(neumip_material layout.cpp material.cpp classic_material.cpp texture_io.cpp test_material.cpp)
target_include_directories(neumip_material PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_material PUBLIC nlohmann_json::nlohmann_json fmt::fmt OpenImageIO::OpenImageIO PRIVATE neumip_json)
