# Reference renderer (Embree): material sources, periodic ray tracing, datasets, scene renders.
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(neumip_reference_lib STATIC
  brdf.cpp
  periodic_noise.cpp
  heightfield.cpp
  procedural_heightfields.cpp
  woven_yarn.cpp
  source.cpp
  periodic_scene.cpp
  transport.cpp
  footprint_image.cpp
  progress.cpp
  sampler.cpp
  dataset.cpp
  benchmark.cpp
  scene_render.cpp
  surface_features.cpp)
target_include_directories(neumip_reference_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_reference_lib PUBLIC neumip_imaging neumip_material neumip_scene embree nlohmann_json::nlohmann_json glm::glm Threads::Threads PRIVATE neumip_json)

add_executable(neumip-reference main.cpp)
target_link_libraries(neumip-reference PRIVATE neumip_reference_lib CLI11::CLI11)
