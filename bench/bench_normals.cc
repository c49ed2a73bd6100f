// SPDX-License-Identifier: BSD-3-Clause
// The scene layer's smoothing-group normals (smooth_normals) alone, on one
// core, in nanoseconds per face:
//   bench_normals [--reps N] [FILE]
// Without FILE, on three meshes built in memory near the 16-bit limits: a
// smooth grid (one group), a faceted grid in 8 x 1 quad patches with their
// own vertices, every mask 0 (the faceted meshes of gen3ds --profile real),
// and a mesh of private vertices per face, every mask 0.  With FILE, on every
// mesh of the file (read as stored, not timed), as one figure.  Each case runs
// N times (default 15) into one reused SmoothNormals, as a reader does across
// meshes; prints one JSON line per case: faces, output points, median and
// fastest ns per face, and a digest (FNV-1a, 64-bit) of the output's bits
// (points, normals, corners): the same digest, the same normals bit for bit.
#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using lib3dsc::Mesh;

float height(float x, float y)
{
    return 4.0f * std::sin(x * 0.07f) * std::cos(y * 0.05f) + std::sin(x * 0.31f + y * 0.23f);
}

void add_point(Mesh &m, float x, float y)
{
    m.points.insert(m.points.end(), {x, y, height(x, y)});
}

void add_face(Mesh &m, uint32_t a, uint32_t b, uint32_t c, uint32_t mask)
{
    m.faces.push_back({uint16_t(a), uint16_t(b), uint16_t(c), 7});
    m.smoothing.push_back(mask);
    m.face_material.push_back(-1);
}

// patches of w x h quads, each with its own (w + 1) x (h + 1) vertices, across x down
Mesh grid(uint32_t across, uint32_t down, uint32_t w, uint32_t h, uint32_t mask)
{
    Mesh m;
    m.has_smoothing = true;
    for (uint32_t py = 0; py < down; ++py)
        for (uint32_t px = 0; px < across; ++px) {
            const uint32_t first = uint32_t(m.vertex_count());
            for (uint32_t r = 0; r <= h; ++r)
                for (uint32_t c = 0; c <= w; ++c)
                    add_point(m, float(px * w + c), float(py * h + r));
            for (uint32_t r = 0; r < h; ++r)
                for (uint32_t c = 0; c < w; ++c) {
                    const uint32_t tl = first + r * (w + 1) + c, tr = tl + 1, bl = tl + w + 1, br = bl + 1;
                    add_face(m, tl, tr, br, mask);
                    add_face(m, tl, br, bl, mask);
                }
        }
    return m;
}

// three private vertices per face, mask 0
Mesh private_faces(uint32_t faces)
{
    Mesh m;
    m.has_smoothing = true;
    for (uint32_t f = 0; f < faces; ++f) {
        const float x = float(f % 128), y = float(f / 128);
        const uint32_t first = uint32_t(m.vertex_count());
        add_point(m, x, y);
        add_point(m, x + 1, y);
        add_point(m, x + 1, y + 1);
        add_face(m, first, first + 1, first + 2, 0);
    }
    return m;
}

void digest(uint64_t &h, const void *data, size_t bytes)
{
    const unsigned char *b = static_cast<const unsigned char *>(data);
    for (size_t i = 0; i < bytes; ++i)
        h = (h ^ b[i]) * 1099511628211ull;
}

struct Result {
    size_t faces = 0, points = 0;
    double median_ns = 0, best_ns = 0;
    uint64_t digest = 14695981039346656037ull;
};

Result run(const std::vector<const Mesh *> &meshes, int reps)
{
    Result r;
    lib3dsc::SmoothNormals out;
    std::vector<double> per_face;
    for (const Mesh *m : meshes)
        r.faces += m->face_count();
    for (int i = 0; i < reps; ++i) {
        size_t points = 0;
        const auto t = std::chrono::steady_clock::now();
        for (const Mesh *m : meshes) {
            lib3dsc::smooth_normals(*m, out);
            points += out.point_source.size();
            if (i == 0) {
                digest(r.digest, out.point_source.data(), out.point_source.size() * sizeof(uint32_t));
                digest(r.digest, out.normals.data(), out.normals.size() * sizeof(float));
                digest(r.digest, out.corners.data(), out.corners.size() * sizeof(uint32_t));
            }
        }
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t).count();
        per_face.push_back(ns / double(std::max<size_t>(1, r.faces)));
        r.points = points;
    }
    std::sort(per_face.begin(), per_face.end());
    r.median_ns = per_face[per_face.size() / 2];
    r.best_ns = per_face.front();
    return r;
}

void print(const char *name, const Result &r)
{
    std::printf("{\"mesh\": \"%s\", \"faces\": %zu, \"points\": %zu, \"ns_per_face\": %.2f, "
                "\"best_ns_per_face\": %.2f, \"digest\": \"%016llx\"}\n",
                name, r.faces, r.points, r.median_ns, r.best_ns, (unsigned long long)r.digest);
}

}  // namespace

int main(int argc, char **argv)
{
    int reps = 15, a = 1;
    if (argc > 2 && std::strcmp(argv[1], "--reps") == 0) {
        reps = std::atoi(argv[2]);
        a = 3;
    }
    if (reps < 1 || argc > a + 1) {
        std::fprintf(stderr, "usage: bench_normals [--reps N] [FILE]\n");
        return 2;
    }
    if (argc == a + 1) {
        lib3dsc::Scene scene;
        lib3dsc::ReadResult rr = lib3dsc::read_path(argv[a], scene);
        if (!rr) {
            std::fprintf(stderr, "bench_normals: %s\n", rr.message.c_str());
            return 1;
        }
        std::vector<const Mesh *> meshes;
        for (const Mesh &m : scene.meshes)
            meshes.push_back(&m);
        print(argv[a], run(meshes, reps));
        return 0;
    }
    const Mesh smooth = grid(1, 1, 180, 180, 1);               // 32761 vertices, 64800 faces
    const Mesh faceted = grid(60, 60, 8, 1, 0);                // 64800 vertices, 57600 faces
    const Mesh separate = private_faces(21845);                // 65535 vertices
    print("smooth", run({&smooth}, reps));
    print("faceted", run({&faceted}, reps));
    print("private", run({&separate}, reps));
    return 0;
}
