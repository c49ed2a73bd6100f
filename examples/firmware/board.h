/* SPDX-License-Identifier: BSD-3-Clause */
/* What main_cortexm.c needs of a board: a UART and a free-running counter.
 * board_stm32f4.c (USART1 and TIM2 of an STM32F4, QEMU's netduinoplus2)
 * and board_nrf51.c (UART0 and TIMER0 of an nRF51, QEMU's microbit) have
 * them; write one like them for another part. */
#ifndef BOARD_H
#define BOARD_H

#include <stddef.h>
#include <stdint.h>

/* Enable the UART (receiver and transmitter) and start the counter. */
void board_init(void);
/* Wait for a received byte. */
uint8_t board_get(void);
/* Send n bytes, waiting for the transmitter. */
void board_put(const void *data, size_t n);
/* The counter: only differences count, modulo 2^32.  Under QEMU with
 * -icount, board_tick_ps picoseconds of virtual time each; the host turns
 * ticks into instructions with the -icount shift it ran with. */
uint32_t board_ticks(void);
extern const uint32_t board_tick_ps;

#endif
