add_library(neumip_meshes mesh.cpp)
target_include_directories(neumip_meshes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_meshes PUBLIC glm::glm fmt::fmt)
