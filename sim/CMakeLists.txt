# One static library per module; link edges follow the data flow (DESIGN.md).
add_library(p5_core STATIC core/reg.cpp core/diag.cpp core/machine_config.cpp)
target_include_directories(p5_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(p5_decode STATIC decode/insn.cpp decode/decoder.cpp decode/reg_fixups.cpp
                             decode/program.cpp decode/timing_class.cpp decode/x87_forms.cpp
                             decode/fp_facts.cpp decode/tool_run.cpp decode/front_end.cpp)
target_link_libraries(p5_decode PUBLIC p5_core fmt::fmt PRIVATE PkgConfig::CAPSTONE)

add_library(p5_exec STATIC exec/memory.cpp exec/predecode_cache.cpp exec/executor.cpp
                           exec/alu.cpp exec/data.cpp exec/bits.cpp exec/shift.cpp
                           exec/mul.cpp exec/stack.cpp exec/branch.cpp exec/string.cpp
                           exec/system.cpp exec/x87.cpp exec/x87_host.cpp
                           exec/x87_soft.cpp)
target_link_libraries(p5_exec PUBLIC p5_decode)

add_library(p5_driver STATIC driver/run_session.cpp driver/static_code.cpp driver/analyze_session.cpp
                             driver/ablations.cpp driver/render_session.cpp)
target_link_libraries(p5_driver PUBLIC p5_exec p5_timing p5_report p5_workloads
                                       nlohmann_json::nlohmann_json)

# What the pipeline emits (records, stall reasons, verdicts): views need only this.
add_library(p5_records STATIC timing/stall_reason.cpp timing/pair_verdict.cpp)
target_link_libraries(p5_records PUBLIC p5_decode)

add_library(p5_timing STATIC timing/pairing.cpp timing/btb.cpp timing/cache_tags.cpp
                             timing/memory_hierarchy.cpp timing/branch_resolver.cpp
                             timing/memory_charge.cpp timing/slot_rules.cpp timing/fp_rules.cpp
                             timing/pipeline.cpp
                             timing/replay/charge_memo.cpp timing/replay/bulk_teller.cpp
                             timing/replay/steady_trace.cpp)
target_link_libraries(p5_timing PUBLIC p5_exec p5_records)

add_library(p5_report STATIC report/analysis.cpp report/text_views.cpp report/json_report.cpp
                             report/view_registry.cpp report/analyze_report.cpp
                             report/render_report.cpp report/run_report.cpp
                             report/checks.cpp)
target_link_libraries(p5_report PUBLIC p5_records p5_workloads nlohmann_json::nlohmann_json)
target_compile_definitions(p5_report PUBLIC P5SIM_VERSION="${PROJECT_VERSION}")
