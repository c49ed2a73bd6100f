// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc posing (C++17, scene layer): where the keyframer puts the cameras
// and lights at a time, and what their tracks say then.  placement.hpp does
// the same for meshes.  One rule for every adapter (the VTK reader and
// importer, glTF export).
//
//     lib3dsc::KeyframerTree tree(scene.keyframer);
//     lib3dsc::CameraLightNodes nodes = lib3dsc::camera_light_nodes(scene);
//     lib3dsc::PosedCamerasAndLights at =
//         lib3dsc::pose_cameras_and_lights(scene, nodes, tree.evaluate(frame));
//
// Which node moves which object.  A camera is moved by the first camera node
// (0xB003) of its name, its target by the first camera target node (0xB004)
// of that name; an omni light by the first omni node (0xB005), a spot by the
// first spotlight node (0xB007) and its target by the first light target
// node (0xB006), in file order and by exact name (lib3ds 1.3 too takes the
// first node of the object's name and node type, lib3ds_file_node_by_name).
// A later node of the same name and kind moves nothing (3D Studio names are
// unique; a damaged file may repeat one).
//
// This header is a public, installed API, versioned with the project: it is
// extended, not broken.
#ifndef LIB3DSC_POSING_HPP
#define LIB3DSC_POSING_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {

// Per Scene::cameras and Scene::lights, the node that moves each (index into
// Keyframer::nodes), or -1 for none.  light_target is -1 for omni lights.
struct CameraLightNodes {
    std::vector<int32_t> camera, camera_target;
    std::vector<int32_t> light, light_target;
};
CameraLightNodes camera_light_nodes(const Scene &scene);

// The scene's cameras and lights at one time, in the scene's order.
struct PosedCamerasAndLights {
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<double> camera_fov;   // degrees: the FOV track's, else camera_fov_of_lens(lens)
    std::vector<bool> camera_hidden;  // by the camera node's hide track (0xB029)
    std::vector<bool> light_hidden;   // by the light node's hide track
};

// Positions and targets are their nodes' world origins (NodePose::world);
// roll, FOV (and the lens, camera_lens_of_fov), colour, hotspot and falloff
// come from the nodes' tracks where they have them; everything else, and
// every object without a node, is as stored.  poses: KeyframerTree::evaluate
// at the time, for scene's keyframer.
PosedCamerasAndLights pose_cameras_and_lights(const Scene &scene, const CameraLightNodes &nodes,
                                              const std::vector<NodePose> &poses);

// One camera or light at a time, as pose_cameras_and_lights poses it, in
// double precision (the nodes' world origins unrounded: what glTF export
// writes; pose_cameras_and_lights stores these as the scene's floats).
struct PosedCamera {
    std::array<double, 3> position{{0, 0, 0}}, target{{0, 0, 0}};
    double roll = 0;      // degrees
    double lens = 0;      // mm: camera_lens_of_fov(fov) where the FOV track gives fov
    // Horizontal, degrees: the FOV track's, else camera_fov_of_lens(lens), so
    // NaN for a lens of 0 or less without a track: no angle (the VTK importer
    // keeps vtkCamera's, glTF export writes 45 degrees).
    double fov = 0;
    bool hidden = false;
};
struct PosedLight {
    std::array<double, 3> position{{0, 0, 0}}, target{{0, 0, 0}};
    std::array<double, 3> color{{0, 0, 0}};
    double hotspot = 0, falloff = 0;  // degrees
    bool hidden = false;
};
// Scene::cameras[camera] and Scene::lights[light] at the time of poses.
PosedCamera pose_camera(const Scene &scene, const CameraLightNodes &nodes, const std::vector<NodePose> &poses,
                        size_t camera);
PosedLight pose_light(const Scene &scene, const CameraLightNodes &nodes, const std::vector<NodePose> &poses,
                      size_t light);

// The up vector of a view along direction (a camera's or spot's target minus
// its position), before roll: 3D Studio's +Z, or +Y where the view is within
// 0.999999 of vertical (|z| > 0.999999 |direction|) and Z cannot be up.  A
// zero or non-finite direction gives +Z; a caller with a default direction
// for such a view (VTK's -Z, glTF's +Y) asks with that one.
std::array<double, 3> view_up(const std::array<double, 3> &direction);

// The frame of a camera (or spotlight) at position looking at target: columns
// right, up, backwards (the view direction negated), position, row-major as
// Mat4.  Up is view_up's; roll (degrees) turns
// the up vector towards the camera's left, as lib3ds 1.3's
// lib3ds_matrix_camera (the VTK importer's camera does the same).  A target
// at the position looks down -Z.
Mat4 camera_frame(const Vec3 &position, const Vec3 &target, double roll_degrees);

}  // namespace lib3dsc

#endif  // LIB3DSC_POSING_HPP
