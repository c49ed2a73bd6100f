/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The firmware: a file arrives over a UART as a 4-byte little-endian length
 * and then its bytes; each byte goes to the parser as it is received, and
 * the results go back over the same UART.  The UART is the one of an
 * STM32F4 (USART1); change the two addresses for another part.
 */
#include <stddef.h>
#include <stdint.h>

#include "model_stats.h"

#define UART_SR (*(volatile uint32_t *)0x40011000u)
#define UART_DR (*(volatile uint32_t *)0x40011004u)
#define UART_RXNE 0x20u
#define UART_TXE 0x80u

static uint8_t uart_get(void)
{
    while (!(UART_SR & UART_RXNE)) {
    }
    return (uint8_t)UART_DR;
}

static void uart_put(const void *data, size_t n)
{
    const uint8_t *b = (const uint8_t *)data;
    size_t i;
    for (i = 0; i < n; i++) {
        while (!(UART_SR & UART_TXE)) {
        }
        UART_DR = b[i];
    }
}

int main(void)
{
    for (;;) {
        uint32_t len = 0, i;
        for (i = 0; i < 4; i++)
            len |= (uint32_t)uart_get() << (8 * i);
        model_stats_begin();
        for (i = 0; i < len; i++)
            model_stats_byte(uart_get());
        uart_put(model_stats_end(), sizeof(model_stats));
    }
}
