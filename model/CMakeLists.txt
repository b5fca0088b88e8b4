add_library(neumip_model pyramid.cpp mlp.cpp offset.cpp decoder.cpp evaluate.cpp)
target_include_directories(neumip_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_model PUBLIC neumip_material glm::glm)
