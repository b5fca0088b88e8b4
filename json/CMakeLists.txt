# JSON field reading shared by every file format (material, scene, source, dataset): errors that
# name the file and the field, unknown keys refused (json/field_reader.h).
add_library(neumip_json STATIC field_reader.cpp)
target_include_directories(neumip_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_json PUBLIC nlohmann_json::nlohmann_json fmt::fmt)
