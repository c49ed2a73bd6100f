/* SPDX-License-Identifier: BSD-3-Clause */
/* bench_readsum: the read-every-byte baseline.  read() in 64 KiB pieces,
 * sum every byte so that no byte can go unread. */
#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static unsigned char buf[65536];

int main(int argc, char **argv)
{
    uint64_t sum = 0, total = 0;
    int fd;
    if (argc != 2) {
        fputs("usage: bench_readsum FILE\n", stderr);
        return 2;
    }
    fd = open(argv[1], O_RDONLY);
    if (fd < 0) {
        fprintf(stderr, "bench_readsum: %s: %s\n", argv[1], strerror(errno));
        return 2;
    }
    for (;;) {
        ssize_t n = read(fd, buf, sizeof buf), i;
        uint32_t part = 0; /* 65536 * 255 fits: a narrow sum vectorises well */
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fprintf(stderr, "bench_readsum: %s: %s\n", argv[1], strerror(errno));
            close(fd);
            return 2;
        }
        if (n == 0)
            break;
        for (i = 0; i < n; i++)
            part += buf[i];
        sum += part;
        total += (uint64_t)n;
    }
    close(fd);
    printf("{\"bytes\": %llu, \"sum\": %llu}\n", (unsigned long long)total, (unsigned long long)sum);
    return 0;
}
