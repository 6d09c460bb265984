# Footprint report of the emitted solvers on Cortex-M (issue 5), printed as a Markdown table:
#   cmake -DSIZE=arm-none-eabi-size -DNM=arm-none-eabi-nm -DQEMU=qemu-system-arm -DDIR=<build>/tests/embed
#         -P tests/embed/footprint.cmake
# (or `cmake --build build --target embed_footprint`). Per variant and precision:
#   flash = .text + .rodata of the footprint image (examples/embed/footprint_main.cpp: the solver,
#           the libm functions it calls, startup; no test data), RAM = .data + .bss (static Input,
#           Workspace, Solution, Info), stack = the most solve() used over the recorded corner
#           cases, measured by painting the stack in the qemu runs of embed_check.
# Exits non-zero when the float dyn_coupled_hp25 misses the embedding goal (docs/embedding.md,
# "Footprint"): flash <= 64 000 B and RAM with the stack <= 48 000 B.
foreach(var SIZE NM QEMU DIR)
  if(NOT ${var})
    message(FATAL_ERROR "footprint.cmake: -D${var}=... is required")
  endif()
endforeach()

# Stack use per solver from the two qemu runs.
set(stack_log "")
foreach(run "mps2-an500;cortex-m7;embed_check_cm7.elf" "mps2-an386;cortex-m4;embed_check_cm4f.elf")
  list(GET run 0 machine)
  list(GET run 1 cpu)
  list(GET run 2 elf)
  execute_process(COMMAND ${QEMU} -M ${machine} -cpu ${cpu} -semihosting -nographic -monitor none -serial none
                          -kernel ${DIR}/${elf}
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120 RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${elf} failed under qemu (${rc}):\n${out}${err}")
  endif()
  string(APPEND stack_log "${out}${err}")
endforeach()

set(rows "")
foreach(entry "dyn_coupled_hp25;double;cm7;Cortex-M7, fpv5-d16" "dyn_coupled_hp25_float;float;cm4f;Cortex-M4F, fpv4-sp-d16"
              "kin_lat_hp25;double;cm7;Cortex-M7, fpv5-d16" "kin_lat_hp25_float;float;cm4f;Cortex-M4F, fpv4-sp-d16")
  list(GET entry 0 name)
  list(GET entry 1 precision)
  list(GET entry 2 cpu)
  list(GET entry 3 target)
  set(elf ${DIR}/footprint_${name}/${name}_${cpu}.elf)
  execute_process(COMMAND ${SIZE} -A ${elf} OUTPUT_VARIABLE sections RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SIZE} -A ${elf} failed")
  endif()
  foreach(section text rodata data bss)
    set(${section} 0)
    if(sections MATCHES "\n\\.${section} +([0-9]+)")
      set(${section} ${CMAKE_MATCH_1})
    endif()
  endforeach()
  execute_process(COMMAND ${NM} -S -C ${elf} OUTPUT_VARIABLE symbols)
  set(workspace 0)
  if(symbols MATCHES "[0-9a-f]+ ([0-9a-f]+) [bB] [^\n]*g_workspace")
    math(EXPR workspace "0x${CMAKE_MATCH_1}")
  endif()
  set(stack "?")
  if(stack_log MATCHES "stack ${name} ([0-9]+) bytes")
    set(stack ${CMAKE_MATCH_1})
  endif()
  math(EXPR flash "${text} + ${rodata}")
  math(EXPR ram "${data} + ${bss}")
  if(stack STREQUAL "?")
    set(total "?")
  else()
    math(EXPR total "${ram} + ${stack}")
  endif()
  math(EXPR flash_kib10 "(${flash} * 10 + 512) / 1024")
  math(EXPR total_kib10 "(${total} * 10 + 512) / 1024")
  math(EXPR ws_kib10 "(${workspace} * 10 + 512) / 1024")
  foreach(v flash_kib10 total_kib10 ws_kib10)
    math(EXPR whole "${${v}} / 10")
    math(EXPR frac "${${v}} % 10")
    set(${v} "${whole}.${frac}")
  endforeach()
  if(name STREQUAL "dyn_coupled_hp25_float")
    set(goal_flash ${flash})
    set(goal_ram ${total})
  endif()
  string(APPEND rows "| `${name}` | ${precision} | ${target} | ${text} + ${rodata} = ${flash} (${flash_kib10} KiB) "
                     "| ${data} + ${bss} = ${ram} | ${workspace} (${ws_kib10} KiB) | ${stack} | ${total} (${total_kib10} KiB) |\n")
endforeach()

message("| solver | precision | target | flash: .text + .rodata [B] | RAM: .data + .bss [B] | of which Workspace [B] | stack of solve() [B] | RAM incl. stack [B] |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- |\n${rows}")
if(goal_ram STREQUAL "?")
  message(FATAL_ERROR "footprint.cmake: no stack measurement of dyn_coupled_hp25_float in the qemu runs")
endif()
if(goal_flash GREATER 64000 OR goal_ram GREATER 48000)
  message(FATAL_ERROR "dyn_coupled_hp25_float misses the embedding goal: flash ${goal_flash} B (at most 64000), "
                      "RAM with the stack ${goal_ram} B (at most 48000)")
endif()
