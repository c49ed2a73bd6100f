/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * touch_floor: the memory half of a reader's floor.  A reader that hands over
 * N bytes of arrays pays at least for getting N bytes of fresh memory and
 * writing them once; this program does only that, on all cores: it splits
 * BYTES over the threads, each thread allocates its share (fresh pages from
 * the kernel: above glibc's mmap threshold) and writes every byte of it.
 *
 *   touch_floor [--threads N] BYTES
 *
 * Prints one JSON line: bytes, threads, wall and CPU (user, system) time in
 * ms, minor and major page faults.  bench/run.sh runs it with the reader's
 * output size (bench_vtk_reader's data_kib), under the same pause before each
 * run as the reader, so that both get the same kind of pages.
 */
#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

typedef struct share {
    size_t bytes;
    unsigned char *block;
    unsigned sum;               /* read back, so the writes are not dropped */
} share;

static void *touch(void *arg)
{
    share *s = (share *)arg;
    size_t i;
    s->block = (unsigned char *)malloc(s->bytes ? s->bytes : 1u);
    if (!s->block)
        return NULL;
    memset(s->block, 0x5A, s->bytes);
    for (i = 0; i < s->bytes; i += 4096u)
        s->sum += s->block[i];
    return s;
}

static double ms(const struct timeval *t)
{
    return (double)t->tv_sec * 1e3 + (double)t->tv_usec / 1e3;
}

int main(int argc, char **argv)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    unsigned long threads = cores > 0 ? (unsigned long)cores : 1u, t;
    unsigned long long bytes;
    char *end;
    int a = 1;
    share *shares;
    pthread_t *ids;
    struct timespec t0, t1;
    struct rusage ru;
    unsigned sum = 0;

    if (argc == 4 && strcmp(argv[1], "--threads") == 0) {
        errno = 0;
        threads = strtoul(argv[2], &end, 10);
        if (errno || *end || threads == 0 || threads > 1024u) {
            fputs("touch_floor: --threads wants 1-1024\n", stderr);
            return 2;
        }
        a = 3;
    }
    if (argc != a + 1) {
        fputs("usage: touch_floor [--threads N] BYTES\n", stderr);
        return 2;
    }
    errno = 0;
    bytes = strtoull(argv[a], &end, 10);
    if (errno || *end || end == argv[a] || argv[a][0] == '-') {
        fprintf(stderr, "touch_floor: %s: not a byte count\n", argv[a]);
        return 2;
    }
    shares = (share *)calloc(threads, sizeof *shares);
    ids = (pthread_t *)calloc(threads, sizeof *ids);
    if (!shares || !ids)
        return 3;
    for (t = 0; t < threads; t++)
        shares[t].bytes = (size_t)(bytes / threads + (t < bytes % threads));
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (t = 0; t < threads; t++)
        if (pthread_create(&ids[t], NULL, touch, &shares[t]) != 0) {
            fputs("touch_floor: cannot start a thread\n", stderr);
            return 3;
        }
    for (t = 0; t < threads; t++) {
        void *r;
        pthread_join(ids[t], &r);
        if (!r) {
            fprintf(stderr, "touch_floor: cannot allocate %zu bytes\n", shares[t].bytes);
            return 3;
        }
        sum += shares[t].sum;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    getrusage(RUSAGE_SELF, &ru);
    printf("{\"bytes\": %llu, \"threads\": %lu, \"wall_ms\": %.1f, \"user_ms\": %.1f, \"sys_ms\": %.1f, "
           "\"minflt\": %ld, \"majflt\": %ld, \"check\": %u}\n",
           bytes, threads, (double)(t1.tv_sec - t0.tv_sec) * 1e3 + (double)(t1.tv_nsec - t0.tv_nsec) / 1e6,
           ms(&ru.ru_utime), ms(&ru.ru_stime), ru.ru_minflt, ru.ru_majflt, sum & 0xFFu);
    return 0;
}
