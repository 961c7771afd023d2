# The command line as a library, so that the fuzz targets run it in their own process.
add_library(p5_cli STATIC p5sim.cpp render_command.cpp check_command.cpp machine_flags.cpp
                          cli_numbers.cpp)
target_link_libraries(p5_cli PUBLIC p5_driver CLI11::CLI11)
target_include_directories(p5_cli PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(p5_cli PRIVATE P5SIM_ASM_DIR="${CMAKE_SOURCE_DIR}/asm")

add_executable(p5sim main.cpp)
target_link_libraries(p5sim PRIVATE p5_cli)
set_target_properties(p5sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
