// SPDX-License-Identifier: BSD-3-Clause
// export_scene: the node tree and the instances' nodes around the meshes,
// materials, cameras and lights, then the document as JSON.
#include <filesystem>
#include <set>

#include "animation.hpp"
#include "document.hpp"
#include "geometry.hpp"
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/text.hpp"
#include "materials.hpp"
#include "pose.hpp"
#include "views.hpp"
#include "node_names.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

void set_trs(json::Value &node, const Trs &trs)
{
    const auto &t = trs.translation;
    const auto &s = trs.scale;
    const Quat &q = trs.rotation;
    if (t[0] != 0 || t[1] != 0 || t[2] != 0)
        node["translation"] = json::Value::numbers({t[0], t[1], t[2]});
    if (q.w != 1 || q.x != 0 || q.y != 0 || q.z != 0)
        node["rotation"] = json::Value::numbers({q.x, q.y, q.z, q.w});
    if (s[0] != 1 || s[1] != 1 || s[2] != 1)
        node["scale"] = json::Value::numbers({s[0], s[1], s[2]});
}

std::string node_name(const KeyframerNode &n)
{
    if (n.chunk_id == LIB3DSC_CHUNK_TARGET_NODE_TAG || n.chunk_id == LIB3DSC_CHUNK_L_TARGET_NODE_TAG)
        return to_utf8(n.name) + ".target";
    if (n.instance.empty())
        return to_utf8(n.name);
    if (n.is_dummy())
        return to_utf8(n.instance);
    return to_utf8(n.name) + "." + to_utf8(n.instance);
}

// Node names unique within the file (assimp refuses a file with two nodes
// of one name): a name taken already gets " #2", " #3", ... and the node keeps
// the name it would have had in extras.name.
class NodeNames {
public:
    // Names node; returns the name written.
    std::string name(json::Value &node, const std::string &wanted)
    {
        std::string name = wanted;
        for (unsigned n = 2; !taken_.insert(name).second; ++n)
            name = wanted + " #" + std::to_string(n);
        node["name"] = name;
        if (name != wanted)
            node["extras"]["name"] = wanted;
        return name;
    }

private:
    std::set<std::string> taken_;
};

void set_children(json::Value &node, const std::vector<size_t> &children)
{
    if (!children.empty())
        node["children"] = json::Value::array_of(children);
}

}  // namespace

Export export_scene(const Scene &scene, const std::string &model_path, const std::string &out_path,
                    const ExportOptions &opt)
{
    Document doc;
    KeyframerTree tree(scene.keyframer);
    Placer placer(scene);
    PlaceOptions po;
    po.frame = opt.frame;
    Placement placed = placer.place(po);
    for (const std::string &w : tree.warnings())
        doc.warn(w);
    Poser poser(scene, tree);

    namespace fs = std::filesystem;
    std::string out_dir = fs::path(out_path).parent_path().string();
    TextureFinder finder = TextureFinder::for_model(model_path, opt.texture_path);
    add_materials(doc, scene, finder, out_dir);
    // A mesh the keyframer draws through a shear is written baked (geometry.hpp).
    std::vector<MeshFrame> frame_of;
    std::vector<bool> bake(scene.meshes.size(), false);
    for (const Mesh &m : scene.meshes)
        frame_of.push_back(mesh_frame(m.matrix));
    for (const DrawnInstance &d : placed.drawn)
        if (d.node >= 0 && frame_of[d.mesh].baked)
            bake[d.mesh] = true;
    MeshTable meshes(doc, scene, bake);

    std::vector<std::vector<size_t>> children(1);   // per glTF node
    auto add_node = [&](json::Value node, size_t parent) {
        size_t i = doc.add_node(std::move(node));
        children.resize(i + 1);
        if (i > 0)
            children[parent].push_back(i);
        return i;
    };
    NodeNames names;
    json::Value root = json::Value::object();
    names.name(root, root_node_name);
    root["rotation"] = json::Value::numbers({yup_rotation[0], yup_rotation[1], yup_rotation[2], yup_rotation[3]});
    add_node(std::move(root), 0);

    // The keyframer tree, parents before children.
    std::vector<Driven> driven;
    const std::vector<KeyframerNode> &kn = scene.keyframer.nodes;
    std::vector<size_t> gltf_of(kn.size());
    std::vector<std::string> name_of(kn.size());   // as written
    std::vector<size_t> order(tree.roots());
    for (size_t k = 0; k < order.size(); ++k)
        for (size_t c : tree.children(order[k]))
            order.push_back(c);
    for (size_t i : order) {
        json::Value node = json::Value::object();
        name_of[i] = names.name(node, node_name(kn[i]));
        size_t parent = tree.parent(i) >= 0 ? gltf_of[size_t(tree.parent(i))] : 0;
        gltf_of[i] = add_node(std::move(node), parent);
        driven.push_back({Driven::Kind::node, i, gltf_of[i]});
    }

    // Each drawing node gets a child "NODE (mesh)" with the fixed transform
    // from stored vertices to its frame, T(-pivot) * A (A: geometry.hpp's
    // MeshFrame, baked into the mesh where it shears), and a visibility node
    // between when it has a hide track.  A morph target the node names at the
    // frame is drawn there, as placement does; the morph itself does not animate.
    for (const DrawnInstance &d : placed.drawn) {
        const Mesh &mesh = scene.meshes[d.mesh];
        const MeshFrame &mf = frame_of[d.mesh];
        int gl_mesh = meshes.index(d.mesh, d.node >= 0 && mf.baked);
        if (gl_mesh < 0)
            continue;
        json::Value node = json::Value::object();
        if (d.node < 0) {
            names.name(node, to_utf8(mesh.name));
            node["mesh"] = gl_mesh;
            add_node(std::move(node), 0);
            continue;
        }
        size_t n = size_t(d.node), parent = gltf_of[n];
        names.name(node, name_of[n] + mesh_node_suffix);
        node["mesh"] = gl_mesh;
        if (tree.curve(n, LIB3DSC_CHUNK_MORPH_TRACK_TAG))
            doc.warn("node '" + name_of[n] + "': its morph track is not animated (the mesh it names at frame " +
                     std::to_string(placed.frame) + " is drawn throughout)");
        if (tree.curve(n, LIB3DSC_CHUNK_HIDE_TRACK_TAG)) {
            json::Value vis = json::Value::object();
            names.name(vis, name_of[n] + visibility_node_suffix);
            parent = add_node(std::move(vis), parent);
            driven.push_back({Driven::Kind::visibility, n, parent});
        }
        Trs trs = mf.trs;
        for (size_t k = 0; k < 3; ++k)
            trs.translation[k] -= double(kn[n].pivot[k]);
        set_trs(node, trs);
        add_node(std::move(node), parent);
    }

    auto add_root_child = [&](json::Value node, const std::string &name) {
        names.name(node, name);
        return add_node(std::move(node), 0);
    };
    add_cameras(doc, scene, poser, placed.frame, driven, add_root_child);
    add_lights(doc, scene, poser, placed.frame, driven, add_root_child);

    std::vector<Trs> pose = poser.at(driven, placed.frame);
    for (size_t i = 0; i < driven.size(); ++i)
        set_trs(doc.nodes.at(driven[i].gltf_node), pose[i]);
    for (size_t i = 0; i < children.size(); ++i)
        set_children(doc.nodes.at(i), children[i]);
    if (opt.animation && placer.is_animated() && scene.keyframer.has_segment)
        add_animation(doc, poser, driven, scene.keyframer.segment_start, scene.keyframer.segment_end);

    // The document, empty arrays left out (glTF forbids them).
    json::Value gl = json::Value::object();
    gl["asset"]["version"] = "2.0";
    gl["asset"]["generator"] = "lib3dsc " + std::to_string(LIB3DSC_VERSION_MAJOR) + "." +
                                std::to_string(LIB3DSC_VERSION_MINOR) + "." + std::to_string(LIB3DSC_VERSION_PATCH) +
                                " 3dsc-gltf";
    gl["asset"]["extras"]["master_scale"] = double(scene.master_scale);
    gl["asset"]["extras"]["frame"] = placed.frame;
    if (!doc.extensions_used.empty())
        gl["extensionsUsed"] = json::Value::array_of(doc.extensions_used);
    if (!doc.lights.empty())
        gl["extensions"]["KHR_lights_punctual"]["lights"] = std::move(doc.lights);
    gl["scene"] = 0;
    json::Value scene_entry = json::Value::object();
    scene_entry["nodes"] = json::Value::array();
    scene_entry["nodes"].push(0);
    gl["scenes"] = json::Value::array();
    gl["scenes"].push(std::move(scene_entry));
    auto put = [&](const char *key, json::Value &v) {
        if (!v.empty())
            gl[key] = std::move(v);
    };
    put("nodes", doc.nodes);
    put("meshes", doc.meshes);
    put("materials", doc.materials);
    put("textures", doc.textures);
    put("images", doc.images);
    put("samplers", doc.samplers);
    put("cameras", doc.cameras);
    put("animations", doc.animations);
    put("accessors", doc.accessors);
    put("bufferViews", doc.buffer_views);
    while (doc.bin.size() % 4)
        doc.bin.push_back(0);
    if (!doc.bin.empty()) {
        json::Value buffer = json::Value::object();
        buffer["byteLength"] = doc.bin.size();
        if (output_kind(out_path) != 2)
            buffer["uri"] = path_uri(fs::path(out_path).stem().string() + ".bin");
        gl["buffers"] = json::Value::array();
        gl["buffers"].push(std::move(buffer));
    }
    Export e;
    e.json = gl.text();
    e.bin = std::move(doc.bin);
    e.warnings = std::move(doc.warnings);
    for (std::string &w : placed.warnings)
        e.warnings.push_back(std::move(w));
    return e;
}

}  // namespace gltf
}  // namespace lib3dsc
