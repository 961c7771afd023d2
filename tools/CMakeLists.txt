add_executable(p5sim p5sim.cpp)
target_link_libraries(p5sim PRIVATE p5_driver CLI11::CLI11)
target_compile_definitions(p5sim PRIVATE P5SIM_ASM_DIR="${CMAKE_SOURCE_DIR}/asm")
set_target_properties(p5sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
