# The classic non-neural baseline's maps, baked from a material source with the reference
# renderer's ray queries (so it needs Embree); its shader lives in glsl/classic.frag.
add_library(neumip_classic STATIC classic_bake.cpp)
target_include_directories(neumip_classic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_classic PUBLIC neumip_reference_lib neumip_material)
