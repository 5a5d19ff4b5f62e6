/* TM4C123GH6PM: flash 256 KB at 0, SRAM 32 KB at 0x20000000 (TivaWare uart_echo.ld; docs/hardware_facts.md 2).
 * The main stack sits at the bottom of SRAM so an overflow runs off the start of SRAM into a
 * bus fault (and the safe state) instead of silently into .data. No heap: nothing defines `end`,
 * so anything that pulls in _sbrk fails to link. */
ENTRY(Reset_Handler)
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
  SRAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 32K
}
_main_stack_size = 4K;
SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : { *(.text .text.*) *(.rodata .rodata.*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*) } > FLASH
  .init_array : {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > FLASH
  .stack (NOLOAD) : { . = ALIGN(8); _stack_bottom = .; . += _main_stack_size; _stack_top = .; } > SRAM
  .data : { . = ALIGN(4); _sdata = .; *(.data .data.*) . = ALIGN(4); _edata = .; } > SRAM AT > FLASH
  _sidata = LOADADDR(.data);
  .bss (NOLOAD) : { . = ALIGN(4); _sbss = .; *(.bss .bss.* COMMON) . = ALIGN(4); _ebss = .; } > SRAM
}
