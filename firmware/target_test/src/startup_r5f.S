/* Start-up of on-target test programs on QEMU's `-M none -cpu cortex-r5f` (RAM at 0,
 * docs/toolchain_notes.md 4). ARM state at reset; one stack per exception mode; VFP on (CPACR, FPEXC,
 * docs/hardware_facts.md 3); then the Thumb C++ test runtime. The RM48 image's own start-up is in
 * firmware/ports/rm48/startup (same instruction set, different memory map and chip set-up). */
    .syntax unified
    .arm
    .section .vectors, "ax"
    .global _start
_start:
    b   reset
    b   undef_entry
    b   svc_entry
    b   pabt_entry
    b   dabt_entry
    b   .
    b   irq_entry
    b   fiq_entry

    .text
    .arm
reset:
    cps #0x1B               /* undefined */
    ldr sp, =_und_stack_top
    cps #0x17               /* abort */
    ldr sp, =_abt_stack_top
    cps #0x12               /* IRQ */
    ldr sp, =_irq_stack_top
    cps #0x11               /* FIQ */
    ldr sp, =_fiq_stack_top
    cps #0x13               /* supervisor */
    ldr sp, =_svc_stack_top
    cps #0x1F               /* system: the C++ code runs here */
    ldr sp, =_sys_stack_top
    /* VFP: CPACR cp10/cp11 full access, then FPEXC.EN. */
    mrc p15, 0, r0, c1, c0, 2
    orr r0, r0, #0x00F00000
    mcr p15, 0, r0, c1, c0, 2
    isb
    mov r0, #0x40000000
    vmsr fpexc, r0
    /* .bss zero (the loader placed .data already: everything is RAM here). */
    ldr r0, =_sbss
    ldr r1, =_ebss
    mov r2, #0
1:  cmp r0, r1
    strlo r2, [r0], #4
    blo 1b
    ldr r0, =bluefoot_target_test_start
    blx r0
    b   .

undef_entry:
    mov r0, #2
    b   fault
svc_entry:
    mov r0, #3
    b   fault
pabt_entry:
    mov r0, #4
    b   fault
dabt_entry:
    mov r0, #5
    b   fault
irq_entry:
    mov r0, #6
    b   fault
fiq_entry:
    mov r0, #7
fault:
    cps #0x1F
    ldr r1, =bluefoot_target_test_fault
    bx  r1
