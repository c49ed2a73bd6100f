/* SPDX-License-Identifier: BSD-3-Clause */
/* STM32F4: USART1 (PA9/PA10 on most boards) and TIM2 as the counter.  Clocks
 * and pins are the reset state QEMU's netduinoplus2 (an STM32F405) starts
 * in; a real board also needs its RCC clock enables, GPIO alternate
 * functions and a baud rate (BRR). */
#include "board.h"

#define REG(addr) (*(volatile uint32_t *)(addr))
#define USART1_SR REG(0x40011000u)
#define USART1_DR REG(0x40011004u)
#define USART1_CR1 REG(0x4001100Cu)
#define USART_RXNE 0x20u
#define USART_TXE 0x80u
#define USART_UE_RXNEIE_TE_RE 0x202Cu
/* USART1 is interrupt 37: enabled, and pending while a byte waits, but
 * never taken (PRIMASK set): it only ends the WFI of board_get. */
#define NVIC_ISER1 REG(0xE000E104u)
#define NVIC_ICPR1 REG(0xE000E284u)
#define USART1_IRQ_BIT (1u << (37 - 32))
#define TIM2_CR1 REG(0x40000000u)
#define TIM2_CNT REG(0x40000024u)

/* QEMU clocks the STM32F4 timers at 1 GHz. */
const uint32_t board_tick_ps = 1000u;

void board_init(void)
{
    /* QEMU drops what arrives before the receiver is on: the host waits
     * for main's ready message */
    __asm__ volatile("cpsid i");
    NVIC_ISER1 = USART1_IRQ_BIT;
    USART1_CR1 = USART_UE_RXNEIE_TE_RE;
    TIM2_CR1 = 1u; /* CEN */
}

/* Waiting in WFI rather than polling leaves the host's CPU to the
 * emulator's I/O thread, which hands over the next byte. */
uint8_t board_get(void)
{
    uint8_t b;
    while (!(USART1_SR & USART_RXNE))
        __asm__ volatile("wfi");
    b = (uint8_t)USART1_DR;
    NVIC_ICPR1 = USART1_IRQ_BIT;
    return b;
}

void board_put(const void *data, size_t n)
{
    const uint8_t *b = (const uint8_t *)data;
    size_t i;
    for (i = 0; i < n; i++) {
        while (!(USART1_SR & USART_TXE)) {
        }
        USART1_DR = b[i];
    }
}

uint32_t board_ticks(void)
{
    return TIM2_CNT;
}
