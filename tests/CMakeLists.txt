include(GoogleTest)
# Each area keeps its tests in its own subfolder.
foreach(area json material model scene render stability report viewer)
  add_subdirectory(${area})
endforeach()
if(NEUMIP_BUILD_REFERENCE)
  add_subdirectory(reference)
endif()
if(NEUMIP_BUILD_TRAINER)
  add_subdirectory(train)
endif()

# Golden renders are bit-identical across runs, llvmpipe thread counts and OSMesa vs EGL.
add_test(NAME determinism COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-determinism.sh)
set_tests_properties(determinism PROPERTIES ENVIRONMENT "NEUMIP_CAPTURE=$<TARGET_FILE:neumip-capture>" LABELS gl)
