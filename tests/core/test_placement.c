/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * lib3dsc_chunk_allowed_in() answers as it did when the placement sets were
 * a hand-written switch in table.c: the table below holds, for every known
 * id, the parents that code allowed (hex, ranges inclusive), produced by
 * asking it about all 65536 parents of each id.  The same run checked all
 * 65536 x 65536 pairs: no id outside the chunk table was allowed anywhere
 * (66446 allowed pairs in all).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static const struct {
    uint16_t id;
    const char *parents;
} expected[] = {
    { 0x0000, "0001-FFFF" },
    { 0x0002, "4D4D" },
    { 0x0005, "4D4D" },
    { 0x0010, "1200 1300 2100 2200 2302 4600 A010 A020 A030" },
    { 0x0011, "1200 1300 2100 2200 2302 4600 A010 A020 A030" },
    { 0x0012, "1200 1300 2100 2200 2302 4600 A010 A020 A030" },
    { 0x0013, "1200 1300 2100 2200 2302 4600 A010 A020 A030" },
    { 0x0030, "A040-A042 A050 A052-A053 A084 A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0x0031, "A040-A042 A050 A052-A053 A084 A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0x0032, "A040-A042 A050 A052-A053 A084 A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0x0100, "2D2D 2D3D 3D3D" },
    { 0x1100, "3D3D" },
    { 0x1101, "3D3D" },
    { 0x1200, "3D3D" },
    { 0x1201, "3D3D" },
    { 0x1300, "3D3D" },
    { 0x1301, "3D3D" },
    { 0x1400, "3D3D" },
    { 0x1410, "3D3D" },
    { 0x1420, "3D3D" },
    { 0x1430, "3D3D" },
    { 0x1440, "3D3D" },
    { 0x1450, "3D3D" },
    { 0x1460, "3D3D" },
    { 0x1470, "3D3D" },
    { 0x1500, "3D3D" },
    { 0x2100, "3D3D" },
    { 0x2200, "3D3D" },
    { 0x2201, "3D3D" },
    { 0x2210, "2200 2302" },
    { 0x2300, "3D3D" },
    { 0x2301, "3D3D" },
    { 0x2302, "3D3D" },
    { 0x2303, "3D3D" },
    { 0x2310, "2300" },
    { 0x2D2D, "C23D" },
    { 0x2D3D, "C23D" },
    { 0x3000, "3D3D" },
    { 0x3010, "3000" },
    { 0x3020, "3000" },
    { 0x3030, "3000" },
    { 0x3040, "3000" },
    { 0x3050, "3000" },
    { 0x3060, "3000" },
    { 0x3070, "3000" },
    { 0x3080, "3000" },
    { 0x3090, "3000" },
    { 0x3D3D, "4D4D C23D" },
    { 0x3D3E, "3D3D 3DAA" },
    { 0x3DAA, "0000" },
    { 0x3DFF, "C23D" },
    { 0x4000, "3D3D" },
    { 0x4010, "4000" },
    { 0x4011, "4000" },
    { 0x4012, "4000" },
    { 0x4013, "4000" },
    { 0x4014, "4000" },
    { 0x4015, "4000" },
    { 0x4016, "4000" },
    { 0x4017, "4000" },
    { 0x4100, "4000" },
    { 0x4110, "4100" },
    { 0x4111, "4100" },
    { 0x4120, "4100" },
    { 0x4130, "4120" },
    { 0x4140, "4100" },
    { 0x4150, "4120" },
    { 0x4160, "4100" },
    { 0x4165, "4100" },
    { 0x4170, "4100" },
    { 0x4181, "4000 4100" },
    { 0x4182, "4000 4100" },
    { 0x4190, "4100 4120" },
    { 0x4600, "4000" },
    { 0x4610, "4600" },
    { 0x4620, "4600 4610" },
    { 0x4625, "4600 4610" },
    { 0x4627, "4600 4610" },
    { 0x4630, "4600 4610" },
    { 0x4640, "4600 4610" },
    { 0x4641, "4600 4610" },
    { 0x4650, "4600 4610" },
    { 0x4651, "4600 4610" },
    { 0x4652, "4600 4610" },
    { 0x4653, "4600 4610" },
    { 0x4654, "4600 4610" },
    { 0x4655, "4600 4610" },
    { 0x4656, "4600 4610" },
    { 0x4657, "4600 4610" },
    { 0x4658, "4600 4610" },
    { 0x4659, "4600 4610" },
    { 0x465A, "4600 4610" },
    { 0x465B, "4600 4610" },
    { 0x4680, "4000" },
    { 0x4700, "4000" },
    { 0x4710, "4700" },
    { 0x4720, "4700" },
    { 0x4D4D, "0000" },
    { 0x4F00, "4000" },
    { 0x4F10, "4000" },
    { 0x5000, "2D2D" },
    { 0x5010, "2D2D" },
    { 0x5011, "2D2D" },
    { 0x5020, "2D2D" },
    { 0x6000, "2D3D" },
    { 0x6005, "2D3D" },
    { 0x6010, "2D3D" },
    { 0x6020, "2D3D" },
    { 0x6030, "2D3D" },
    { 0x6040, "2D3D" },
    { 0x6050, "2D3D" },
    { 0x6060, "2D3D" },
    { 0x6070, "2D3D" },
    { 0x6080, "2D3D" },
    { 0x6090, "2D3D" },
    { 0x60A0, "2D3D" },
    { 0x6100, "2D3D" },
    { 0x6110, "2D3D" },
    { 0x6120, "2D3D" },
    { 0x6130, "2D3D" },
    { 0x6140, "2D3D" },
    { 0x6150, "2D3D" },
    { 0x6160, "2D3D" },
    { 0x7000, "2D2D 2D3D 3D3D B000" },
    { 0x7001, "2D2D 2D3D 3D3D B000" },
    { 0x7010, "7001" },
    { 0x7011, "7001" },
    { 0x7012, "7001" },
    { 0x7020, "7001" },
    { 0x7030, "2D2D 2D3D 3D3D B000" },
    { 0x80F0, "B001-B007" },
    { 0xA000, "AFFF" },
    { 0xA010, "AFFF" },
    { 0xA020, "AFFF" },
    { 0xA030, "AFFF" },
    { 0xA040, "AFFF" },
    { 0xA041, "AFFF" },
    { 0xA042, "AFFF" },
    { 0xA050, "AFFF" },
    { 0xA052, "AFFF" },
    { 0xA053, "AFFF" },
    { 0xA080, "AFFF" },
    { 0xA081, "AFFF" },
    { 0xA082, "AFFF" },
    { 0xA083, "AFFF" },
    { 0xA084, "AFFF" },
    { 0xA085, "AFFF" },
    { 0xA087, "AFFF" },
    { 0xA088, "AFFF" },
    { 0xA08A, "AFFF" },
    { 0xA08C, "AFFF" },
    { 0xA08E, "AFFF" },
    { 0xA100, "AFFF" },
    { 0xA200, "AFFF" },
    { 0xA204, "AFFF" },
    { 0xA210, "AFFF" },
    { 0xA220, "AFFF" },
    { 0xA230, "AFFF" },
    { 0xA240, "AFFF" },
    { 0xA250, "AFFF" },
    { 0xA252, "A230 AFFF" },
    { 0xA300, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA310, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C AFFF" },
    { 0xA320, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA321, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA322, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA324, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA325, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA326, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA328, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA32A, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA32C, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA32E, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA330, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA332, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA334, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA336, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA338, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA33A, "AFFF" },
    { 0xA33C, "AFFF" },
    { 0xA33D, "AFFF" },
    { 0xA33E, "AFFF" },
    { 0xA340, "AFFF" },
    { 0xA342, "AFFF" },
    { 0xA344, "AFFF" },
    { 0xA346, "AFFF" },
    { 0xA348, "AFFF" },
    { 0xA34A, "AFFF" },
    { 0xA34C, "AFFF" },
    { 0xA351, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA353, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA354, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA356, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA358, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA35A, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA35C, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA360, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA362, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA364, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA366, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xA368, "A200 A204 A210 A220 A230 A33A A33C-A33E A340 A342 A344 A346 A348 A34A A34C" },
    { 0xAFFF, "3D3D 3DAA 3DFF" },
    { 0xB000, "4D4D C23D" },
    { 0xB001, "B000" },
    { 0xB002, "B000" },
    { 0xB003, "B000" },
    { 0xB004, "B000" },
    { 0xB005, "B000" },
    { 0xB006, "B000" },
    { 0xB007, "B000" },
    { 0xB008, "B000" },
    { 0xB009, "B000" },
    { 0xB00A, "B000" },
    { 0xB010, "B001-B007" },
    { 0xB011, "B001-B007" },
    { 0xB012, "B001-B007" },
    { 0xB013, "B001-B007" },
    { 0xB014, "B001-B007" },
    { 0xB015, "B001-B007" },
    { 0xB020, "B001-B007" },
    { 0xB021, "B001-B007" },
    { 0xB022, "B001-B007" },
    { 0xB023, "B001-B007" },
    { 0xB024, "B001-B007" },
    { 0xB025, "B001-B007" },
    { 0xB026, "B001-B007" },
    { 0xB027, "B001-B007" },
    { 0xB028, "B001-B007" },
    { 0xB029, "B001-B007" },
    { 0xB030, "B001-B007" },
    { 0xC23D, "0000" },
};

#define N_EXPECTED (sizeof expected / sizeof expected[0])

/* Marks the parents a range list names; returns how many. */
static unsigned long parse_ranges(const char *s, unsigned char *allowed)
{
    unsigned long n = 0;
    memset(allowed, 0, 65536);
    while (*s) {
        char *end;
        unsigned long lo = strtoul(s, &end, 16), hi = lo, p;
        if (*end == '-')
            hi = strtoul(end + 1, &end, 16);
        if (end == s || lo > hi || hi > 0xFFFFu) {
            CHECK(!"a malformed range list");
            break;
        }
        for (p = lo; p <= hi; p++)
            allowed[p] = 1;
        n += hi - lo + 1;
        for (s = end; *s == ' '; s++) {
        }
    }
    return n;
}

static int is_expected(unsigned id)
{
    size_t i;
    for (i = 0; i < N_EXPECTED; i++)
        if (expected[i].id == id)
            return 1;
    return 0;
}

/* Every known id against every parent. */
static void test_known_ids(void)
{
    static unsigned char allowed[65536];
    unsigned long total = 0, wrong = 0;
    size_t i;
    unsigned p;
    CASE_BEGIN;
    for (i = 0; i < N_EXPECTED; i++) {
        unsigned long ids_wrong = 0;
        total += parse_ranges(expected[i].parents, allowed);
        for (p = 0; p <= 0xFFFFu; p++)
            ids_wrong += (lib3dsc_chunk_allowed_in(expected[i].id, (uint16_t)p) != 0) != allowed[p];
        if (ids_wrong)
            fprintf(stderr, "chunk %04X: %lu parents answered differently\n", expected[i].id, ids_wrong);
        wrong += ids_wrong;
    }
    CHECK_EQ_INT(wrong, 0);
    CHECK_EQ_INT(total, 66446);
    CASE_END("known ids, all parents");
}

/* The chunk table knows exactly the expected ids, and an id it does not
 * know is allowed nowhere: checked under no parent, two unknown parents and
 * eight known chunks (a different eight for each id, so every known chunk
 * is tried as the parent of some 2000 unknown ids; all of them for every
 * id would take a minute under valgrind). */
static void test_unknown_ids(void)
{
    unsigned long known = 0, wrong = 0;
    unsigned id;
    size_t i;
    CASE_BEGIN;
    for (id = 0; id <= 0xFFFFu; id++) {
        int in_table = lib3dsc_chunk_lookup((uint16_t)id) != NULL;
        CHECK_EQ_INT(in_table, is_expected(id));
        if (in_table) {
            known++;
            continue;
        }
        wrong += lib3dsc_chunk_allowed_in((uint16_t)id, 0) != 0;
        wrong += lib3dsc_chunk_allowed_in((uint16_t)id, 0x0001) != 0;
        wrong += lib3dsc_chunk_allowed_in((uint16_t)id, 0xFFFF) != 0;
        for (i = 0; i < 8; i++)
            wrong += lib3dsc_chunk_allowed_in((uint16_t)id, expected[(id * 8u + i) % N_EXPECTED].id) != 0;
    }
    CHECK_EQ_INT(known, N_EXPECTED);
    CHECK_EQ_INT(wrong, 0);
    CASE_END("unknown ids");
}

/* The set values are part of the ABI: generated from the set list, they
 * must keep their order. */
static void test_set_values(void)
{
    static const int sets[] = {
        LIB3DSC_PARENTS_ROOT, LIB3DSC_PARENTS_ANY, LIB3DSC_PARENTS_PRJ, LIB3DSC_PARENTS_SCALE,
        LIB3DSC_PARENTS_SHAPER, LIB3DSC_PARENTS_LOFTER, LIB3DSC_PARENTS_MAIN, LIB3DSC_PARENTS_MAIN_PRJ,
        LIB3DSC_PARENTS_MDATA, LIB3DSC_PARENTS_MDATA_MLIB, LIB3DSC_PARENTS_COLOR, LIB3DSC_PARENTS_PERCENT,
        LIB3DSC_PARENTS_FOG, LIB3DSC_PARENTS_DCUE, LIB3DSC_PARENTS_DEFVIEW, LIB3DSC_PARENTS_OBJECT,
        LIB3DSC_PARENTS_OBJ_MESH, LIB3DSC_PARENTS_MESH, LIB3DSC_PARENTS_FACES, LIB3DSC_PARENTS_FACES_MESH,
        LIB3DSC_PARENTS_LIGHT, LIB3DSC_PARENTS_LIGHT_SPOT, LIB3DSC_PARENTS_CAMERA, LIB3DSC_PARENTS_VIEWPORT,
        LIB3DSC_PARENTS_LAYOUT, LIB3DSC_PARENTS_MATLIB, LIB3DSC_PARENTS_MAT, LIB3DSC_PARENTS_MAT_BUMP,
        LIB3DSC_PARENTS_MAT_MAP, LIB3DSC_PARENTS_MAP, LIB3DSC_PARENTS_KF, LIB3DSC_PARENTS_NODE,
    };
    size_t i;
    CASE_BEGIN;
    for (i = 0; i < sizeof sets / sizeof sets[0]; i++)
        CHECK_EQ_INT(sets[i], i);
    CHECK_EQ_INT(LIB3DSC_PARENTS_COUNT_, 32);
    CASE_END("set values");
}

int main(void)
{
    test_set_values();
    test_known_ids();
    test_unknown_ids();
    return tk_finish("test_placement");
}
