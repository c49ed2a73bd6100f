// SPDX-License-Identifier: BSD-3-Clause
// Reading a share of a large file (lib3dsc/index.hpp): the index pass, the
// rank plan and each rank's read_objects, next to a whole read with the
// meshes streamed (ReadOptions::on_mesh, nothing kept).
//   bench_index FILE [RANKS...]      default ranks: 2
// Prints one JSON line: times in ms, bytes read, the plan's balance.
#include <lib3dsc/index.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_index FILE [RANKS...]\n");
        return 2;
    }
    const std::string path = argv[1];
    std::vector<unsigned> rank_counts;
    for (int a = 2; a < argc; ++a)
        rank_counts.push_back(unsigned(std::strtoul(argv[a], nullptr, 10)));
    if (rank_counts.empty())
        rank_counts.push_back(2);

    Clock::time_point t = Clock::now();
    lib3dsc::FileIndex index;
    lib3dsc::ReadResult r = lib3dsc::index_path(path, index);
    const double index_ms = ms_since(t);
    if (!r) {
        std::fprintf(stderr, "bench_index: %s\n", r.message.c_str());
        return 1;
    }

    lib3dsc::Scene whole;
    lib3dsc::ReadOptions stream;
    uint64_t streamed = 0;
    stream.on_mesh = [&](lib3dsc::Mesh &m) { streamed += m.vertex_count(); };
    t = Clock::now();
    r = lib3dsc::read_path(path, whole, stream);
    const double whole_ms = ms_since(t);
    if (!r) {
        std::fprintf(stderr, "bench_index: %s\n", r.message.c_str());
        return 1;
    }

    std::printf("{\"file\": \"%s\", \"bytes\": %llu, \"objects\": %zu, \"index_ms\": %.2f, \"index_bytes_read\": %llu, "
                "\"whole_read_ms\": %.1f, \"whole_vertices\": %llu, \"plans\": [",
                path.c_str(), (unsigned long long)index.file_size, index.objects.size(), index_ms,
                (unsigned long long)index.bytes_read, whole_ms, (unsigned long long)streamed);
    for (size_t k = 0; k < rank_counts.size(); ++k) {
        const unsigned n = rank_counts[k];
        t = Clock::now();
        const lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, n);
        const double plan_ms = ms_since(t);
        std::printf("%s{\"ranks\": %u, \"plan_ms\": %.3f, \"balance\": %.4f, \"per_rank\": [", k ? ", " : "", n,
                    plan_ms, plan.balance());
        for (unsigned rank = 0; rank < n; ++rank) {
            lib3dsc::Scene share;
            lib3dsc::ReadStats stats;
            t = Clock::now();
            r = lib3dsc::read_objects(path, index, plan.objects_of(rank), share, stream, &stats);
            const double ms = ms_since(t);
            if (!r) {
                std::fprintf(stderr, "bench_index: rank %u: %s\n", rank, r.message.c_str());
                return 1;
            }
            std::printf("%s{\"ms\": %.1f, \"bytes_read\": %llu, \"load\": %llu}", rank ? ", " : "", ms,
                        (unsigned long long)stats.bytes_read, (unsigned long long)plan.load[rank]);
        }
        std::printf("]}");
    }
    std::printf("]}\n");
    return 0;
}
