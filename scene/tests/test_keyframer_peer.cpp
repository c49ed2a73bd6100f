// SPDX-License-Identifier: BSD-3-Clause
// The keyframer model against lib3ds 1.3 (test-only peer, through
// probe_lib3ds_eval) on every data file with a keyframer section: the node
// matrices, and the bounds of every drawn mesh, at the segment's start,
// middle, end and a fractional frame, ease off (lib3ds ignores ease).
// Left out, and counted, where lib3ds 1.3 differs by design (see
// lib3ds_differs: before a first key, end-key TCB, rotation deltas of 180
// degrees or more).  Agreement: within 1e-5 of the scene's size (the diagonal of
// the stored vertices' bounds, or the compared values' magnitude if larger).
// The drawn bounds use the morph track's object where it has the node's
// vertex count (as placement.hpp; the probe does the same with lib3ds's
// evaluation of the morph track); hide states are compared where lib3ds 1.3
// evaluates them (a one-key hide track); cameras' FOV and roll and lights'
// colour, hotspot and falloff wherever the node has the track.
// Also, where KFCURTIME is in ticks (3ds Max), the vertices placed at that
// frame must be the stored ones.
//
//     test_keyframer_peer PROBE DATA_DIR
#include <lib3dsc/keyframer.hpp>
#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "test_support.hpp"

using namespace lib3dsc;

namespace {

// What the test needs from a file, read by the scene builder (read_path):
// the keyframer, the meshes by name (the first of a name, as lib3ds finds
// them) and the bounds of every stored vertex.
struct Collector {
    Scene scene;
    std::map<std::string, const Mesh *> meshes;
    double lo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, hi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX};

    bool read(const std::string &path)
    {
        if (!read_path(path, scene))
            return false;
        for (const Mesh &m : scene.meshes) {
            meshes.emplace(m.name, &m);
            for (size_t i = 0; i < m.points.size(); ++i) {
                lo[i % 3] = std::min(lo[i % 3], double(m.points[i]));
                hi[i % 3] = std::max(hi[i % 3], double(m.points[i]));
            }
        }
        return true;
    }

    double size() const
    {
        if (lo[0] > hi[0])
            return 1;
        return std::max(1e-6, std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                        (hi[2] - lo[2]) * (hi[2] - lo[2])));
    }
};

struct PeerRow {
    double frame;
    unsigned id;
    std::vector<double> numbers;
    std::string name;
};

// Lines "node ..." and "draw ..." of the probe, keyed by kind.
std::vector<std::pair<std::string, PeerRow>> run_probe(const std::string &probe, const std::string &file,
                                                       const std::vector<double> &frames)
{
    std::ostringstream cmd;
    cmd << "'" << probe << "' '" << file << "'";
    for (double f : frames)
        cmd << " " << f;
    std::vector<std::pair<std::string, PeerRow>> rows;
    std::unique_ptr<FILE, int (*)(FILE *)> pipe(popen(cmd.str().c_str(), "r"), pclose);
    if (!pipe)
        return rows;
    char line[4096];
    while (std::fgets(line, sizeof line, pipe.get())) {
        std::istringstream in(line);
        std::string kind;
        PeerRow r;
        in >> kind >> r.frame >> r.id;
        // node: type + 16; draw: n + 6; camera: fov roll; light: r g b hotspot falloff; hide: 0|1
        size_t count = kind == "node" ? 17 : kind == "draw" ? 7 : kind == "camera" ? 2 : kind == "light" ? 5
                     : kind == "hide" ? 1 : 0;
        for (size_t i = 0; i < count; ++i) {
            double x;
            in >> x;
            r.numbers.push_back(x);
        }
        std::getline(in >> std::ws, r.name);
        while (!r.name.empty() && (r.name.back() == '\n' || r.name.back() == '\r'))
            r.name.pop_back();
        if (count && t3::check(r.numbers.size() == count && !r.name.empty(), "probe line parses: " + std::string(line)))
            rows.emplace_back(kind, r);
    }
    return rows;
}

struct Totals {
    int files = 0, nodes = 0, compared = 0, draws = 0, mirrored = 0, unmatched = 0;
    int track_values = 0, track_files = 0;   // camera and light track values compared
    int hidden = 0, hide_left_out = 0, morphed = 0, mirror_drawn = 0;   // mirror_drawn: det(transform) < 0   // hidden nodes agreed on; drawn bounds of a morph target
    int tick_files = 0;   // KFCURTIME in ticks
    int skipped[4] = {0, 0, 0, 0};   // by lib3ds_differs' reason
    double worst = 0;   // largest error / tolerance
};

// Where lib3ds 1.3 differs from the model by design, for the matrix tracks
// (position, rotation, scale) of node i or an ancestor, at frame t:
//  1  before a multi-key track's first key: lib3ds returns the last key;
//  2  next to an end key with stored TCB values (no loop): lib3ds 1.3 ignores
//     TCB on end keys (the model applies it, as lib3ds 2.0 does);
//  3  within a key of either side of a rotation delta of 180 degrees or more:
//     lib3ds's tangents take the short arc there, and its slerp leaves the
//     axis at a whole turn (the model turns by the keyed angle).
// Returns 0 where they must agree.
// For the other tracks (FOV, roll, colour, hotspot, falloff: ids, of node i
// alone, as no child inherits them) rules 1 and 2 apply alike.
const std::vector<uint16_t> matrix_tracks{LIB3DSC_CHUNK_POS_TRACK_TAG, LIB3DSC_CHUNK_ROT_TRACK_TAG,
                                          LIB3DSC_CHUNK_SCL_TRACK_TAG};

int lib3ds_differs(const Keyframer &kf, const KeyframerTree &tree, size_t i, double t,
                   const std::vector<uint16_t> &ids = matrix_tracks, bool inherited = true)
{
    for (int n = int(i); n >= 0; n = inherited ? tree.parent(size_t(n)) : -1)
        for (uint16_t id : ids) {
            const TrackCurve *c = tree.curve(size_t(n), id);
            const Track *track = kf.nodes[size_t(n)].track(id);
            if (!c || c->size() < 2 || !track)
                continue;
            if (t < c->first_frame())
                return 1;
            // The track's keys sorted as the curve has them.
            std::vector<Key> keys = track->keys;
            std::stable_sort(keys.begin(), keys.end(), [](const Key &a, const Key &b) { return a.frame < b.frame; });
            auto has_tcb = [](const Key &k) { return k.tension != 0 || k.continuity != 0 || k.bias != 0; };
            const size_t last = keys.size() - 1;
            if (!track->loops() && ((has_tcb(keys[0]) && t < keys[1].frame) ||
                                    (has_tcb(keys[last]) && t > keys[last - 1].frame)))
                return 2;
            double span = c->last_frame() - c->first_frame(), tw = t;
            if (c->wraps() && span > 0 && t >= c->last_frame())   // the key range, as lib3ds wraps it
                tw = c->first_frame() + std::fmod(t - c->first_frame(), span);
            if (id == LIB3DSC_CHUNK_ROT_TRACK_TAG)
                for (size_t k = 1; k < keys.size(); ++k)
                    if (std::fabs(keys[k].value[0]) >= 3.14159265358979 &&
                        tw > keys[k < 2 ? 0 : k - 2].frame && tw < keys[std::min(k + 1, last)].frame)
                        return 3;
        }
    return 0;
}

// The largest distance between a drawn vertex at frame t and its stored position.
double stored_mismatch(const Collector &col, const KeyframerTree &tree, double t)
{
    EvalOptions no_ease;
    no_ease.ease = false;
    std::vector<NodePose> poses = tree.evaluate(t, no_ease);
    double worst = 0;
    for (size_t i = 0; i < tree.size(); ++i) {
        const KeyframerNode &node = col.scene.keyframer.nodes[i];
        auto m = col.meshes.find(node.name);
        if (!node.draws_mesh() || m == col.meshes.end())
            continue;
        Mat4 v = mesh_vertex_transform(poses[i].world, node.pivot, m->second->matrix);
        const std::vector<float> &p = m->second->points;
        for (size_t k = 0; k + 2 < p.size(); k += 3) {
            std::array<double, 3> a = mat4_apply(v, {{p[k], p[k + 1], p[k + 2]}});
            for (size_t c = 0; c < 3; ++c)
                worst = std::max(worst, std::fabs(a[c] - p[k + c]));
        }
    }
    return worst;
}

// A camera's FOV and roll, or a light's colour, hotspot and falloff, at the
// row's frame: each track the node has, against lib3ds's value (the same
// unit: degrees, colour 0..1), within 1e-5 of the value's size (at least 1).
// Returns how many were compared.
int check_tracks(const std::string &kind, const PeerRow &r, const Keyframer &kf, const KeyframerTree &tree, size_t i,
                 const NodePose &pose, const std::string &label, Totals &tot)
{
    struct Value {
        uint16_t track;
        std::optional<double> ours;
        double theirs;
        const char *what;
    };
    std::vector<Value> values;
    if (kind == "camera") {
        values.push_back({LIB3DSC_CHUNK_FOV_TRACK_TAG, pose.fov, r.numbers[0], "FOV"});
        values.push_back({LIB3DSC_CHUNK_ROLL_TRACK_TAG, pose.roll, r.numbers[1], "roll"});
    } else {
        for (size_t k = 0; k < 3; ++k)
            values.push_back({LIB3DSC_CHUNK_COL_TRACK_TAG,
                              pose.color ? std::optional<double>((*pose.color)[k]) : std::nullopt, r.numbers[k],
                              "colour"});
        values.push_back({LIB3DSC_CHUNK_HOT_TRACK_TAG, pose.hotspot, r.numbers[3], "hotspot"});
        values.push_back({LIB3DSC_CHUNK_FALL_TRACK_TAG, pose.falloff, r.numbers[4], "falloff"});
    }
    int compared = 0;
    for (const Value &v : values) {
        if (!v.ours)
            continue;
        if (int why = lib3ds_differs(kf, tree, i, r.frame, {v.track}, false)) {
            ++tot.skipped[why];
            continue;
        }
        std::ostringstream what;
        what << label << " " << kind << " node " << i << " '" << r.name << "' frame " << r.frame << " " << v.what;
        t3::check_near(*v.ours, v.theirs, 1e-5 * std::max(1.0, std::fabs(v.theirs)), what.str());
        ++tot.track_values;
        ++compared;
    }
    return compared;
}

void check_file(const std::string &probe, const std::filesystem::path &path, Totals &tot)
{
    Collector col;
    if (!col.read(path.string()) || col.scene.keyframer.nodes.empty())
        return;
    const Keyframer &kf = col.scene.keyframer;
    const double s = kf.segment_start, e = kf.has_segment ? kf.segment_end : kf.segment_start;
    const std::vector<double> frames{s, 0.5 * (s + e), e, std::floor(s + 0.37 * (e - s)) + 0.375};
    KeyframerTree tree(kf);
    EvalOptions no_ease;
    no_ease.ease = false;
    std::map<double, std::vector<NodePose>> poses;
    for (double f : frames)
        poses[f] = tree.evaluate(f, no_ease);
    // Our nodes by (id, name); ambiguous pairs are left out and counted.
    std::map<std::pair<unsigned, std::string>, std::vector<size_t>> ours;
    for (size_t i = 0; i < tree.size(); ++i)
        ours[{tree.node_id(i), kf.nodes[i].name}].push_back(i);
    const double size = col.size();
    const std::string label = path.filename().string();
    ++tot.files;
    tot.nodes += int(tree.size());
    int file_compared = 0, file_skipped = 0, file_tracks = 0;
    for (const auto &row : run_probe(probe, path.string(), frames)) {
        const PeerRow &r = row.second;
        auto it = ours.find({r.id, r.name});
        if (it == ours.end() || it->second.size() != 1) {
            ++tot.unmatched;
            continue;
        }
        size_t i = it->second.front();
        if (row.first == "camera" || row.first == "light") {
            file_tracks += check_tracks(row.first, r, kf, tree, i, poses[r.frame][i], label, tot);
            continue;
        }
        if (row.first == "hide") {
            // lib3ds 1.3 hides a node over every frame when its hide track has
            // one key (the model: from the key on) and never with more keys.
            const TrackCurve *c = tree.curve(i, LIB3DSC_CHUNK_HIDE_TRACK_TAG);
            if (c && (c->size() > 1 || r.frame < c->first_frame())) {
                ++tot.hide_left_out;
                continue;
            }
            t3::check_eq(poses[r.frame][i].hidden, r.numbers[0] != 0,
                         label + " node " + std::to_string(i) + " '" + r.name + "' hidden at frame " + std::to_string(r.frame));
            tot.hidden += poses[r.frame][i].hidden;
            continue;
        }
        if (int why = lib3ds_differs(kf, tree, i, r.frame)) {
            ++tot.skipped[why];
            ++file_skipped;
            continue;
        }
        const NodePose &pose = poses[r.frame][i];
        std::ostringstream what;
        what << label << " node " << i << " '" << r.name << "' frame " << r.frame;
        double err = 0, mag = size;
        if (row.first == "node") {
            // Distance between the two matrices' images of the scene's bound corners.
            for (int corner = 0; corner < 8; ++corner) {
                std::array<double, 3> q{{corner & 1 ? col.hi[0] : col.lo[0], corner & 2 ? col.hi[1] : col.lo[1],
                                         corner & 4 ? col.hi[2] : col.lo[2]}};
                if (col.lo[0] > col.hi[0])
                    q = {{0, 0, 0}};
                std::array<double, 3> a = mat4_apply(pose.world, q);
                for (size_t k = 0; k < 3; ++k) {
                    double b = r.numbers[1 + k * 4 + 0] * q[0] + r.numbers[1 + k * 4 + 1] * q[1] +
                               r.numbers[1 + k * 4 + 2] * q[2] + r.numbers[1 + k * 4 + 3];
                    err = std::max(err, std::fabs(a[k] - b));
                    mag = std::max(mag, std::fabs(b));
                }
            }
            what << " matrix";
        } else {
            auto m = col.meshes.find(r.name);
            if (m == col.meshes.end()) {
                ++tot.unmatched;
                continue;
            }
            // The morph track's object, where it has the node's vertex count (placement.hpp).
            if (pose.morph) {
                auto target = col.meshes.find(*pose.morph);
                if (target != col.meshes.end() && target->second->vertex_count() == m->second->vertex_count()) {
                    tot.morphed += target != m;
                    m = target;
                }
            }
            Mat4 v = mesh_vertex_transform(pose.world, kf.nodes[i].pivot, m->second->matrix);
            tot.mirror_drawn += v[0] * (v[5] * v[10] - v[6] * v[9]) - v[1] * (v[4] * v[10] - v[6] * v[8]) +
                                    v[2] * (v[4] * v[9] - v[5] * v[8]) < 0;
            double lo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, hi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX};
            for (size_t k = 0; k + 2 < m->second->points.size(); k += 3) {
                std::array<double, 3> a = mat4_apply(v, {{m->second->points[k], m->second->points[k + 1], m->second->points[k + 2]}});
                for (size_t c = 0; c < 3; ++c) {
                    lo[c] = std::min(lo[c], a[c]);
                    hi[c] = std::max(hi[c], a[c]);
                }
            }
            for (size_t c = 0; c < 3; ++c) {
                err = std::max({err, std::fabs(lo[c] - r.numbers[1 + c]), std::fabs(hi[c] - r.numbers[4 + c])});
                mag = std::max({mag, std::fabs(r.numbers[1 + c]), std::fabs(r.numbers[4 + c])});
            }
            what << " drawn bounds";
            ++tot.draws;
            Mat4 mm = mesh_matrix4(m->second->matrix);
            if (mm[0] * (mm[5] * mm[10] - mm[6] * mm[9]) - mm[1] * (mm[4] * mm[10] - mm[6] * mm[8]) +
                    mm[2] * (mm[4] * mm[9] - mm[5] * mm[8]) < 0)
                ++tot.mirrored;
        }
        double tol = 1e-5 * mag;
        tot.worst = std::max(tot.worst, err / tol);
        t3::check_near(err, 0, tol, what.str());
        ++tot.compared;
        ++file_compared;
    }
    // 3ds Max stores vertices at its current frame, which it writes in ticks:
    // there the placed vertices are the stored ones.  (In these files the
    // ticks also lie past every key, where the tracks hold their last key, so
    // the raw value would agree too: the rule itself is unit-tested.)
    if (kf.current_frame_in_ticks()) {
        t3::check_near(stored_mismatch(col, tree, kf.current_frame()), 0, 1e-5 * size,
                       label + ": placed = stored vertices at the current frame " + std::to_string(kf.current_frame()));
        ++tot.tick_files;
    }
    tot.track_files += file_tracks > 0;
    std::printf("  %s: %zu nodes, %d comparisons, %d left out, %d camera/light track values%s\n", label.c_str(),
                tree.size(), file_compared, file_skipped, file_tracks, tree.warnings().empty() ? "" : ", tree warnings");
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: test_keyframer_peer PROBE DATA_DIR\n");
        return 2;
    }
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(argv[2])) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
        std::string rel = std::filesystem::relative(entry.path(), argv[2]).generic_string();
        if (entry.is_regular_file() && ext == ".3ds" && rel.rfind("invalid/", 0) != 0)
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    Totals tot;
    for (const auto &f : files)
        check_file(argv[1], f, tot);
    std::printf("keyframer vs lib3ds 1.3: %d files, %d nodes, %d comparisons (%d of drawn bounds, %d of them of a mesh "
                "whose matrix mirrors, %d of a mirrored drawing) "
                "agree within "
                "1e-5 of the scene's size (worst %.3g of it); left out where lib3ds differs by design: %d before a "
                "first key, %d next to an end key with TCB, %d near a rotation delta of 180 degrees or more; "
                "%d unmatched\n",
                tot.files, tot.nodes, tot.compared, tot.draws, tot.mirrored, tot.mirror_drawn, tot.worst * 1e-5,
                tot.skipped[1], tot.skipped[2],
                tot.skipped[3], tot.unmatched);
    std::printf("camera and light tracks (FOV, roll, colour, hotspot, falloff): %d values on %d files agree with lib3ds "
                "within 1e-5 of their size\n",
                tot.track_values, tot.track_files);
    std::printf("hide tracks: %d hidden nodes agree with lib3ds (%d left out: several keys, which lib3ds 1.3 never "
                "hides by, or before the one key); morph: %d drawn bounds of a morph target\n",
                tot.hidden, tot.hide_left_out, tot.morphed);
    std::printf("current frame in ticks: %d files, placed = stored vertices at the decoded frame\n", tot.tick_files);
    t3::check(tot.track_values >= 40 && tot.track_files >= 8, "camera and light tracks compared on at least 8 files");
    t3::check(tot.hidden >= 4 && tot.morphed >= 2 && tot.mirror_drawn >= 4,
              "hidden nodes, morph targets and mirrored drawings compared (data/keyframed/)");
    t3::check(tot.tick_files >= 5, "files with the current frame in ticks");
    t3::check(tot.files >= 20, "at least 20 files with a keyframer");
    t3::check_eq(tot.unmatched, 0, "every lib3ds node matched");
    return tk_finish("test_keyframer_peer");
}
