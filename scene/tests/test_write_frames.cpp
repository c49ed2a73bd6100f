// SPDX-License-Identifier: BSD-3-Clause
// write_scene keeps the animation: every data file with a keyframer is read,
// written and read back, and drawn (placement.hpp) at every integer frame of
// its segment (under valgrind 200 of a longer one, spread evenly),
// both ways: the same drawn instances (node, mesh, morph source, hidden,
// mirrored, instance name) and every drawn point within 1e-6 of the drawn
// scene's diagonal.  Then one key edited (a position key in the middle
// of a drawn node's track, moved by a quarter of the diagonal): the edited
// scene written and read back draws as the edited scene does at every frame;
// against the unedited one, that node's drawing moves at the key's frame, and
// at the frames of its track's other keys it does not (a spline passes
// through its keys), nor does any node outside the edited node's subtree at
// any frame.
//
// And a built scene whose animated mesh has more than 65535 vertices: it is
// written as parts, and each part is drawn where the whole mesh was, at every
// frame (each part gets a copy of the mesh's node).
//
//     test_write_frames DATA_DIR
#include <lib3dsc/placement.hpp>
#include <lib3dsc/write.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "built_scene.hpp"
#include "test_support.hpp"

using namespace lib3dsc;

namespace {

// The drawing at one frame: the instances and each one's placed points
// (empty for a hidden one).
struct Drawing {
    Placement at;
    std::vector<std::vector<float>> points;
    double diagonal = 0;
};

Drawing draw(const Scene &s, const Placer &placer, double frame)
{
    Drawing d;
    PlaceOptions opt;
    opt.frame = frame;
    d.at = placer.place(opt);
    d.points.resize(d.at.drawn.size());
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < d.at.drawn.size(); ++i) {
        if (d.at.drawn[i].hidden)
            continue;
        place_points(s.meshes[d.at.drawn[i].mesh], d.at.drawn[i].transform, d.points[i]);
        for (size_t k = 0; k < d.points[i].size(); ++k) {
            lo[k % 3] = std::min(lo[k % 3], d.points[i][k]);
            hi[k % 3] = std::max(hi[k % 3], d.points[i][k]);
        }
    }
    if (lo[0] <= hi[0])
        d.diagonal = std::sqrt(double(hi[0] - lo[0]) * (hi[0] - lo[0]) + double(hi[1] - lo[1]) * (hi[1] - lo[1]) +
                               double(hi[2] - lo[2]) * (hi[2] - lo[2]));
    return d;
}

// The largest distance between instance i's points in a and b (-1: not the
// same instance, or a different point count).
double apart(const Drawing &a, const Drawing &b, size_t i)
{
    const DrawnInstance &x = a.at.drawn[i], &y = b.at.drawn[i];
    if (x.node != y.node || x.mesh != y.mesh || x.node_mesh != y.node_mesh || x.hidden != y.hidden ||
        x.mirrors != y.mirrors || x.instance != y.instance || a.points[i].size() != b.points[i].size())
        return -1;
    double far = 0;
    for (size_t k = 0; k < a.points[i].size(); ++k)
        far = std::max(far, std::fabs(double(a.points[i][k]) - double(b.points[i][k])));
    return far;
}

// a and b draw the same within tol of a's diagonal, on the instances keep()
// selects; the first instance that differs, or "" .
template <class Keep>
std::string differs(const Drawing &a, const Drawing &b, Keep keep)
{
    if (a.at.drawn.size() != b.at.drawn.size())
        return "drawn " + std::to_string(a.at.drawn.size()) + " vs " + std::to_string(b.at.drawn.size());
    const double tol = 1e-6 * a.diagonal;
    for (size_t i = 0; i < a.at.drawn.size(); ++i) {
        if (!keep(a.at.drawn[i]))
            continue;
        const double far = apart(a, b, i);
        if (far < 0 || far > tol)
            return "instance " + std::to_string(i) + " (node " + std::to_string(a.at.drawn[i].node) + ", mesh " +
                   std::to_string(a.at.drawn[i].mesh) + ") " + (far < 0 ? "not the same" : "moved by " +
                   std::to_string(far) + ", tolerance " + std::to_string(tol));
    }
    return "";
}

bool written_and_read(const Scene &in, Scene &out, const std::string &what)
{
    std::vector<uint8_t> bytes;
    WriteResult w = write_buffer(in, bytes);
    if (!t3::check(w.ok, what + ": writes: " + w.message))
        return false;
    ReadResult r = read_buffer(bytes.data(), bytes.size(), out);
    return t3::check(r.ok, what + ": the written file reads: " + r.message);
}

// The frames drawn: the segment's integer frames, every one (frame 0
// without a segment).  Under valgrind (the memcheck step runs this test)
// a segment longer than 200 frames gives 200 spread evenly over it, its
// start and end included: every frame of the longest files, 2151 of them,
// would cost it a minute there; the native run is the oracle.
size_t max_frames()
{
    return t3::under_valgrind() ? 200 : size_t(-1);
}

std::vector<double> frames_of(const Placer &p)
{
    const FrameRange r = p.frames();
    const size_t all = r.end >= r.start ? size_t(r.end - r.start) + 1 : 0;
    const size_t cap = max_frames();
    std::vector<double> f;
    if (all <= cap) {
        for (double t = r.start; t <= r.end; t += 1)
            f.push_back(t);
        return f;
    }
    for (size_t i = 0; i < cap; ++i)
        f.push_back(r.start + std::floor(double(i) * double(all - 1) / double(cap - 1)));
    return f;
}

// Every frame of the segment: b draws as a does.  Returns the frames compared.
size_t same_at_every_frame(const Scene &a, const Scene &b, const std::string &what)
{
    Placer pa(a), pb(b);
    t3::check(pa.frames().start == pb.frames().start && pa.frames().end == pb.frames().end,
              what + ": the same segment");
    size_t n = 0;
    for (double t : frames_of(pa)) {
        const std::string d = differs(draw(a, pa, t), draw(b, pb, t), [](const DrawnInstance &) { return true; });
        if (!t3::check(d.empty(), what + ": frame " + std::to_string(t) + ": " + d))
            break;
        ++n;
    }
    return n;
}

// The node indices below node (itself included), by NODE_HDR parent ids.
std::set<int> subtree(const Keyframer &kf, int node)
{
    std::set<int> in{node};
    for (bool grew = true; grew;) {
        grew = false;
        for (size_t i = 0; i < kf.nodes.size(); ++i) {
            if (in.count(int(i)) || kf.nodes[i].parent == 0xFFFF)
                continue;
            for (int j : in)
                if (kf.nodes[j].id >= 0 && uint16_t(kf.nodes[j].id) == kf.nodes[i].parent) {
                    in.insert(int(i));
                    grew = true;
                    break;
                }
        }
    }
    return in;
}

// Edits the middle key of the position track of the first drawn node that has
// one of 3 keys or more, visible at that frame; false when there is none.
bool edit_one_key(const Scene &read, Scene &edited, int &node, uint32_t &frame, std::vector<uint32_t> &other_frames)
{
    Placer placer(read);
    const Placement at = placer.place();
    for (const DrawnInstance &d : at.drawn) {
        if (d.node < 0 || read.meshes[d.mesh].vertex_count() == 0)
            continue;
        const KeyframerNode &n = read.keyframer.nodes[size_t(d.node)];
        for (size_t t = n.tracks.size(); t-- > 0;) {   // the last track of a kind is the one used
            const Track &tr = n.tracks[t];
            if (tr.chunk_id != LIB3DSC_CHUNK_POS_TRACK_TAG)
                continue;
            std::set<uint32_t> frames;
            for (const Key &k : tr.keys)
                frames.insert(k.frame);
            if (tr.keys.size() < 3 || frames.size() != tr.keys.size())
                break;
            const size_t mid = tr.keys.size() / 2;
            frame = tr.keys[mid].frame;
            const Drawing before = draw(read, placer, frame);
            if (before.at.drawn[size_t(&d - at.drawn.data())].hidden || before.diagonal == 0)
                break;
            edited = read;
            edited.keyframer.nodes[size_t(d.node)].tracks[t].keys[mid].value[0] += float(before.diagonal / 4);
            node = d.node;
            other_frames.clear();
            for (size_t k = 0; k < tr.keys.size(); ++k)
                if (k != mid)
                    other_frames.push_back(tr.keys[k].frame);
            return true;
        }
    }
    return false;
}

// One key edited: written and read back, it draws as edited; against the
// unedited scene, the node moves at the key's frame and only there among its
// keys' frames, and nothing outside its subtree moves at all.
bool edited_key(const Scene &read, const std::string &file, size_t &frames)
{
    Scene edited, back;
    int node = -1;
    uint32_t frame = 0;
    std::vector<uint32_t> other_frames;
    if (!edit_one_key(read, edited, node, frame, other_frames))
        return false;
    const std::string what = file + " with node " + std::to_string(node) + "'s position key at frame " +
                             std::to_string(frame) + " moved";
    if (!written_and_read(edited, back, what))
        return true;
    frames += same_at_every_frame(edited, back, what + ", written");
    Placer pr(read), pe(edited);
    const std::set<int> moved = subtree(edited.keyframer, node);
    auto outside = [&](const DrawnInstance &d) { return d.node < 0 || !moved.count(d.node); };
    auto own = [&](const DrawnInstance &d) { return d.node == node; };
    for (double t : frames_of(pr)) {
        const std::string d = differs(draw(read, pr, t), draw(edited, pe, t), outside);
        if (!t3::check(d.empty(), what + ": outside its subtree, frame " + std::to_string(t) + ": " + d))
            break;
    }
    const Drawing r = draw(read, pr, frame), e = draw(edited, pe, frame);
    t3::check(!differs(r, e, own).empty(), what + ": the node is drawn elsewhere at that frame");
    for (uint32_t f : other_frames) {
        const std::string d = differs(draw(read, pr, f), draw(edited, pe, f), own);
        t3::check(d.empty(), what + ": the node is drawn where it was at its other key's frame " +
                                 std::to_string(f) + ": " + d);
    }
    return true;
}

// The built scene's Box replaced by a 300 x 300 grid (90,000 vertices, in
// 32-bit corners), its node animated as before.
void split_mesh_moves()
{
    Scene s = t3::built_scene();
    Mesh &grid = s.meshes[0];
    const uint32_t n = 300;
    grid.points.clear();
    grid.uvs.clear();
    grid.faces.clear();
    grid.wide_corners.clear();
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x)
            grid.points.insert(grid.points.end(), {float(x), float(y), float((x * y) % 7)});
    for (uint32_t y = 0; y + 1 < n; ++y)
        for (uint32_t x = 0; x + 1 < n; ++x) {
            const uint32_t i = y * n + x;
            grid.wide_corners.insert(grid.wide_corners.end(), {i, i + 1, i + n + 1, i, i + n + 1, i + n});
            grid.faces.push_back(Face{0, 0, 0, 7});
            grid.faces.push_back(Face{0, 0, 0, 7});
        }
    grid.smoothing.assign(grid.faces.size(), 1);
    grid.face_material.assign(grid.faces.size(), 0);
    Scene back;
    if (!written_and_read(s, back, "a 90,000-vertex animated mesh"))
        return;
    size_t parts = 0, part_nodes = 0, vertices = 0;
    for (const Mesh &m : back.meshes)
        if (m.name.rfind("Box.", 0) == 0)
            ++parts, vertices += m.vertex_count();
    for (const KeyframerNode &k : back.keyframer.nodes)
        part_nodes += k.name.rfind("Box.", 0) == 0;
    t3::check(parts >= 2 && part_nodes == parts, "every part of the split mesh has its node: " +
                                                     std::to_string(parts) + " parts, " +
                                                     std::to_string(part_nodes) + " nodes");
    t3::check(vertices >= n * n, "the parts keep every vertex");
    Placer before(s), after(back);
    size_t frames = 0, moved = 0;
    Mat4 first{};
    for (double t : frames_of(before)) {
        const Placement a = before.place([&] { PlaceOptions o; o.frame = t; return o; }());
        const Placement b = after.place([&] { PlaceOptions o; o.frame = t; return o; }());
        const auto whole = std::find_if(a.drawn.begin(), a.drawn.end(), [](const DrawnInstance &d) { return d.mesh == 0; });
        if (!t3::check(whole != a.drawn.end(), "the grid is drawn before writing"))
            return;
        size_t same = 0;
        for (const DrawnInstance &d : b.drawn) {
            if (back.meshes[d.mesh].name.rfind("Box.", 0) != 0)
                continue;
            double err = 0;
            for (size_t k = 0; k < 16; ++k)
                err = std::max(err, std::fabs(d.transform[k] - whole->transform[k]));
            same += err <= 1e-6 * n && d.hidden == whole->hidden;
        }
        t3::check(same == parts, "frame " + std::to_string(t) + ": every part drawn where the grid was (" +
                                     std::to_string(same) + " of " + std::to_string(parts) + ")");
        if (frames++ == 0)
            first = whole->transform;
        else
            moved += whole->transform != first;
    }
    t3::check(moved > 0, "the grid's node moves it");
    std::printf("a 90,000-vertex animated mesh: %zu parts, each drawn where the mesh was at %zu frames\n", parts,
                frames);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: test_write_frames DATA_DIR\n");
        return 2;
    }
    const std::string data = argv[1];
    int files = 0, edited = 0;
    size_t frames = 0;
    for (const t3::Expected &row : t3::read_expected(data)) {
        const std::string file = row.file();
        if (file.rfind("invalid/", 0) == 0)
            continue;
        Scene first, second;
        if (!t3::check(bool(read_path(data + "/" + file, first)), file + ": reads"))
            continue;
        if (first.keyframer.nodes.empty())
            continue;
        ++files;
        if (!written_and_read(first, second, file))
            continue;
        const size_t n = same_at_every_frame(first, second, file);
        t3::check(n >= 1, file + ": drawn at one frame at least");
        frames += n;
        if (edited_key(first, file, frames))
            ++edited;
    }
    std::printf("%d files with a keyframer, %zu frames drawn the same after writing; %d edited\n", files, frames,
                edited);
    t3::check(files >= 20, "the data files with a keyframer");
    t3::check(edited >= 3, "files with a position key edited");
    split_mesh_moves();
    return tk_finish("test_write_frames");
}
