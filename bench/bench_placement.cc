// SPDX-License-Identifier: BSD-3-Clause
// The scene layer's placement on a large file: what a reader that places
// by the keyframer pays (it must keep the meshes: the keyframer comes last),
// next to reading as stored with the meshes streamed (ReadOptions::on_mesh).
//   bench_placement stored FILE     stream the meshes, keep nothing
//   bench_placement placed FILE     keep the meshes, place them at the segment
//                                   start and again at a second frame
// Prints one JSON line: times in ms of each step, peak RSS in MiB, counts.
#include <lib3dsc/placement.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double peak_mib()
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;   // Linux: KiB
}

// Every visible drawn instance placed (one buffer per instance, as an output
// keeps them); returns the floats written.
size_t place_all(const lib3dsc::Scene &scene, const lib3dsc::Placement &at,
                 std::vector<std::vector<float>> &out)
{
    size_t floats = 0;
    out.resize(at.drawn.size());
    for (size_t i = 0; i < at.drawn.size(); ++i) {
        const lib3dsc::DrawnInstance &d = at.drawn[i];
        if (d.hidden) {
            out[i].clear();
            continue;
        }
        lib3dsc::place_points(scene.meshes[d.mesh], d.transform, out[i]);
        floats += out[i].size();
    }
    return floats;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3 || (std::strcmp(argv[1], "stored") != 0 && std::strcmp(argv[1], "placed") != 0)) {
        std::fprintf(stderr, "usage: bench_placement stored|placed FILE\n");
        return 2;
    }
    lib3dsc::Scene scene;
    lib3dsc::ReadOptions opt;
    size_t vertices = 0;
    const bool placed = std::strcmp(argv[1], "placed") == 0;
    if (!placed)
        opt.on_mesh = [&vertices](lib3dsc::Mesh &m) { vertices += m.vertex_count(); };
    Clock::time_point t = Clock::now();
    lib3dsc::ReadResult r = lib3dsc::read_path(argv[2], scene, opt);
    const double read_ms = ms_since(t);
    if (!r) {
        std::fprintf(stderr, "bench_placement: %s\n", r.message.c_str());
        return 1;
    }
    if (!placed) {
        std::printf("{\"mode\": \"stored\", \"read_ms\": %.1f, \"vertices\": %zu, \"peak_mib\": %.1f}\n", read_ms,
                    vertices, peak_mib());
        return 0;
    }
    t = Clock::now();
    lib3dsc::Placer placer(scene);
    const double placer_ms = ms_since(t);
    t = Clock::now();
    lib3dsc::Placement first = placer.place();
    std::vector<std::vector<float>> points;
    const size_t floats = place_all(scene, first, points);
    const double first_ms = ms_since(t);
    // A new time step: evaluate again and re-place the kept geometry into the same buffers.
    lib3dsc::FrameRange frames = placer.frames();
    t = Clock::now();
    lib3dsc::PlaceOptions later;
    later.frame = frames.start + 0.5 * (frames.end - frames.start) + 0.25;
    lib3dsc::Placement second = placer.place(later);
    place_all(scene, second, points);
    const double step_ms = ms_since(t);
    std::printf("{\"mode\": \"placed\", \"read_ms\": %.1f, \"placer_ms\": %.1f, \"first_place_ms\": %.1f, "
                "\"time_step_ms\": %.1f, \"drawn\": %zu, \"placed_vertices\": %zu, \"animated\": %s, "
                "\"peak_mib\": %.1f}\n",
                read_ms, placer_ms, first_ms, step_ms, first.drawn.size(), floats / 3,
                placer.is_animated() ? "true" : "false", peak_mib());
    return 0;
}
