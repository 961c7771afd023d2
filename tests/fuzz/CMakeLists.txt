# libFuzzer targets (tools/fuzz builds them with clang, ASan and UBSan): one file each,
# named after what it feeds arbitrary input to.
set(P5SIM_FUZZ_TARGETS check_lines code_bytes obj_scene png_texture)
set(P5SIM_FUZZ_LIBS_check_lines p5_report)
set(P5SIM_FUZZ_LIBS_code_bytes p5_exec p5_timing)
set(P5SIM_FUZZ_LIBS_obj_scene p5_workloads)
set(P5SIM_FUZZ_LIBS_png_texture p5_workloads)
foreach(target ${P5SIM_FUZZ_TARGETS})
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${P5SIM_FUZZ_LIBS_${target}})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
