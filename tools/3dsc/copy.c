/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * 3dsc copy and 3dsc repair.
 *
 * copy: IN is parsed once (lenient, or strict with --strict) and every byte
 * the parser took goes to OUT where it stood, so a file the parser accepts
 * comes out byte-identical, whatever it holds (misplaced or unknown chunks,
 * bytes after a layout or after the root, counts that disagree with their
 * lengths); IN and OUT may be pipes.  A file the parser rejects is not
 * copied (exit 1; a file OUT is removed).
 *
 * repair (copy --repair): the file is parsed and written again through the
 * writer, normalised by the library's repair passes (lib3dsc_survey,
 * lib3dsc_repairer; the policy is documented in lib3dsc.h).  Known chunks
 * are re-encoded from their decoded values, unknown ones pass raw.  A file
 * the strict parser accepts is written with each chunk's length stated up
 * front (taken from the input and checked by the writer), so the output is
 * byte-identical and may go to a pipe.  A file that only the lenient parser
 * accepts is repaired, and one holding DOUBLE_PERCENTAGE converted, with
 * patched lengths: OUT must then be a file.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"

static lib3dsc_action survey_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_survey_event((lib3dsc_survey *)user, ev);
}

static lib3dsc_action repair_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_repair_event((lib3dsc_repairer *)user, ev);
}

static int write_file(void *ctx, const void *data, size_t n)
{
    return fwrite(data, 1, n, (FILE *)ctx) == n ? 0 : -1;
}

static int seek_file(void *ctx, uint64_t offset)
{
    if (offset > 0x7FFFFFFFu)
        return -1;
    return fseek((FILE *)ctx, (long)offset, SEEK_SET);
}

/* The first pass.  Returns 0 or the exit status. */
static int survey(const feed_options *opt, const char *in, lib3dsc_survey *s)
{
    lib3dsc_parser p;
    lib3dsc_status status;
    int rc;
    if (strcmp(in, "-") == 0) {
        fputs("3dsc: repair reads its input twice; IN must be a file\n", stderr);
        return EXIT_USAGE;
    }
    if ((rc = feed_path(opt, in, survey_event, s, &p, &status)) != 0)
        return rc;
    if (lib3dsc_survey_end(s) == LIB3DSC_E_MEMORY) {
        fputs("3dsc: out of memory\n", stderr);
        return EXIT_USAGE;
    }
    if (status < 0) {
        report_problem(in, lib3dsc_last_error(&p));
        return EXIT_INVALID;
    }
    return 0;
}

/* The second pass, into f.  Returns 0 or the exit status. */
static int write_repaired(const feed_options *opt, const lib3dsc_survey *s, unsigned flags,
                          const char *in, const char *out, FILE *f)
{
    lib3dsc_writer w;
    lib3dsc_repairer r;
    lib3dsc_parser p;
    lib3dsc_status status;
    int patches = lib3dsc_repair_patches(s, flags), rc;
    if (patches && fseek(f, 0, SEEK_CUR) != 0) {
        fputs("3dsc: repairing, converting 0032 or --patch needs a seekable OUT, not a pipe\n", stderr);
        return EXIT_USAGE;
    }
    lib3dsc_writer_init(&w, write_file, patches ? seek_file : NULL, f);
    lib3dsc_repair_init(&r, &w, s, flags);
    if ((rc = feed_path(opt, in, repair_event, &r, &p, &status)) != 0)
        return rc;
    if (lib3dsc_writer_error(&w)->code < 0) {
        report_problem(out, lib3dsc_writer_error(&w));
        return EXIT_INVALID;
    }
    if (status < 0) {
        report_problem(in, lib3dsc_last_error(&p));
        return EXIT_INVALID;
    }
    return 0;
}

/* OUT of copy and repair: stdout for "-"; NULL after saying why not. */
static FILE *open_out(const char *out)
{
    FILE *f = strcmp(out, "-") == 0 ? stdout : fopen(out, "wb");
    if (!f)
        fprintf(stderr, "3dsc: %s: cannot open for writing\n", out);
    return f;
}

/* Flushes and closes OUT (not stdout); a file OUT goes when rc says the
 * command failed.  Returns rc, or EXIT_USAGE on a write error. */
static int close_out(FILE *f, const char *out, int rc)
{
    if (fflush(f) != 0 || ferror(f)) {
        fprintf(stderr, "3dsc: %s: write error\n", out);
        rc = EXIT_USAGE;
    }
    if (f != stdout)
        fclose(f);
    if (rc != 0 && f != stdout)
        remove(out);
    return rc;
}

static lib3dsc_action take_event(void *user, const lib3dsc_event *ev)
{
    (void)user;
    (void)ev;
    return LIB3DSC_CONTINUE;
}

int cmd_copy(const feed_options *opt, const char *in, const char *out)
{
    feed_options tapped = *opt;
    lib3dsc_parser p;
    lib3dsc_status status;
    FILE *f = open_out(out);
    int rc;
    if (!f)
        return EXIT_USAGE;
    tapped.tap = write_file;
    tapped.tap_ctx = f;
    rc = feed_path(&tapped, in, take_event, NULL, &p, &status);
    if (rc == 0 && status < 0) {
        report_problem(in, lib3dsc_last_error(&p));
        rc = EXIT_INVALID;
    }
    return close_out(f, out, rc);
}

int cmd_repair(const feed_options *opt, int patch, const char *in, const char *out)
{
    lib3dsc_survey s;
    FILE *f;
    int rc;

    lib3dsc_survey_init(&s, grow_memory, NULL);
    if ((rc = survey(opt, in, &s)) != 0) {
        lib3dsc_survey_free(&s);
        return rc;
    }
    if ((f = open_out(out)) == NULL) {
        lib3dsc_survey_free(&s);
        return EXIT_USAGE;
    }
    rc = close_out(f, out, write_repaired(opt, &s, patch ? LIB3DSC_REPAIR_PATCH : 0u, in, out, f));
    if (rc == 0 && s.doubles)
        fprintf(stderr, "3dsc: %s: %llu DOUBLE_PERCENTAGE (0032) chunk(s) written as FLOAT_PERCENTAGE (0031)\n",
                in, (unsigned long long)s.doubles);
    if (rc == 0 && s.warnings)
        fprintf(stderr, "3dsc: %s: repaired %llu warning(s): dropped %llu chunk(s), %llu face(s), "
                        "%llu face-material list(s) shortened, %llu list(s) beside their face array moved into it\n",
                in, (unsigned long long)s.warnings, (unsigned long long)s.dropped_chunks,
                (unsigned long long)s.dropped_faces, (unsigned long long)s.shortened_lists,
                (unsigned long long)s.moved_lists);
    lib3dsc_survey_free(&s);
    return rc;
}
