/* On-target tests on QEMU `-M none -cpu cortex-r5f -m 16M`: RAM at 0 (docs/toolchain_notes.md 4); the
 * exception vectors sit at 0, every section in RAM, one stack per exception mode at the top. */
ENTRY(_start)
MEMORY
{
  RAM (rwx) : ORIGIN = 0x00000000, LENGTH = 16M
}
_sys_stack_top = ORIGIN(RAM) + LENGTH(RAM);
_svc_stack_top = _sys_stack_top - 256K;
_irq_stack_top = _svc_stack_top - 4K;
_fiq_stack_top = _irq_stack_top - 4K;
_abt_stack_top = _fiq_stack_top - 4K;
_und_stack_top = _abt_stack_top - 4K;
SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > RAM
  .text : { *(.text .text.*) *(.rodata .rodata.*) . = ALIGN(4); } > RAM
  .ARM.exidx : { *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*) } > RAM
  .init_array : {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > RAM
  .data : { . = ALIGN(4); *(.data .data.*) . = ALIGN(4); } > RAM
  .bss (NOLOAD) : { . = ALIGN(4); _sbss = .; *(.bss .bss.* COMMON) . = ALIGN(4); _ebss = .; } > RAM
}
