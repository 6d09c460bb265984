// Reset handler and vector table for the Cortex-M test programs: enable the FPU, copy .data,
// zero .bss, run static constructors (there are none in the solver; kept for the caller's code),
// call main(), report its result through semihosting. No heap: nothing here or in the solver
// calls malloc, and the image is linked without _sbrk (a malloc call would not link).
#include <cstdint>

#include "semihosting.h"

extern "C" {
extern std::uint32_t __data_start[], __data_end[], __data_load[], __bss_start[], __bss_end[];
extern std::uint32_t __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void Fault_Handler();
}

void Fault_Handler() {
  semihosting::write("FAULT: hard fault / exception\n");
  semihosting::exit(false);
}

// Built with -mgeneral-regs-only semantics by hand: nothing before the CPACR write uses the FPU.
extern "C" __attribute__((naked, noreturn)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"  // CPACR: full access to CP10 and CP11 (the FPU)
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b reset_continue\n");
}

extern "C" __attribute__((used, noreturn)) void reset_continue() {
  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  semihosting::exit(main() == 0);
}

__attribute__((section(".isr_vector"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(__stack_top),
    Reset_Handler,
    Fault_Handler,  // NMI
    Fault_Handler,  // HardFault
    Fault_Handler,  // MemManage
    Fault_Handler,  // BusFault
    Fault_Handler,  // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    Fault_Handler,  // SVC
    Fault_Handler,  // DebugMon
    nullptr,
    Fault_Handler,  // PendSV
    Fault_Handler,  // SysTick
};
