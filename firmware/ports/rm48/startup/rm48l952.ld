/* RM48L952 (little-endian): flash 3 MB at 0 (bank 0 0x0-0x17FFFF, bank 1 0x180000-0x2FFFFF),
 * RAM 256 KB at 0x08000000 (docs/hardware_facts.md 3). The HALCoGen convention: exception vectors at 0,
 * stacks at the start of RAM (an overflow runs off the start of RAM into an abort). No heap. */
ENTRY(_reset)
MEMORY
{
  VECTORS (rx) : ORIGIN = 0x00000000, LENGTH = 0x20
  FLASH   (rx) : ORIGIN = 0x00000020, LENGTH = 3M - 0x20
  RAM    (rwx) : ORIGIN = 0x08000000, LENGTH = 256K
}
_sys_stack_size = 4K;
_irq_stack_size = 1K;
_svc_stack_size = 256;
_abt_stack_size = 256;
_und_stack_size = 256;
_fiq_stack_size = 256;
SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > VECTORS
  .text : { *(.text .text.*) *(.rodata .rodata.*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*) } > FLASH
  .init_array : {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > FLASH
  .stack (NOLOAD) : {
    . = ALIGN(8);
    . += _sys_stack_size; _sys_stack_top = .;
    . += _irq_stack_size; _irq_stack_top = .;
    . += _svc_stack_size; _svc_stack_top = .;
    . += _abt_stack_size; _abt_stack_top = .;
    . += _und_stack_size; _und_stack_top = .;
    . += _fiq_stack_size; _fiq_stack_top = .;
  } > RAM
  .data : { . = ALIGN(4); _sdata = .; *(.data .data.*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  _sidata = LOADADDR(.data);
  .bss (NOLOAD) : { . = ALIGN(4); _sbss = .; *(.bss .bss.* COMMON) . = ALIGN(4); _ebss = .; } > RAM
}
