/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * A plain main() around the fuzz targets (reader, writer round trip), for
 * any compiler; every input goes through both:
 *
 *   fuzz_replay PATH...            run every file (directories: every file
 *                                  in them) through the target's checks
 *   fuzz_replay --expect LIST      run the files LIST names and compare each
 *                                  outcome with its line; every other file
 *                                  beside LIST must be listed too
 *   fuzz_replay --outcome FILE...  print each file's line for such a LIST
 *   fuzz_replay --print-dict       the libFuzzer dictionary of chunk ids
 *   fuzz_replay --check-dict FILE  FILE is what --print-dict prints
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_reader.h"
#include "fuzz_writer.h"
#include "lib3dsc/lib3dsc.h"

static unsigned long replayed;

static uint8_t *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t cap = 0, n = 0, got;
    if (!f)
        return NULL;
    do {
        if (n == cap) {
            uint8_t *grown = (uint8_t *)realloc(buf, cap = cap ? cap * 2 : 4096);
            if (!grown) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = grown;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    fclose(f);
    *len = n;
    return buf;
}

/* Both targets; out (may be NULL) gets both outcomes. */
static int run_file(const char *path, fuzz_outcome *out, fuzz_writer_outcome *wout)
{
    size_t len;
    uint8_t *data = read_file(path, &len);
    if (!data) {
        fprintf(stderr, "fuzz_replay: cannot read %s\n", path);
        return -1;
    }
    fuzz_reader_run(data, len, out);
    fuzz_writer_run(data, len, wout);
    free(data);
    replayed++;
    return 0;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The regular files in dir, sorted, as a NULL-terminated array. */
static char **list_dir(const char *dir, size_t *count)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char **names = NULL;
    size_t n = 0;
    if (!d)
        return NULL;
    while ((e = readdir(d)) != NULL) {
        char path[4096];
        struct stat st;
        char **grown;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (stat(path, &st) != 0 || !S_ISREG(st.st_mode))
            continue;
        grown = (char **)realloc(names, (n + 2) * sizeof *names);
        if (!grown)
            break;
        names = grown;
        names[n++] = strdup(e->d_name);
    }
    closedir(d);
    if (names) {
        qsort(names, n, sizeof *names, by_name);
        names[n] = NULL;
    }
    *count = n;
    return names;
}

static void free_list(char **names)
{
    size_t i;
    for (i = 0; names && names[i]; i++)
        free(names[i]);
    free(names);
}

static int replay_path(const char *path)
{
    struct stat st;
    char **names;
    size_t n, i;
    int bad = 0;
    if (stat(path, &st) == 0 && !S_ISDIR(st.st_mode))
        return run_file(path, NULL, NULL) ? 1 : 0;
    names = list_dir(path, &n);
    if (!names) {
        fprintf(stderr, "fuzz_replay: %s: no files\n", path);
        return 1;
    }
    for (i = 0; i < n; i++) {
        char file[4096];
        snprintf(file, sizeof file, "%s/%s", path, names[i]);
        bad |= run_file(file, NULL, NULL) ? 1 : 0;
    }
    free_list(names);
    return bad;
}

static void print_outcome(const char *path, const fuzz_outcome *o, const fuzz_writer_outcome *w)
{
    const char *slash = strrchr(path, '/');
    printf("%s %d %lu %lu %016llx %d %016llx\n", slash ? slash + 1 : path, o->status,
           (unsigned long)o->error_offset, o->events, (unsigned long long)o->digest, w->status,
           (unsigned long long)w->digest);
}

/* LIST lines: NAME STATUS ERROR_OFFSET EVENTS DIGEST WRITER_STATUS
 * OUTPUT_DIGEST (# starts a comment): the reader target's outcome, then
 * the patched writer's status and a digest of the bytes it wrote. */
static int check_expectations(const char *list)
{
    char dir[4096], line[1024];
    const char *slash = strrchr(list, '/');
    const char *list_name = slash ? slash + 1 : list;
    FILE *f = fopen(list, "r");
    char **names;
    size_t n, i, listed = 0;
    int failures = 0;
    if (!f) {
        fprintf(stderr, "fuzz_replay: cannot read %s\n", list);
        return 1;
    }
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - list) : 1, slash ? list : ".");
    names = list_dir(dir, &n);
    while (fgets(line, sizeof line, f)) {
        char name[512], path[4096 + 512 + 2];
        int status;
        unsigned long offset, events;
        unsigned long long digest, wdigest;
        int wstatus;
        fuzz_outcome got;
        fuzz_writer_outcome wgot;
        if (line[0] == '#' || line[0] == '\n')
            continue;
        if (sscanf(line, "%511s %d %lu %lu %llx %d %llx", name, &status, &offset, &events, &digest, &wstatus,
                   &wdigest) != 7) {
            fprintf(stderr, "%s: bad line: %s", list, line);
            failures++;
            continue;
        }
        for (i = 0; i < n; i++)
            if (names[i] && strcmp(names[i], name) == 0) {
                free(names[i]);
                names[i] = strdup(""); /* seen */
            }
        listed++;
        snprintf(path, sizeof path, "%s/%s", dir, name);
        if (run_file(path, &got, &wgot) != 0) {
            failures++;
            continue;
        }
        if (got.status != status || got.error_offset != offset || got.events != events ||
            got.digest != digest || wgot.status != wstatus || wgot.digest != wdigest) {
            fprintf(stderr, "%s: status %d, error offset %lu, %lu events, digest %016llx, writer %d, output "
                    "%016llx; expected %d, %lu, %lu, %016llx, %d, %016llx\n", name, got.status,
                    (unsigned long)got.error_offset, got.events, (unsigned long long)got.digest, wgot.status,
                    (unsigned long long)wgot.digest, status, offset, events, digest, wstatus, wdigest);
            failures++;
        }
    }
    fclose(f);
    for (i = 0; i < n; i++)
        if (names[i][0] && strcmp(names[i], list_name) != 0) {
            fprintf(stderr, "%s: not listed in %s (add the line fuzz_replay --outcome prints)\n", names[i], list);
            failures++;
        }
    free_list(names);
    printf("%lu regression files checked, %d failed\n", (unsigned long)listed, failures);
    return failures || listed == 0;
}

/* One entry per known chunk id, its bytes as stored (little-endian). */
static int print_dict(FILE *out)
{
    size_t n, i;
    const lib3dsc_chunk_info *t = lib3dsc_chunk_table(&n);
    for (i = 0; i < n; i++)
        fprintf(out, "%s=\"\\x%02X\\x%02X\"\n", t[i].name, t[i].id & 0xFFu, t[i].id >> 8);
    return 0;
}

static int check_dict(const char *path)
{
    size_t len, want_len;
    uint8_t *have = read_file(path, &len);
    char *want = NULL;
    FILE *mem = open_memstream(&want, &want_len);
    int same;
    print_dict(mem);
    fclose(mem);
    same = have && len == want_len && memcmp(have, want, len) == 0;
    if (!same)
        fprintf(stderr, "%s does not match the chunk table; regenerate it with\n"
                "  fuzz_replay --print-dict > tests/fuzz/3ds.dict\n", path);
    else if (lib3dsc_chunk_table(&len))
        printf("%s: all %lu chunk ids\n", path, (unsigned long)len);
    free(have);
    free(want);
    return !same;
}

int main(int argc, char **argv)
{
    int i, bad = 0;
    if (argc >= 2 && strcmp(argv[1], "--print-dict") == 0)
        return print_dict(stdout);
    if (argc == 3 && strcmp(argv[1], "--check-dict") == 0)
        return check_dict(argv[2]);
    if (argc == 3 && strcmp(argv[1], "--expect") == 0)
        return check_expectations(argv[2]);
    if (argc >= 3 && strcmp(argv[1], "--outcome") == 0) {
        for (i = 2; i < argc; i++) {
            fuzz_outcome o;
            fuzz_writer_outcome w;
            if (run_file(argv[i], &o, &w) != 0)
                return 1;
            print_outcome(argv[i], &o, &w);
        }
        return 0;
    }
    if (argc < 2) {
        fprintf(stderr, "usage: fuzz_replay PATH... | --expect LIST | --outcome FILE... | --print-dict | --check-dict FILE\n");
        return 2;
    }
    for (i = 1; i < argc; i++)
        bad |= replay_path(argv[i]);
    printf("%lu inputs replayed, %s\n", replayed, bad ? "some unreadable" : "every invariant held");
    return bad;
}
