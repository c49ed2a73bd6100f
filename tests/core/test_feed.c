/* SPDX-License-Identifier: BSD-3-Clause */
/* Feed-size equivalence: for each file, the event log (every event, every
 * decoded byte) is identical whatever the piece size, and suspending and
 * resuming at every n-th event changes nothing either. */
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static const size_t pieces[] = { 1, 2, 3, 7, 64, 4096 };
static const unsigned long suspends[] = { 1, 7, 101 };

static void compare(const char *path, const char *what, size_t n, const tk_log *ref,
                    lib3dsc_status ref_st, const lib3dsc_error *ref_err, const tk_log *got,
                    lib3dsc_status st, const lib3dsc_error *err)
{
    if (st != ref_st || got->len != ref->len || (ref->len && memcmp(got->text, ref->text, ref->len) != 0)) {
        size_t i = 0;
        while (i < got->len && i < ref->len && got->text[i] == ref->text[i])
            i++;
        fprintf(stderr, "%s: %s %lu: events differ from the whole-file parse at log byte %lu "
                "(status %d vs %d)\n", path, what, (unsigned long)n, (unsigned long)i, (int)st, (int)ref_st);
        tk_failures++;
    }
    if (ref_st < 0 && (err->offset != ref_err->offset || err->code != ref_err->code)) {
        fprintf(stderr, "%s: %s %lu: error at %lu, whole-file error at %lu\n", path, what,
                (unsigned long)n, (unsigned long)err->offset, (unsigned long)ref_err->offset);
        tk_failures++;
    }
}

static void check_file(const char *path, uint32_t flags)
{
    size_t len, i;
    uint8_t *data = tk_read_file(path, &len);
    tk_log ref;
    lib3dsc_parser p_ref, p;
    lib3dsc_status ref_st;
    if (!data) {
        fprintf(stderr, "%s: cannot read\n", path);
        tk_failures++;
        return;
    }
    tk_log_init(&ref);
    ref_st = tk_parse(data, len, 0, flags, &ref, &p_ref);
    CHECK(ref.events > 0 || ref_st < 0);
    for (i = 0; i < sizeof pieces / sizeof pieces[0]; i++) {
        tk_log got;
        lib3dsc_status st;
        tk_log_init(&got);
        st = tk_parse(data, len, pieces[i], flags, &got, &p);
        compare(path, "piece", pieces[i], &ref, ref_st, lib3dsc_last_error(&p_ref), &got, st,
                lib3dsc_last_error(&p));
        tk_log_free(&got);
    }
    for (i = 0; i < sizeof suspends / sizeof suspends[0]; i++) {
        tk_log got;
        lib3dsc_status st;
        tk_log_init(&got);
        got.suspend_every = suspends[i];
        st = tk_parse(data, len, 4096, flags, &got, &p);
        compare(path, "suspend every", suspends[i], &ref, ref_st, lib3dsc_last_error(&p_ref), &got,
                st, lib3dsc_last_error(&p));
        tk_log_free(&got);
    }
    tk_log_free(&ref);
    free(data);
}

int main(int argc, char **argv)
{
    int i;
    if (argc < 2) {
        fprintf(stderr, "usage: test_feed FILE...\n");
        return EXIT_FAILURE;
    }
    for (i = 1; i < argc; i++) {
        check_file(argv[i], 0);
        check_file(argv[i], LIB3DSC_STRICT);
    }
    return tk_finish("test_feed");
}
