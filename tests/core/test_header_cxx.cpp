// SPDX-License-Identifier: BSD-3-Clause
// The public headers are usable from C++: parse a file and count vertices.
#include <cstdio>
#include <cstdlib>

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/lib3dsc_stdio.h"

namespace {
struct Counts {
    unsigned long vertices = 0;
    unsigned long batches = 0;
};

lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
{
    auto *c = static_cast<Counts *>(user);
    if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY) {
        c->vertices += ev->u.array.count;
        c->batches++;
    }
    return LIB3DSC_CONTINUE;
}
} // namespace

int main(int argc, char **argv)
{
    if (argc != 2)
        return EXIT_FAILURE;
    lib3dsc_parser p;
    Counts counts;
    lib3dsc_init(&p, nullptr, on_event, &counts);
    lib3dsc_status st = lib3dsc_parse_path(&p, argv[1]);
    // test1.3ds: 9 meshes, 288 vertices in all
    if (st != LIB3DSC_OK || counts.vertices != 288 || counts.batches < 9) {
        std::fprintf(stderr, "status %d, %lu vertices in %lu batches\n", static_cast<int>(st),
                     counts.vertices, counts.batches);
        return EXIT_FAILURE;
    }
    std::printf("ok: %lu vertices\n", counts.vertices);
    return EXIT_SUCCESS;
}
