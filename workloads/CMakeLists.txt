# The workloads do not depend on the simulator: the reference rasterizer, spans, scenes,
# textures and picture files.
find_package(PNG REQUIRED)
add_library(p5_workloads STATIC rasterizer.cpp reference_spans.cpp scene.cpp textures.cpp
                                png_io.cpp texel_error.cpp fpu_math.cpp perspective.cpp)
target_include_directories(p5_workloads PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(p5_workloads PRIVATE PNG::PNG)
