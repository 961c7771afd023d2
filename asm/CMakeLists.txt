# Every asm/*.asm is assembled at build time as flat 32-bit code at the load address, with
# its symbol map and listing, exactly as `p5sim` assembles a user's file at run time.
file(GLOB P5SIM_ASM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.asm)
file(GLOB P5SIM_ASM_INCLUDES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.inc)
set(P5SIM_ASM_OUTPUTS)
foreach(src ${P5SIM_ASM_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  set(out ${CMAKE_BINARY_DIR}/asm/${name})
  add_custom_command(
    OUTPUT ${out}.bin ${out}.map ${out}.lst
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/asm
    COMMAND ${NASM_EXECUTABLE} -f bin --before "bits 32" --before "org ${P5SIM_LOAD_ADDRESS}"
            --before "[map all ${out}.map]" -i ${CMAKE_CURRENT_SOURCE_DIR}/
            -l ${out}.lst -o ${out}.bin ${src}
    DEPENDS ${src} ${P5SIM_ASM_INCLUDES}
    COMMENT "nasm ${name}.asm"
    VERBATIM)
  list(APPEND P5SIM_ASM_OUTPUTS ${out}.bin)
endforeach()
add_custom_target(p5sim_asm ALL DEPENDS ${P5SIM_ASM_OUTPUTS})
set(P5SIM_ASM_SOURCES ${P5SIM_ASM_SOURCES} PARENT_SCOPE)
