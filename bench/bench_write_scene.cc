// SPDX-License-Identifier: BSD-3-Clause
// write_scene from memory on a large file: the file is read into a Scene
// (not timed), then written, each write timed on its own:
//   file     write_path to OUT (a file; lengths patched through its seek)
//   discard  a sink that drops the bytes and whose seek does nothing
//            (patched lengths, one pass: the writer's own cost)
//   planned  a sink that drops the bytes without a seek (lengths planned:
//            two passes)
// Memory: the peak resident set during each write over the resident set
// before it, from /proc/self/status (VmHWM reset to VmRSS through
// /proc/self/clear_refs before each write, so the peak is that write's).
//
//   bench_write_scene FILE OUT
// Prints one JSON line: wall, user and system times in ms, RSS in KiB, bytes
// written.
#include <lib3dsc/write.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

long status_kib(const char *field)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    const size_t n = std::strlen(field);
    while (std::getline(in, line))
        if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':')
            return std::stol(line.substr(n + 1));
    return -1;
}

// Sets VmHWM to the current VmRSS (Linux 4.0 on); false when refused.
bool reset_peak()
{
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return bool(out);
}

double cpu_ms(bool system)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    const struct timeval &t = system ? u.ru_stime : u.ru_utime;
    return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3;
}

struct Measured {
    double ms = 0, user_ms = 0, sys_ms = 0;
    long rss_before_kib = 0, peak_kib = 0;
    uint64_t bytes = 0;
};

template <class Write>
bool measure(const char *what, Write write, Measured &m)
{
    if (!reset_peak()) {
        std::fprintf(stderr, "bench_write_scene: cannot reset the peak RSS (/proc/self/clear_refs)\n");
        return false;
    }
    m.rss_before_kib = status_kib("VmRSS");
    const double user = cpu_ms(false), sys = cpu_ms(true);
    const Clock::time_point t = Clock::now();
    lib3dsc::WriteResult r = write();
    m.ms = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    m.user_ms = cpu_ms(false) - user;
    m.sys_ms = cpu_ms(true) - sys;
    m.peak_kib = status_kib("VmHWM");
    m.bytes = r.bytes;
    if (!r)
        std::fprintf(stderr, "bench_write_scene: %s: %s\n", what, r.message.c_str());
    return bool(r);
}

void print(const char *name, const Measured &m, bool last)
{
    std::printf("\"%s\": {\"ms\": %.1f, \"user_ms\": %.1f, \"sys_ms\": %.1f, \"rss_before_kib\": %ld, \"peak_kib\": %ld, \"extra_kib\": %ld, "
                "\"bytes\": %llu}%s",
                name, m.ms, m.user_ms, m.sys_ms, m.rss_before_kib, m.peak_kib, m.peak_kib - m.rss_before_kib,
                static_cast<unsigned long long>(m.bytes), last ? "" : ", ");
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: bench_write_scene FILE OUT\n");
        return 2;
    }
    lib3dsc::Scene scene;
    const Clock::time_point t = Clock::now();
    lib3dsc::ReadResult r = lib3dsc::read_path(argv[1], scene);
    const double read_ms = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    if (!r) {
        std::fprintf(stderr, "bench_write_scene: %s\n", r.message.c_str());
        return 1;
    }
    const long scene_kib = status_kib("VmRSS");

    Measured file, discard, planned;
    lib3dsc::WriteSink drop;
    drop.write = [](const void *, size_t) { return true; };
    drop.seek = [](uint64_t) { return true; };
    lib3dsc::WriteSink drop_no_seek;
    drop_no_seek.write = drop.write;
    const bool ok = measure("file", [&] { return lib3dsc::write_path(argv[2], scene); }, file) &&
                    measure("discard", [&] { return lib3dsc::write_scene(scene, drop); }, discard) &&
                    measure("planned", [&] { return lib3dsc::write_scene(scene, drop_no_seek); }, planned);
    if (!ok)
        return 1;
    std::printf("{\"read_ms\": %.1f, \"scene_rss_kib\": %ld, ", read_ms, scene_kib);
    print("file", file, false);
    print("discard", discard, false);
    print("planned", planned, true);
    std::printf("}\n");
    return 0;
}
