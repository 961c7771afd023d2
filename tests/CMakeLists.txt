find_package(GTest REQUIRED)
pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)

# Shared helpers: inline NASM for tests, the Unicorn oracle, snippets through the pipeline.
add_library(p5_test_support STATIC support/nasm_snippet.cpp support/unicorn_oracle.cpp
                                   support/timing_harness.cpp)
target_include_directories(p5_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(p5_test_support PUBLIC p5_exec p5_timing PkgConfig::UNICORN GTest::gtest)

add_executable(p5_unit_tests
  decode/decoder_test.cpp
  decode/program_test.cpp
  decode/front_end_test.cpp
  exec/memory_test.cpp
  exec/executor_test.cpp
  exec/rep_string_test.cpp
  exec/predecode_cache_test.cpp
  exec/x87_test.cpp
  exec/x87_soft_test.cpp
  timing/pairing_test.cpp
  timing/agi_test.cpp
  timing/btb_test.cpp
  timing/pipeline_test.cpp
  timing/instruction_clocks_test.cpp
  timing/memory_test.cpp
  timing/rep_string_test.cpp
  workloads/rasterizer_test.cpp
  workloads/scene_test.cpp
  workloads/png_io_test.cpp
  workloads/texel_error_test.cpp
  workloads/palmer_span_test.cpp
  workloads/fpu_math_test.cpp
  workloads/perspective_test.cpp
  report/checks_test.cpp
  timing/replay_equivalence_test.cpp
  timing/fp_rules_test.cpp
  timing/random_loop_replay_test.cpp
  timing/replay_lookup_test.cpp
  report/analysis_test.cpp
  report/render_pictures_test.cpp)
target_link_libraries(p5_unit_tests PRIVATE p5_test_support p5_sequence_generator p5_workloads
                                            p5_report p5_driver GTest::gtest_main)
target_compile_definitions(p5_unit_tests PRIVATE
  P5SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Random instruction sequences: the differential tests' input, and loops for the replay test.
add_library(p5_sequence_generator STATIC diff/sequence_generator.cpp)
target_include_directories(p5_sequence_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(p5_sequence_generator PUBLIC p5_exec fmt::fmt)

add_executable(p5_diff_tests diff/diff_test.cpp diff/x87_oracle_test.cpp)
target_link_libraries(p5_diff_tests PRIVATE p5_test_support p5_sequence_generator GTest::gtest_main)
target_compile_definitions(p5_diff_tests PRIVATE
  P5SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" P5SIM_ASM_BUILD_DIR="${CMAKE_BINARY_DIR}/asm")
add_dependencies(p5_diff_tests p5sim_asm)

# Every asm/ loop with a `span` routine on every built-in scene, through RenderSession.
add_executable(p5_render_tests workloads/render_loops_test.cpp)
target_link_libraries(p5_render_tests PRIVATE p5_driver GTest::gtest_main)
target_include_directories(p5_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(p5_render_tests PRIVATE P5SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

include(GoogleTest)
gtest_discover_tests(p5_unit_tests PROPERTIES LABELS unit)
gtest_discover_tests(p5_diff_tests PROPERTIES LABELS diff)
# Listed when ctest runs, so that a loop added to asm/ after the build is tested too.
gtest_discover_tests(p5_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render)

# The CLI end to end: exit codes and error messages, one test per tests/cli/*_test.sh.
file(GLOB P5SIM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.sh)
foreach(script ${P5SIM_CLI_TESTS})
  get_filename_component(script_name ${script} NAME_WE)
  add_test(NAME ${script_name} COMMAND ${script} $<TARGET_FILE:p5sim> ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  set_tests_properties(${script_name} PROPERTIES LABELS cli)
  if(P5SIM_SANITIZE)
    set_tests_properties(${script_name} PROPERTIES ENVIRONMENT P5SIM_SANITIZED=1)
  endif()
endforeach()

# Golden files of the analyze text views.
add_test(NAME golden_views COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_test.sh
         $<TARGET_FILE:p5sim> ${CMAKE_SOURCE_DIR})

# The cycle expectations written in every asm/ file (`; RUN:` / `; CHECK:`, `// RUN:` in
# C), one test per file, so that a moved prediction names its file.
file(GLOB_RECURSE P5SIM_CHECKED_ASM CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/asm/*.asm
     ${CMAKE_SOURCE_DIR}/asm/*.c)
foreach(asm_file ${P5SIM_CHECKED_ASM})
  # A C file of asm/ that is not a loop (asm/triangle.c) has no RUN lines to check.
  file(STRINGS ${asm_file} run_lines REGEX "^// RUN:")
  if(asm_file MATCHES "\\.c$" AND NOT run_lines)
    continue()
  endif()
  file(RELATIVE_PATH asm_path ${CMAKE_SOURCE_DIR} ${asm_file})
  string(REGEX REPLACE "^asm/(.*)\\.(asm|c)$" "\\1" asm_name "${asm_path}")
  string(REPLACE "/" "_" asm_name "${asm_name}")
  add_test(NAME check_${asm_name} COMMAND p5sim check ${asm_path}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(check_${asm_name} PROPERTIES LABELS check)
endforeach()

# The outputs embedded in the docs, rerun from the source tree.
foreach(doc pairing json ci)
  add_test(NAME ${doc}_doc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_outputs_test.sh
           $<TARGET_FILE:p5sim> ${CMAKE_SOURCE_DIR} docs/${doc}.md)
endforeach()
add_test(NAME readme_doc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_outputs_test.sh
         $<TARGET_FILE:p5sim> ${CMAKE_SOURCE_DIR} README.md)
# The pictures the README shows, redrawn.
add_test(NAME readme_pictures_doc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_pictures_test.sh
         $<TARGET_FILE:p5sim> ${CMAKE_SOURCE_DIR} README.md)

# The same inputs give byte-identical reports (two concurrent runs of every asm/ file).
add_test(NAME determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism/determinism_test.sh
         $<TARGET_FILE:p5sim> ${CMAKE_SOURCE_DIR})
