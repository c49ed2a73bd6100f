// SPDX-License-Identifier: BSD-3-Clause
// write_scene: every data file read, written and read again gives the same
// scene, field by field; a file the strict parser takes comes back byte for
// byte, through a seekable sink and through a pipe-like one (planned lengths).
#include "lib3dsc/write.hpp"
#include "scene_fields.hpp"
#include "test_support.hpp"

#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

namespace {

int files_tried = 0;   // round_trip's files, those under valgrind's size limit

std::vector<uint8_t> file_bytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A sink that cannot seek: the writer must plan its lengths.
lib3dsc::WriteResult write_pipe(const lib3dsc::Scene &s, std::vector<uint8_t> &out)
{
    lib3dsc::WriteSink sink;
    sink.write = [&](const void *d, size_t n) {
        const uint8_t *p = static_cast<const uint8_t *>(d);
        out.insert(out.end(), p, p + n);
        return true;
    };
    return lib3dsc::write_scene(s, sink);
}

void round_trip(const std::string &data_dir, const std::string &file, int &same_scene, int &same_bytes, int &strict_files)
{
    const std::string path = data_dir + "/" + file;
    const std::vector<uint8_t> input = file_bytes(path);
    // under valgrind only the files below 64 KiB (the native run takes every
    // one): the large ones would cost it two minutes there
    if (t3::under_valgrind() && input.size() > 65536)
        return;
    ++files_tried;
    lib3dsc::Scene first;
    if (!t3::check(bool(lib3dsc::read_buffer(input.data(), input.size(), first)), file + ": reads"))
        return;
    std::vector<uint8_t> written;
    lib3dsc::WriteResult w = lib3dsc::write_buffer(first, written);
    if (!t3::check(w.ok, file + ": writes: " + w.message))
        return;
    t3::check_eq(w.bytes, uint64_t(written.size()), file + ": bytes reported");
    lib3dsc::Scene second;
    lib3dsc::ReadResult r = lib3dsc::read_buffer(written.data(), written.size(), second);
    t3::check(r.ok, file + ": the written file reads: " + r.message);
    t3::check_eq(second.warning_count, size_t(0), file + ": the written file reads without warnings");
    lib3dsc::Scene strict;
    lib3dsc::ReadOptions so;
    so.strict = true;
    const bool valid = lib3dsc::read_buffer(input.data(), input.size(), strict, so).ok;
    // A damaged or dialect file is written well-formed: the same model, its forms normalised.
    const std::string diff = t3::first_difference(first, second, valid);
    if (t3::check(diff.empty(), file + ": the same scene after writing: " + diff))
        ++same_scene;
    if (!valid)
        std::printf("%s: not strict-valid, written well-formed: same model %s, same forms %s\n", file.c_str(),
                    diff.empty() ? "yes" : "no", t3::first_difference(first, second).empty() ? "yes" : "no");
    if (valid) {
        ++strict_files;
        if (t3::check(written == input, file + ": strict-valid, so written back byte-identical (" +
                                            std::to_string(written.size()) + " vs " + std::to_string(input.size()) + " bytes)"))
            ++same_bytes;
        std::vector<uint8_t> piped;
        lib3dsc::WriteResult p = write_pipe(first, piped);
        t3::check(p.ok && piped == input, file + ": planned lengths into a pipe give the same bytes");
        // a stream, after bytes already in it (lengths patched from its position)
        std::ostringstream out;
        out << "head";
        lib3dsc::WriteResult st = lib3dsc::write_stream(out, first);
        t3::check(st.ok && out.str() == "head" + std::string(input.begin(), input.end()),
                  file + ": write_stream from the stream's position gives the same bytes");
    }
}

// Damaged copies of the data files (a few bytes changed, a fixed seed):
// whatever a lenient read keeps writes and reads back as the same model,
// and a copy the strict parser still takes comes back byte for byte.
void mutated(const std::vector<std::string> &paths, int rounds)
{
    std::mt19937 rng(1);
    int read = 0, strict = 0, same = 0, same_bytes = 0;
    for (int round = 0; round < rounds; ++round)
        for (const std::string &path : paths) {
            std::vector<uint8_t> b = file_bytes(path);
            if (b.empty() || b.size() > 60000)
                continue;
            for (unsigned k = 0, flips = 1 + rng() % 4; k < flips; ++k)
                b[rng() % b.size()] = uint8_t(rng());
            lib3dsc::Scene first;
            if (!lib3dsc::read_buffer(b.data(), b.size(), first))
                continue;
            ++read;
            std::vector<uint8_t> out;
            lib3dsc::WriteResult w = lib3dsc::write_buffer(first, out);
            lib3dsc::Scene second, strict_read;
            const bool back = w.ok && lib3dsc::read_buffer(out.data(), out.size(), second).ok;
            const std::string diff = back ? t3::first_difference(first, second, false) : w.message;
            if (t3::check(back && diff.empty(), path + " damaged (round " + std::to_string(round) + "): " + diff))
                ++same;
            lib3dsc::ReadOptions so;
            so.strict = true;
            if (lib3dsc::read_buffer(b.data(), b.size(), strict_read, so)) {
                ++strict;
                if (t3::check(out == b, path + " damaged, still strict-valid: its bytes back"))
                    ++same_bytes;
            }
        }
    std::printf("damaged copies: %d read, %d the same model; %d strict-valid, %d byte-identical\n", read, same,
                strict, same_bytes);
    t3::check(read > 0 && strict > 0, "damaged copies were read");
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: test_write DATA_DIR REGRESSIONS_DIR\n");
        return 2;
    }
    const std::string data = argv[1];
    int files = 0, same_scene = 0, same_bytes = 0, strict_files = 0;
    for (const t3::Expected &row : t3::read_expected(data)) {
        if (row.file().rfind("invalid/", 0) == 0)
            continue;
        ++files;
        round_trip(data, row.file(), same_scene, same_bytes, strict_files);
    }
    t3::check(files >= 40, "data/expected.jsonl lists the data files");
    t3::check(files_tried == files || (t3::under_valgrind() && files_tried >= 25), "the round trip took the files");
    std::vector<std::string> paths;
    for (const t3::Expected &row : t3::read_expected(data))
        if (row.file().rfind("invalid/", 0) != 0)
            paths.push_back(data + "/" + row.file());
    mutated(paths, t3::under_valgrind() ? 2 : 10);   // a fifth of the rounds under valgrind
    // what the scene round-trip fuzz runs found (scene/tests/write_regressions): the same model back,
    // and the scene read back writes the same bytes again
    for (const char *name : {"project-version-misplaced.prj", "holder-value-dropped.3ds", "map-amount-dropped.3ds"}) {
        const std::string path = std::string(argv[2]) + "/" + name;
        const std::vector<uint8_t> b = file_bytes(path);
        lib3dsc::Scene first, second;
        std::vector<uint8_t> out, again;
        const bool ok = !b.empty() && lib3dsc::read_buffer(b.data(), b.size(), first).ok &&
                        lib3dsc::write_buffer(first, out).ok && lib3dsc::read_buffer(out.data(), out.size(), second).ok;
        t3::check(ok && t3::first_difference(first, second, false).empty(), path + ": the same model back");
        t3::check(ok && lib3dsc::write_buffer(second, again).ok && again == out,
                  path + ": read back, writes the same bytes again");
    }
    std::printf("round trip: %d files (%d taken), %d the same scene; %d strict-valid, %d byte-identical\n", files, files_tried, same_scene,
                strict_files, same_bytes);
    return tk_finish("test_write");
}
