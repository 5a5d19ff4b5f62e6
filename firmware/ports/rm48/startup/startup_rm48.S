/* RM48L952 start-up, assembler half (HALCoGen _c_int00 order, docs/hardware_facts.md 3):
 *  1. zero every banked core register and the VFP registers: the lock-step CPUs' compare
 *     module (CCM) flags uninitialised registers as a mismatch;
 *  2. one stack per mode (FIQ, IRQ, SVC, abort, undefined, system);
 *  3. VFP on (CPACR cp10/cp11, FPEXC.EN);
 *  4. RAM ECC auto-initialisation (MINITGCR = 0xA, MSINENA, wait MSTCGSTAT.MINIDONE,
 *     MINITGCR = 0x5) BEFORE anything is stored to RAM, then ECC checking on (ACTLR);
 *  5. the C++ half (c_start.cpp): PLL, flash wait states, .data, .bss, constructors, main.
 * Register offsets and bit values used in step 4 are [U] (see include/bluefoot/rm48/regs/sys.h).
 * IRQs go through bluefoot_rm48_irq_dispatch (VIM IRQINDEX), not through VIM RAM vectors. */
    .syntax unified
    .arm
    .section .vectors, "ax"
    .global _vectors
_vectors:
    b   _reset
    b   _undef_entry
    b   _svc_entry
    b   _pabt_entry
    b   _dabt_entry
    b   .
    b   _irq_entry
    b   _fiq_entry

    .text
    .arm
    .global _reset
_reset:
    /* 1. registers: every mode's banked SP/LR/SPSR and r8-r12 of FIQ, then r0-r12 */
    mov r0, #0
    mov r1, #0
    mov r2, #0
    mov r3, #0
    mov r4, #0
    mov r5, #0
    mov r6, #0
    mov r7, #0
    mov r8, #0
    mov r9, #0
    mov r10, #0
    mov r11, #0
    mov r12, #0
    mov lr, #0
    cps #0x11               /* FIQ */
    mov r8, #0
    mov r9, #0
    mov r10, #0
    mov r11, #0
    mov r12, #0
    mov lr, #0
    msr spsr_cxsf, r0
    ldr sp, =_fiq_stack_top
    cps #0x12               /* IRQ */
    mov lr, #0
    msr spsr_cxsf, r0
    ldr sp, =_irq_stack_top
    cps #0x13               /* SVC */
    mov lr, #0
    msr spsr_cxsf, r0
    ldr sp, =_svc_stack_top
    cps #0x17               /* abort */
    mov lr, #0
    msr spsr_cxsf, r0
    ldr sp, =_abt_stack_top
    cps #0x1B               /* undefined */
    mov lr, #0
    msr spsr_cxsf, r0
    ldr sp, =_und_stack_top
    cps #0x1F               /* system: the application runs here */
    ldr sp, =_sys_stack_top
    /* 3. VFP on, then zero its registers (part of step 1) */
    mrc p15, 0, r0, c1, c0, 2
    orr r0, r0, #0x00F00000
    mcr p15, 0, r0, c1, c0, 2
    isb
    mov r0, #0x40000000
    vmsr fpexc, r0
    mov r0, #0
    vmsr fpscr, r0
    vmov d0, r0, r0
    vmov d1, r0, r0
    vmov d2, r0, r0
    vmov d3, r0, r0
    vmov d4, r0, r0
    vmov d5, r0, r0
    vmov d6, r0, r0
    vmov d7, r0, r0
    vmov d8, r0, r0
    vmov d9, r0, r0
    vmov d10, r0, r0
    vmov d11, r0, r0
    vmov d12, r0, r0
    vmov d13, r0, r0
    vmov d14, r0, r0
    vmov d15, r0, r0
    /* 4. RAM ECC auto-init: MINITGCR (sys1 + 0x5C), MSINENA (+0x60), MSTCGSTAT (+0x68) [U] */
    ldr r0, =0xFFFFFF00
    mov r1, #0xA
    str r1, [r0, #0x5C]
    mov r1, #0x1
    str r1, [r0, #0x60]
    ldr r2, =0x10000000     /* bounded wait */
1:  ldr r1, [r0, #0x68]
    tst r1, #0x100
    bne 2f
    subs r2, r2, #1
    bne 1b
2:  mov r1, #0x5
    str r1, [r0, #0x5C]
    /* ECC checking on: ACTLR |= ATCMPCE | B0TCMPCE | B1TCMPCE (RAM, 0x0C000000) and
     * flash ECC (0x02000000); the flash tool must program ECC with the image (docs/flashing.md). */
    mrc p15, 0, r0, c1, c0, 1
    orr r0, r0, #0x0E000000
    dmb
    mcr p15, 0, r0, c1, c0, 1
    isb
    /* 5. the C++ half (Thumb) */
    ldr r0, =bluefoot_rm48_c_start
    blx r0
    b   .

/* IRQ: save the AAPCS caller-saved core and VFP registers (C code may use the FPU), dispatch,
 * return. The stack stays 8-byte aligned: 24 + 8 + 64 bytes. */
_irq_entry:
    sub lr, lr, #4
    push {r0-r3, r12, lr}
    vmrs r0, fpscr
    push {r0, r1}
    vpush {d0-d7}
    ldr r0, =bluefoot_rm48_irq_dispatch
    blx r0
    vpop {d0-d7}
    pop {r0, r1}
    vmsr fpscr, r0
    ldm sp!, {r0-r3, r12, pc}^

_undef_entry:
_svc_entry:
_pabt_entry:
_dabt_entry:
_fiq_entry:
    ldr r0, =bluefoot_rm48_fault
    bx  r0
