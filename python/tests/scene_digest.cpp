// SPDX-License-Identifier: BSD-3-Clause
// The reference the Python tests compare lib3dsc.read with: for one file and
// one placement, every mesh the scene layer gives (as stored, or drawn by the
// Placer at the segment start, hidden ones left out, mirrored ones rewound),
// one JSON line each with its counts and a checksum of each array, taken
// straight from the scene layer's own vectors (no binding in between).
//
//     scene_digest FILE as_stored|keyframer
//
// Checksum of an array: the sum over its elements k (each read as an
// unsigned integer of its own width, floats by their bits, -0 as 0) of
// value * (k + 1), modulo 2^64.  The last line: {"lib3ds_comparable": bool},
// false where a drawing node or an ancestor starts moving after the segment
// start (lib3ds 1.3's bounds differ there; see scene/tests/test_scene_placement.cpp).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"

namespace {

template <class T>
unsigned long long checksum(const T *data, size_t n)
{
    unsigned long long sum = 0;
    for (size_t k = 0; k < n; ++k) {
        unsigned long long v = 0;
        if constexpr (sizeof(T) == 4) {
            uint32_t bits;
            const T value = data[k] + T(0);   // -0.0f as 0.0f: placing may give either
            std::memcpy(&bits, &value, 4);
            v = bits;
        } else {
            uint16_t bits;
            std::memcpy(&bits, &data[k], 2);
            v = bits;
        }
        sum += v * (k + 1);
    }
    return sum;
}

template <class T>
unsigned long long checksum(const std::vector<T> &v)
{
    return checksum(v.data(), v.size());
}

void print(const lib3dsc::Mesh &m, const std::vector<float> &points, bool mirrored)
{
    std::vector<uint32_t> faces;
    std::vector<uint16_t> flags;
    for (const lib3dsc::Face &f : m.faces) {
        faces.insert(faces.end(), {f.a, mirrored ? f.c : f.b, mirrored ? f.b : f.c});
        flags.push_back(f.flags);
    }
    std::printf("{\"points\": %zu, \"faces\": %zu, \"points_sum\": %llu, \"faces_sum\": %llu, "
                "\"uv_sum\": %llu, \"has_uv\": %s, \"face_material_sum\": %llu, \"smoothing_sum\": %llu, "
                "\"edge_flags_sum\": %llu}\n",
                points.size() / 3, m.faces.size(), checksum(points), checksum(faces), checksum(m.uvs),
                m.uvs.empty() ? "false" : "true", checksum(m.face_material), checksum(m.smoothing),
                checksum(flags));
}

bool lib3ds_comparable(const lib3dsc::Scene &scene)
{
    lib3dsc::KeyframerTree tree(scene.keyframer);
    for (size_t i = 0; i < tree.size(); ++i)
        for (int n = int(i); scene.keyframer.nodes[i].draws_mesh() && n >= 0; n = tree.parent(size_t(n)))
            for (uint16_t id : {LIB3DSC_CHUNK_POS_TRACK_TAG, LIB3DSC_CHUNK_ROT_TRACK_TAG, LIB3DSC_CHUNK_SCL_TRACK_TAG}) {
                const lib3dsc::TrackCurve *c = tree.curve(size_t(n), id);
                if (c && c->size() > 1 && c->first_frame() > scene.keyframer.segment_start)
                    return false;
            }
    return true;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: scene_digest FILE as_stored|keyframer\n");
        return 2;
    }
    lib3dsc::Scene scene;
    lib3dsc::ReadResult r = lib3dsc::read_path(argv[1], scene);
    if (!r) {
        std::fprintf(stderr, "%s\n", r.message.c_str());
        return 1;
    }
    if (std::string(argv[2]) == "as_stored") {
        for (const lib3dsc::Mesh &m : scene.meshes)
            print(m, m.points, false);
    } else {
        lib3dsc::Placement at = lib3dsc::Placer(scene).place();
        std::vector<float> xyz;
        for (const lib3dsc::DrawnInstance &d : at.drawn) {
            if (d.hidden)
                continue;
            lib3dsc::place_points(scene.meshes[d.mesh], d.transform, xyz);
            print(scene.meshes[d.mesh], xyz, d.mirrors);
        }
    }
    std::printf("{\"lib3ds_comparable\": %s}\n", lib3ds_comparable(scene) ? "true" : "false");
    return 0;
}
