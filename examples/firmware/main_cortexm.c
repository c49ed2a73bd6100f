/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The firmware: a file arrives over a UART as a 4-byte little-endian length
 * and then its bytes; each byte goes to the parser as it is received, and
 * the results go back over the same UART.  board.h is the UART (and a
 * counter); board_stm32f4.c and board_nrf51.c are two.
 *
 * On the wire (little-endian; check_qemu.py is the other end):
 *   at start   "3DSC", board_tick_ps, the ticks of 64 empty measurements
 *   per file   in: length, bytes;  out: "STAT", model_stats, the ticks
 *              spent in model_stats_byte (64 bits), the length
 *   a fault    out: "FALT" (HardFault: on ARMv6-M an unaligned load is one)
 *   length 0xFFFFFFFF, then k   a 32-bit load from 1 + an aligned address
 *              + k (k = 0 from check_qemu.py: an odd address the compiler
 *              cannot see), the word, "ALGN": the control for the above
 *              (ARMv7-M allows the load, ARMv6-M faults)
 * The ticks are the decoder's cost (and the callback's) per byte: the host
 * takes out the measurement's own, from the empty ones.
 */
#include <stddef.h>
#include <stdint.h>

#include "board.h"
#include "model_stats.h"

static uint32_t get_u32(void)
{
    uint32_t v = 0, i;
    for (i = 0; i < 4; i++)
        v |= (uint32_t)board_get() << (8 * i);
    return v;
}

static void put_u32(uint32_t v)
{
    uint8_t b[4];
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
    b[2] = (uint8_t)(v >> 16);
    b[3] = (uint8_t)(v >> 24);
    board_put(b, 4);
}

void HardFault_Handler(void);
void HardFault_Handler(void)
{
    board_put("FALT", 4);
    for (;;) {
    }
}

/* A word at 1 + k bytes from an aligned array, read as a word (k from the
 * host, so that the compiler cannot split the load into bytes). */
static uint32_t unaligned_load(uint32_t k)
{
    static const uint32_t words[3] = { 0x04030201u, 0x08070605u, 0x0C0B0A09u };
    const volatile uint32_t *w = (const volatile uint32_t *)(const void *)((const uint8_t *)words + 1 + (k & 3u));
    return *w;
}

int main(void)
{
    uint32_t empty = 0, i;
    board_init();
    for (i = 0; i < 64; i++) {
        uint32_t t0 = board_ticks();
        empty += board_ticks() - t0;
    }
    board_put("3DSC", 4);
    put_u32(board_tick_ps);
    put_u32(empty);
    for (;;) {
        uint32_t len = get_u32();
        uint64_t spent = 0;
        if (len == 0xFFFFFFFFu) {
            put_u32(unaligned_load(get_u32()));
            board_put("ALGN", 4);
            continue;
        }
        model_stats_begin();
        for (i = 0; i < len; i++) {
            uint8_t b = board_get();
            uint32_t t0 = board_ticks();
            model_stats_byte(b);
            spent += board_ticks() - t0;
        }
        board_put("STAT", 4);
        board_put(model_stats_end(), sizeof(model_stats));
        put_u32((uint32_t)spent);
        put_u32((uint32_t)(spent >> 32));
        put_u32(len);
    }
}
