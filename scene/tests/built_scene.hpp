// SPDX-License-Identifier: BSD-3-Clause
// A scene built from nothing with one of everything write_scene writes: a
// material with a map, a mesh with UVs, smoothing, a matrix and flags, a
// spot, a camera, settings, and a keyframer of two nodes with tracks.
#ifndef LIB3DSC_BUILT_SCENE_HPP
#define LIB3DSC_BUILT_SCENE_HPP

#include "lib3dsc/scene.hpp"

namespace t3 {

inline lib3dsc::Scene built_scene()
{
    lib3dsc::Scene s;
    s.root = lib3dsc::RootKind::model;
    s.version = 3;
    s.mesh_version = 3;
    s.master_scale = 0.5f;
    s.has_ambient = true;
    s.ambient = {{0.1f, 0.1f, 0.1f}};
    s.background.has_solid = true;
    s.background.solid = {{0, 0, 0.2f}};
    s.background.use_solid = true;
    s.atmosphere.has_fog = true;
    s.atmosphere.fog_far_plane = 100;
    s.atmosphere.fog_color = {{0.5f, 0.5f, 0.5f}};
    s.shadows.map_size = 512;
    lib3dsc::Material red;
    red.name = "Red";
    red.defined = true;
    red.diffuse = {{1, 0, 0}};
    red.shininess = 0.3f;
    red.two_sided = true;
    red.shading = 3;
    lib3dsc::MapInfo tex;
    tex.chunk_id = LIB3DSC_CHUNK_MAT_TEXMAP;
    tex.kind = "texture1";
    tex.file_name = "brick.png";
    tex.amount = 0.75f;
    tex.u_scale = 2;
    red.maps.push_back(tex);
    s.materials.push_back(red);
    lib3dsc::Mesh box;
    box.name = "Box";
    box.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    box.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
    box.faces = {lib3dsc::Face{0, 1, 2, 3}, lib3dsc::Face{0, 2, 3, 6}};
    box.smoothing = {1, 2};
    box.has_smoothing = true;
    box.face_material = {0, -1};
    box.has_matrix = true;
    box.matrix = {{1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0}};
    box.object.no_cast = true;
    s.meshes.push_back(box);
    lib3dsc::Light spot;
    spot.name = "Spot";
    spot.position = {{0, 0, 10}};
    spot.spot = true;
    spot.hotspot = 30;
    spot.falloff = 45;
    spot.multiplier = 1.5f;
    spot.shadowed = true;
    spot.excludes = {"Box"};
    s.lights.push_back(spot);
    lib3dsc::Camera cam;
    cam.name = "Cam";
    cam.position = {{10, 10, 10}};
    cam.lens = 50;
    cam.has_ranges = true;
    cam.far_range = 1000;
    s.cameras.push_back(cam);
    s.keyframer.has_header = true;
    s.keyframer.header_revision = 5;
    s.keyframer.header_name = "built";
    s.keyframer.header_length = 100;
    s.keyframer.has_segment = true;
    s.keyframer.segment_end = 100;
    lib3dsc::KeyframerNode n;
    n.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
    n.id = 0;
    n.name = "Box";
    n.pivot = {{0.5f, 0.5f, 0}};
    lib3dsc::Track pos;
    pos.chunk_id = LIB3DSC_CHUNK_POS_TRACK_TAG;
    lib3dsc::Key k0, k1;
    k1.frame = 100;
    k1.value = {{0, 0, 5, 0}};
    k1.spline_flags = LIB3DSC_KEY_EASE_TO;
    k1.ease_to = 0.5f;
    pos.keys = {k0, k1};
    n.tracks.push_back(pos);
    s.keyframer.nodes.push_back(n);
    lib3dsc::KeyframerNode child = n;
    child.id = 1;
    child.parent = 0;
    child.name = "$$$DUMMY";
    child.instance = "helper";
    lib3dsc::Track hide;
    hide.chunk_id = LIB3DSC_CHUNK_HIDE_TRACK_TAG;
    lib3dsc::Key toggle;   // hide keys hold a frame only
    toggle.frame = 50;
    hide.keys = {toggle};
    child.tracks = {hide};
    s.keyframer.nodes.push_back(child);
    return s;
}

}  // namespace t3

#endif
