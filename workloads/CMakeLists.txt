# The workloads do not depend on the simulator: the reference rasterizer, spans, scenes.
add_library(p5_workloads STATIC rasterizer.cpp reference_spans.cpp scene.cpp textures.cpp)
target_include_directories(p5_workloads PUBLIC ${CMAKE_SOURCE_DIR})
