// SPDX-License-Identifier: BSD-3-Clause
// glTF import: the default scene's node tree as keyframer nodes (rest keys
// at frame 0), our own exporter's helper nodes folded, and the meshes the
// nodes draw stored once each (instances share them).
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <set>

#include "import_internal.hpp"
#include "import_views.hpp"
#include "node_names.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

using V3 = std::array<double, 3>;

Quat quat_of(const double xyzw[4]) { return Quat{xyzw[3], xyzw[0], xyzw[1], xyzw[2]}; }

Mat4 trs_matrix(const V3 &t, const Quat &q, const V3 &s)
{
    Mat4 m = quat_matrix(q);
    for (size_t r = 0; r < 3; ++r) {
        for (size_t c = 0; c < 3; ++c)
            m[r * 4 + c] *= s[c];
        m[r * 4 + 3] = t[r];
    }
    return m;
}

Mat4 local_matrix(const tinygltf::Node &n)
{
    if (n.matrix.size() == 16) {
        Mat4 m;
        for (size_t r = 0; r < 4; ++r)
            for (size_t c = 0; c < 4; ++c)
                m[r * 4 + c] = n.matrix[c * 4 + r];   // glTF is column-major
        return m;
    }
    V3 t{{0, 0, 0}}, s{{1, 1, 1}};
    Quat q;
    if (n.translation.size() == 3)
        t = {{n.translation[0], n.translation[1], n.translation[2]}};
    if (n.scale.size() == 3)
        s = {{n.scale[0], n.scale[1], n.scale[2]}};
    if (n.rotation.size() == 4) {
        double l = std::sqrt(n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                             n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3]);
        if (l > 0)
            q = Quat{n.rotation[3] / l, n.rotation[0] / l, n.rotation[1] / l, n.rotation[2] / l};
    }
    return trs_matrix(t, q, s);
}

double det3(const Mat4 &m)
{
    return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
           m[2] * (m[4] * m[9] - m[5] * m[8]);
}

struct Trs {
    V3 t{{0, 0, 0}}, s{{1, 1, 1}};
    Quat q;
    bool shear = false;
};

// T R S of an affine matrix; a mirror goes into the X scale.  Shear has no
// TRS form: it is dropped (Trs::shear).
Trs decompose(const Mat4 &m)
{
    Trs out;
    Mat4 r = mat4_identity();
    for (size_t c = 0; c < 3; ++c) {
        double l = std::sqrt(m[c] * m[c] + m[4 + c] * m[4 + c] + m[8 + c] * m[8 + c]);
        out.s[c] = l;
        for (size_t k = 0; k < 3; ++k)
            r[k * 4 + c] = l > 0 ? m[k * 4 + c] / l : (k == c ? 1.0 : 0.0);
        out.t[c] = m[c * 4 + 3];
    }
    if (det3(m) < 0) {
        out.s[0] = -out.s[0];
        for (size_t k = 0; k < 3; ++k)
            r[k * 4] = -r[k * 4];
    }
    for (size_t a = 0; a < 3; ++a)
        for (size_t b = a + 1; b < 3; ++b) {
            double d = r[a] * r[b] + r[4 + a] * r[4 + b] + r[8 + a] * r[8 + b];
            if (std::fabs(d) > 1e-6 && out.s[a] != 0 && out.s[b] != 0)
                out.shear = true;
        }
    out.q = matrix_rotation(r);
    return out;
}

bool near(double a, double b) { return std::fabs(a - b) <= 1e-6; }

bool has_light(const tinygltf::Node &n) { return n.extensions.count("KHR_lights_punctual") > 0; }

bool is_identity_node(const tinygltf::Node &n)
{
    Mat4 m = local_matrix(n), i = mat4_identity();
    for (size_t k = 0; k < 16; ++k)
        if (!near(m[k], i[k]))
            return false;
    return true;
}

// Our exporter's root: its name and the -90 degree turn about X, nothing else.
bool is_exporter_root(const tinygltf::Node &n)
{
    if (n.name != root_node_name || n.mesh >= 0 || n.camera >= 0 || !n.matrix.empty())
        return false;
    if (n.translation.size() == 3 && (n.translation[0] != 0 || n.translation[1] != 0 || n.translation[2] != 0))
        return false;
    if (n.scale.size() == 3 && (n.scale[0] != 1 || n.scale[1] != 1 || n.scale[2] != 1))
        return false;
    if (n.rotation.size() != 4)
        return false;
    for (size_t k = 0; k < 4; ++k)
        if (!near(n.rotation[k], yup_rotation[k]))
            return false;
    return true;
}

bool ends_with(const std::string &s, const std::string &tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::array<float, 12> mesh_matrix_of(const Mat4 &w)
{
    std::array<float, 12> m{};
    for (size_t c = 0; c < 4; ++c)
        for (size_t r = 0; r < 3; ++r)
            m[c * 3 + r] = float(w[r * 4 + c]);
    return m;
}

enum class Kind { skip, node, mesh_child, visibility, unnoded, folded_root };

// The name our exporter meant: it makes node names unique with " #2", ...
// and keeps the name it would have written in extras.name.
std::string meant_name(const tinygltf::Node &n)
{
    if (n.extras.IsObject() && n.extras.Has("name") && n.extras.Get("name").IsString())
        return n.extras.Get("name").Get<std::string>();
    return n.name;
}

}  // namespace

void import_tree(ImportState &st, std::vector<ImportedNode> &made)
{
    const tinygltf::Model &model = st.model;
    const size_t count = model.nodes.size();
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        size_t s = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
        roots = model.scenes[s].nodes;
    } else {   // no scene: every node no other node holds
        std::vector<bool> held(count, false);
        for (const tinygltf::Node &n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < count)
                    held[size_t(c)] = true;
        for (size_t i = 0; i < count; ++i)
            if (!held[i])
                roots.push_back(int(i));
    }

    // Preorder walk: each node once (a node reached twice, or out of range, is dropped with a warning).
    std::vector<int> parent(count, -1), order;
    std::vector<bool> seen(count, false);
    std::vector<Kind> kind(count, Kind::node);
    std::vector<std::string> name(count);   // the node's name (under our exporter's root: the one it meant)
    std::vector<Mat4> world(count, mat4_identity());   // 3DS world (Z up) of the glTF node
    const Mat4 zup = quat_matrix(quat_of(zup_rotation));
    // Our exporter writes the keyframer's camera, light, target and ambient
    // nodes into the tree beside the camera and light nodes it puts under the
    // root: those are import_views's to make, so they are skipped here.
    std::set<std::string> view_names = {"$AMBIENT$"};
    for (const tinygltf::Node &g : model.nodes)
        if (g.camera >= 0 || has_light(g)) {
            std::string v = view_name(g, "");
            view_names.insert(v);
            view_names.insert(v + ".target");
        }
    std::function<void(int, int)> walk = [&](int n, int up) {
        if (n < 0 || size_t(n) >= count || seen[size_t(n)]) {
            st.result.warnings.push_back("node " + std::to_string(n) + ": out of range or reached twice; dropped");
            return;
        }
        const size_t i = size_t(n);
        seen[i] = true;
        parent[i] = up;
        order.push_back(n);
        const tinygltf::Node &g = model.nodes[i];
        const bool folded = up >= 0 && (kind[size_t(up)] == Kind::folded_root || kind[size_t(up)] == Kind::node ||
                                        kind[size_t(up)] == Kind::visibility) &&
                            [&] {
                                for (int a = up; a >= 0; a = parent[size_t(a)])
                                    if (kind[size_t(a)] == Kind::folded_root)
                                        return true;
                                return false;
                            }();
        name[i] = folded ? meant_name(g) : g.name;
        if (up < 0 && is_exporter_root(g))
            kind[i] = Kind::folded_root;
        else if (g.mesh < 0 && g.children.empty() && (g.camera >= 0 || has_light(g)))
            kind[i] = Kind::skip;   // import_views makes it
        else if (folded && g.mesh < 0 && g.children.empty() && view_names.count(name[i]))
            kind[i] = Kind::skip;
        else if (folded && g.mesh >= 0 && g.children.empty() && g.camera < 0 && !has_light(g)) {
            const Kind pk = kind[size_t(up)];
            const tinygltf::Node &pg = model.nodes[size_t(up)];
            if (pk == Kind::folded_root)
                kind[i] = is_identity_node(g) ? Kind::unnoded : Kind::node;
            else if (pk == Kind::visibility || (pk == Kind::node && pg.mesh < 0))
                kind[i] = Kind::mesh_child;
        } else if (folded && g.mesh < 0 && g.camera < 0 && ends_with(name[i], visibility_node_suffix) &&
                   g.children.size() == 1 && g.children[0] >= 0 && size_t(g.children[0]) < count &&
                   model.nodes[size_t(g.children[0])].mesh >= 0 && model.nodes[size_t(g.children[0])].children.empty())
            kind[i] = Kind::visibility;
        const Mat4 local = kind[i] == Kind::visibility ? mat4_identity() : local_matrix(g);   // hide is a track
        world[i] = mat4_multiply(up >= 0 ? world[size_t(up)] : zup, local);
        for (int c : g.children)
            walk(c, n);
    };
    for (int r : roots)
        walk(r, -1);
    for (size_t i = 0; i < count; ++i)
        if (!seen[i] && model.nodes[i].mesh >= 0 && !model.scenes.empty())
            st.warn_once("other-scenes", "nodes outside the default scene are not imported");

    // Keyframer nodes, parents before children.
    Keyframer &kf = st.scene.keyframer;
    std::vector<int> kf_of(count, -1), holder(count, -1);   // holder: the glTF node holding the kf node's mesh
    for (int n : order) {
        const size_t i = size_t(n);
        if (kind[i] == Kind::mesh_child) {
            int up = parent[i];
            if (kind[size_t(up)] == Kind::visibility)
                up = parent[size_t(up)];
            if (kf_of[size_t(up)] >= 0 && holder[size_t(up)] < 0) {
                holder[size_t(up)] = n;
                if (kind[size_t(parent[i])] == Kind::visibility)
                    made[size_t(kf_of[size_t(up)])].visibility_node = parent[i];
                continue;
            }
            kind[i] = Kind::node;   // a second mesh child: a node of its own
        }
        if (kind[i] != Kind::node)
            continue;
        const tinygltf::Node &g = model.nodes[i];
        int up = parent[i];
        while (up >= 0 && kf_of[size_t(up)] < 0)
            up = parent[size_t(up)];
        const Mat4 local = up >= 0 ? mat4_multiply(mat4_inverse(world[size_t(up)]), world[i]) : world[i];
        Trs trs = decompose(up >= 0 && parent[i] == up ? local_matrix(g) : local);
        if (trs.shear)
            st.result.warnings.push_back("node " + std::to_string(n) + " '" + g.name +
                                         "': its matrix has shear, which 3DS's tracks cannot hold; dropped");
        if (g.mesh >= 0)
            holder[i] = n;
        KeyframerNode k;
        k.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
        k.id = int32_t(kf.nodes.size());
        k.parent = up >= 0 ? uint16_t(kf_of[size_t(up)]) : uint16_t(0xFFFF);
        k.name = "$$$DUMMY";   // object nodes are named after their mesh below
        auto track = [&](uint16_t id, std::array<double, 4> v) {
            Track t;
            t.chunk_id = id;
            Key key;
            key.value = {{float(v[0]), float(v[1]), float(v[2]), float(v[3])}};
            t.keys.push_back(key);
            k.tracks.push_back(std::move(t));
        };
        track(LIB3DSC_CHUNK_POS_TRACK_TAG, {{trs.t[0], trs.t[1], trs.t[2], 0}});
        track(LIB3DSC_CHUNK_ROT_TRACK_TAG, rotation_keys({trs.q})[0]);
        track(LIB3DSC_CHUNK_SCL_TRACK_TAG, {{trs.s[0], trs.s[1], trs.s[2], 0}});
        ImportedNode im;
        im.role = ImportedNode::Role::dummy;
        im.gltf_node = n;
        im.kf_node = kf.nodes.size();
        im.z_up = parent[i] < 0;
        kf_of[i] = int(kf.nodes.size());
        kf.nodes.push_back(std::move(k));
        made.push_back(im);
    }
    kf.has_segment = true;
    kf.segment_start = kf.segment_end = 0;

    // Meshes: one per glTF mesh (a copy where an instance's frame differs
    // from the first user's by more than a translation, its pivot).
    KeyframerTree tree(kf);
    std::vector<NodePose> poses = tree.evaluate(0);
    struct Stored {
        size_t mesh;        // Scene::meshes index
        size_t first;       // its first kf node
        Mat4 first_world;   // that node's Z-up world of the holder
        std::vector<size_t> users;
    };
    std::map<int, std::vector<Stored>> stored;
    std::map<int, MeshGeometry> geometry;
    std::map<int, size_t> users_of_mesh;
    for (size_t m = 0; m < made.size(); ++m)
        if (holder[size_t(made[m].gltf_node)] >= 0)
            ++users_of_mesh[model.nodes[size_t(holder[size_t(made[m].gltf_node)])].mesh];
    // Each mesh's geometry is kept until its last user is done with it:
    // held for all meshes at once it would outweigh the file.
    std::map<int, size_t> pending = users_of_mesh;
    for (int n : order)
        if (kind[size_t(n)] == Kind::unnoded)
            ++pending[model.nodes[size_t(n)].mesh];
    auto geometry_of = [&](int mesh) -> const MeshGeometry & {
        auto it = geometry.find(mesh);
        if (it == geometry.end())
            it = geometry.emplace(mesh, mesh_geometry(st, mesh)).first;
        return it->second;
    };
    auto done_with = [&](int mesh) {
        auto it = pending.find(mesh);
        if (it != pending.end() && --it->second == 0)
            geometry.erase(mesh);
    };
    for (size_t m = 0; m < made.size(); ++m) {
        const int n = made[m].gltf_node, h = holder[size_t(n)];
        if (h < 0)
            continue;
        const int mesh = model.nodes[size_t(h)].mesh;
        if (mesh < 0 || size_t(mesh) >= model.meshes.size()) {
            st.result.warnings.push_back("node " + std::to_string(h) + ": mesh " + std::to_string(mesh) + " does not exist");
            continue;
        }
        const Mat4 &w = poses[made[m].kf_node].world;
        KeyframerNode &k = kf.nodes[made[m].kf_node];
        Stored *use = nullptr;
        for (Stored &s : stored[mesh]) {
            // pivot: W_j T(-pivot) W_1^-1 Z_1 = Z_j, so T(-pivot) = W_j^-1 Z_j Z_1^-1 W_1
            const Mat4 &w1 = poses[made[s.first].kf_node].world;
            Mat4 d = mat4_multiply(mat4_multiply(mat4_inverse(w), world[size_t(h)]),
                                   mat4_multiply(mat4_inverse(s.first_world), w1));
            bool translation = true;
            for (size_t r = 0; r < 3; ++r)
                for (size_t c = 0; c < 3; ++c)
                    translation = translation && near(d[r * 4 + c], r == c ? 1.0 : 0.0);
            if (!translation)
                continue;
            double scale = 1;
            for (size_t r = 0; r < 3; ++r)
                scale = std::max(scale, std::fabs(w[r * 4 + 3]));
            for (size_t r = 0; r < 3; ++r)
                k.pivot[r] = std::fabs(d[r * 4 + 3]) <= 1e-9 * scale ? 0.0f : float(-d[r * 4 + 3]);
            use = &s;
            break;
        }
        const tinygltf::Mesh &gm = model.meshes[size_t(mesh)];
        const bool folded = h != n;
        if (!use) {
            const MeshGeometry &g = geometry_of(mesh);
            const std::string &nn = name[size_t(n)];
            std::string wanted = folded || users_of_mesh[mesh] > 1 ? (gm.name.empty() ? nn : gm.name)
                                                                    : (nn.empty() ? gm.name : nn);
            if (wanted.empty())
                wanted = "Object";
            const std::array<float, 12> matrix = mesh_matrix_of(w);
            Mat4 draw = mesh_vertex_transform(w, {{0, 0, 0}}, matrix);
            Mat4 to_stored = mat4_multiply(mat4_inverse(draw), world[size_t(h)]);
            bool rewind = (det3(world[size_t(h)]) < 0) != (det3(draw) < 0);
            st.scene.meshes.push_back(scene_mesh(st, g, st.object_name(wanted), to_stored, matrix, rewind));
            st.scene.meshes.back().index = uint32_t(st.scene.meshes.size() - 1);
            stored[mesh].push_back({st.scene.meshes.size() - 1, m, world[size_t(h)], {}});
            use = &stored[mesh].back();
        }
        use->users.push_back(m);
        k.name = st.scene.meshes[use->mesh].name;
        made[m].role = ImportedNode::Role::object;
        done_with(mesh);
    }
    // Instance names: our exporter's "mesh.instance", else the node's own name
    // where several nodes draw one mesh.
    std::map<std::string, ObjectNames> instance_names;
    for (auto &entry : stored)
        for (Stored &s : entry.second)
            for (size_t m : s.users) {
                const std::string &gn = name[size_t(made[m].gltf_node)];
                const std::string &mesh_name = model.meshes[size_t(entry.first)].name;
                KeyframerNode &k = kf.nodes[made[m].kf_node];
                std::string wanted;
                if (holder[size_t(made[m].gltf_node)] != made[m].gltf_node) {
                    if (gn.size() > mesh_name.size() + 1 && gn.compare(0, mesh_name.size() + 1, mesh_name + ".") == 0)
                        wanted = gn.substr(mesh_name.size() + 1);
                    else if (s.users.size() > 1 && gn != mesh_name)
                        wanted = gn;
                } else if (s.users.size() > 1) {
                    wanted = gn;
                }
                if (!wanted.empty()) {
                    k.instance = instance_names[k.name].take(wanted);
                    if (k.instance != wanted)
                        st.result.renames.push_back({wanted, k.instance});
                }
            }
    for (ImportedNode &im : made) {
        KeyframerNode &k = kf.nodes[im.kf_node];
        const std::string &given = name[size_t(im.gltf_node)];
        if (k.is_dummy() && !given.empty() && given != "$$$DUMMY") {
            k.instance = instance_names["$$$DUMMY"].take(given);
            if (k.instance != given)
                st.result.renames.push_back({given, k.instance});
        }
    }
    // Meshes no node draws (our exporter's children of its root).
    for (int n : order) {
        if (kind[size_t(n)] != Kind::unnoded)
            continue;
        const int mesh = model.nodes[size_t(n)].mesh;
        if (size_t(mesh) >= model.meshes.size())
            continue;
        const std::string &gname = model.meshes[size_t(mesh)].name;
        st.scene.meshes.push_back(scene_mesh(st, geometry_of(mesh), st.object_name(gname.empty() ? "Object" : gname),
                                             world[size_t(n)], mesh_matrix_of(mat4_identity()), false));
        st.scene.meshes.back().has_matrix = true;
        st.scene.meshes.back().index = uint32_t(st.scene.meshes.size() - 1);
        done_with(mesh);
    }
}

}  // namespace gltf
}  // namespace lib3dsc
