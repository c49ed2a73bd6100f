/* SPDX-License-Identifier: BSD-3-Clause */
/* Minimal Cortex-M start-up: the vector table, the reset handler that sets
 * up .data and .bss, and the memcpy and memset that the compiler calls for
 * copies and struct initialisers even in freestanding code (there is no C
 * library here). */
#include <stddef.h>
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void Reset_Handler(void);
void Default_Handler(void);
/* main_cortexm.c reports a fault over the UART; without it, the default */
void HardFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void *memcpy(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);

void *memcpy(void *dst, const void *src, size_t n)
{
    uint8_t *d = (uint8_t *)dst;
    const uint8_t *s = (const uint8_t *)src;
    while (n--)
        *d++ = *s++;
    return dst;
}

void *memset(void *dst, int c, size_t n)
{
    uint8_t *d = (uint8_t *)dst;
    while (n--)
        *d++ = (uint8_t)c;
    return dst;
}

void Reset_Handler(void)
{
    uint32_t *src = &_sidata, *dst = &_sdata;
    while (dst < &_edata)
        *dst++ = *src++;
    for (dst = &_sbss; dst < &_ebss;)
        *dst++ = 0;
    main();
    for (;;) {
    }
}

void Default_Handler(void)
{
    for (;;) {
    }
}

/* Initial stack pointer, reset, then NMI, HardFault and the other faults. */
__attribute__((section(".isr_vector"), used)) static void (*const vectors[])(void) = {
    (void (*)(void))(uintptr_t)&_estack, Reset_Handler,
    Default_Handler, HardFault_Handler, Default_Handler, Default_Handler, Default_Handler,
};
