# libFuzzer targets (tools/fuzz builds them with clang, ASan and UBSan): one file each,
# named after what it feeds arbitrary input to.
set(P5SIM_FUZZ_TARGETS check_lines code_bytes command_line linked_image nasm_output obj_scene
                       png_texture run_analyze)
set(P5SIM_FUZZ_LIBS_check_lines p5_report)
set(P5SIM_FUZZ_LIBS_code_bytes p5_exec p5_timing)
set(P5SIM_FUZZ_LIBS_command_line p5_cli)
set(P5SIM_FUZZ_LIBS_linked_image p5_decode)
set(P5SIM_FUZZ_LIBS_nasm_output p5_decode)
set(P5SIM_FUZZ_LIBS_obj_scene p5_workloads)
set(P5SIM_FUZZ_LIBS_png_texture p5_workloads)
set(P5SIM_FUZZ_LIBS_run_analyze p5_cli)
foreach(target ${P5SIM_FUZZ_TARGETS})
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${P5SIM_FUZZ_LIBS_${target}})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE P5SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
