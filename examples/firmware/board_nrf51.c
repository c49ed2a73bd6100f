/* SPDX-License-Identifier: BSD-3-Clause */
/* nRF51 (a Cortex-M0): UART0 and TIMER0 as the counter, as QEMU's microbit
 * has them.  A real board also sets PSELTXD/PSELRXD and BAUDRATE. */
#include "board.h"

#define REG(addr) (*(volatile uint32_t *)(addr))
#define UART_STARTRX REG(0x40002000u)
#define UART_STARTTX REG(0x40002008u)
#define UART_RXDRDY REG(0x40002108u)
#define UART_TXDRDY REG(0x4000211Cu)
#define UART_INTENSET REG(0x40002304u)
#define UART_ENABLE REG(0x40002500u)
#define UART_RXD REG(0x40002518u)
#define UART_TXD REG(0x4000251Cu)
/* UART0 is interrupt 2: enabled, and pending while a byte waits, but
 * never taken (PRIMASK set): it only ends the WFI of board_get. */
#define NVIC_ISER REG(0xE000E100u)
#define NVIC_ICPR REG(0xE000E280u)
#define UART0_IRQ_BIT (1u << 2)
#define UART_INT_RXDRDY (1u << 2)
#define TIMER_START REG(0x40008000u)
#define TIMER_CAPTURE0 REG(0x40008040u)
#define TIMER_MODE REG(0x40008504u)
#define TIMER_BITMODE REG(0x40008508u)
#define TIMER_PRESCALER REG(0x40008510u)
#define TIMER_CC0 REG(0x40008540u)

/* 16 MHz, prescaler 0 */
const uint32_t board_tick_ps = 62500u;

void board_init(void)
{
    __asm__ volatile("cpsid i");
    NVIC_ISER = UART0_IRQ_BIT;
    UART_ENABLE = 4u; /* first: QEMU's UART ignores writes while disabled */
    UART_INTENSET = UART_INT_RXDRDY;
    UART_STARTRX = 1u;
    UART_STARTTX = 1u;
    TIMER_MODE = 0u;    /* timer */
    TIMER_BITMODE = 3u; /* 32 bits */
    TIMER_PRESCALER = 0u;
    TIMER_START = 1u;
}

/* Waiting in WFI rather than polling leaves the host's CPU to the
 * emulator's I/O thread, which hands over the next byte. */
uint8_t board_get(void)
{
    uint8_t b;
    while (!UART_RXDRDY)
        __asm__ volatile("wfi");
    UART_RXDRDY = 0u; /* before RXD: reading it moves the next byte up */
    b = (uint8_t)UART_RXD;
    NVIC_ICPR = UART0_IRQ_BIT;
    return b;
}

void board_put(const void *data, size_t n)
{
    const uint8_t *b = (const uint8_t *)data;
    size_t i;
    for (i = 0; i < n; i++) {
        UART_TXD = b[i];
        while (!UART_TXDRDY) {
        }
        UART_TXDRDY = 0u;
    }
}

uint32_t board_ticks(void)
{
    TIMER_CAPTURE0 = 1u;
    return TIMER_CC0;
}
