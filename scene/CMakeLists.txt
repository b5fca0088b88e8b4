add_library(neumip_scene scene.cpp)
target_include_directories(neumip_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_scene PUBLIC nlohmann_json::nlohmann_json glm::glm fmt::fmt PRIVATE neumip_json)
