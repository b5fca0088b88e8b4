# The trainer: the only part of the project that links LibTorch.
find_package(Torch REQUIRED)

add_library(neumip_train STATIC
  dataset.cpp progress.cpp threads.cpp texture_lookup.cpp fused_mlp.cpp latent_blur.cpp model.cpp target_blur.cpp checkpoint.cpp loss.cpp trainer.cpp
  bench.cpp parameter_average.cpp workers.cpp)
target_include_directories(neumip_train PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_train PUBLIC neumip_material neumip_imaging ${TORCH_LIBRARIES} fmt::fmt
  nlohmann_json::nlohmann_json glm::glm ${CMAKE_DL_LIBS} PRIVATE neumip_json neumip_timing)
# LibTorch's headers trip -Wextra in ways that are not ours.
target_compile_options(neumip_train PRIVATE -Wno-unused-parameter)

add_executable(neumip-train main.cpp)
target_link_libraries(neumip-train PRIVATE neumip_train CLI11::CLI11)
