/* Memory map of the qemu MPS2 boards used here (mps2-an386: Cortex-M4, mps2-an500: Cortex-M7):
   4 MB ZBT SSRAM at 0x00000000 holds the image (qemu's -kernel loads the ELF there; it stands in
   for flash) and 4 MB SSRAM at 0x20000000 is the RAM. The footprint report reads section sizes,
   not these lengths, so a real part with 64 KB flash / 48 KB RAM is checked against its table. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 0x10000;

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : {
    *(.text .text.*)
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH
  .rodata : { *(.rodata .rodata.*) } > FLASH
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data : {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : {
    __bss_start = .;
    *(.bss .bss.*) *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* The stack: a fixed block after .bss, painted by the test program to measure solve()'s use. */
  .stack (NOLOAD) : {
    . = ALIGN(8);
    __stack_limit = .;
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM
}
