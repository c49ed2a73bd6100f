// SPDX-License-Identifier: BSD-3-Clause
//
// libFuzzer target for the scene layer's round trip: the input (all of it,
// trailer bytes included) is read leniently into a Scene, written with
// write_scene and read again.  What must hold, for every input the lenient
// read takes:
//
//  - the scene writes (a read scene always writes: a refusal is a finding),
//    reporting the bytes it wrote;
//  - the output reads, lenient; its only warnings are about data the scene
//    keeps as it was (a misplaced known chunk kept as unknown, bytes past a
//    chunk's layout), and without those it reads strict;
//  - the scene read back is the scene written, field by field
//    (t3::first_difference, as cxx:write compares: keys, kept chunks and
//    raw subtrees included; the stored forms too when the input itself is
//    strict-valid, since a lenient read's forms are normalised on writing);
//  - a strict-valid input is written back byte for byte;
//  - the scene read back writes the same bytes again (a fixed point), with
//    patched lengths and with planned ones (a sink without seek).
// Any failure prints what differed and aborts.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "lib3dsc/write.hpp"
#include "scene_fields.hpp"

namespace {

[[noreturn]] void fail(const std::string &what)
{
    std::fprintf(stderr, "fuzz_scene: %s\n", what.c_str());
    std::abort();
}

std::vector<uint8_t> written(const lib3dsc::Scene &s, lib3dsc::WriteOptions::Lengths lengths, const char *what)
{
    std::vector<uint8_t> out;
    lib3dsc::WriteOptions opt;
    opt.lengths = lengths;
    lib3dsc::WriteResult w;
    if (lengths == lib3dsc::WriteOptions::Lengths::planned) {
        lib3dsc::WriteSink pipe;  // no seek
        pipe.write = [&](const void *d, size_t n) {
            const uint8_t *p = static_cast<const uint8_t *>(d);
            out.insert(out.end(), p, p + n);
            return true;
        };
        w = lib3dsc::write_scene(s, pipe, opt);
    } else {
        w = lib3dsc::write_buffer(s, out, opt);
    }
    if (!w.ok)
        fail(std::string(what) + " does not write: " + w.message);
    if (!w.message.empty() || w.error.code != LIB3DSC_OK)
        fail(std::string(what) + ": written, with an error beside it: " + w.message);
    if (w.bytes != out.size())
        fail(std::string(what) + ": reports " + std::to_string(w.bytes) + " bytes, wrote " +
             std::to_string(out.size()));
    return out;
}

// A warning about bytes the scene keeps as they were, so that writing them
// back brings the same warning (as in fuzz_writer.c's describes_kept_data):
// a known chunk where it may not stand, kept whole as an unknown one, and
// bytes past a chunk's layout, kept as its raw excess.
bool kept_data(const std::string &warning)
{
    return warning.find("known chunk where it may not stand; kept as unknown") != std::string::npos ||
           warning.find("chunk longer than its layout") != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    lib3dsc::Scene first;
    if (!lib3dsc::read_buffer(data, size, first))
        return 0;
    lib3dsc::ReadOptions strict;
    strict.strict = true;
    lib3dsc::Scene strict_scene;
    const bool valid = lib3dsc::read_buffer(data, size, strict_scene, strict).ok;

    using Lengths = lib3dsc::WriteOptions::Lengths;
    const std::vector<uint8_t> out = written(first, Lengths::patched, "the read scene");
    if (valid && out != std::vector<uint8_t>(data, data + size))
        fail("a strict-valid input is not written back byte for byte (" + std::to_string(out.size()) + " vs " +
             std::to_string(size) + " bytes)");

    lib3dsc::Scene second, second_strict;
    lib3dsc::ReadResult r = lib3dsc::read_buffer(out.data(), out.size(), second);
    if (!r.ok)
        fail("the output does not read: " + r.message);
    for (const std::string &w : second.warnings)
        if (!kept_data(w))
            fail("the output reads with a warning about other than kept data: " + w);
    if (second.warning_count == 0) {
        r = lib3dsc::read_buffer(out.data(), out.size(), second_strict, strict);
        if (!r.ok)
            fail("the output reads without warnings but not strict: " + r.message);
    }
    const std::string diff = t3::first_difference(first, second, valid);
    if (!diff.empty())
        fail("the scene read back differs: " + diff);

    if (written(second, Lengths::patched, "the scene read back") != out)
        fail("the scene read back writes other bytes (no fixed point)");
    if (written(second, Lengths::planned, "the scene read back, planned") != out)
        fail("planned lengths give other bytes than patched ones");
    return 0;
}
