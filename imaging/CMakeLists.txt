add_library(neumip_imaging image.cpp periodic_blur.cpp tonemap.cpp metrics.cpp)
target_include_directories(neumip_imaging PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neumip_imaging PUBLIC OpenImageIO::OpenImageIO)
