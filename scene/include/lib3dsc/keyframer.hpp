// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc keyframer model (C++17, scene layer): the keyframer section's
// nodes and tracks as plain data, their evaluation at any time, and the node
// tree with its world matrices.  Pure math on caller-filled data: nothing
// here reads bytes.  The scene builder fills a Keyframer from the core's
// events (one Key per lib3dsc_key, Track::flags from the track header).
//
//     lib3dsc::Keyframer kf = ...;                  // nodes, tracks, segment
//     lib3dsc::KeyframerTree tree(kf);              // curves, parents, warnings
//     std::vector<lib3dsc::NodePose> poses = tree.evaluate(12.5);
//     lib3dsc::Mat4 v = lib3dsc::mesh_vertex_transform(poses[i].world,
//                                                      kf.nodes[i].pivot, mesh.matrix);
//
// Conventions, and where they come from (keyframer-notes.md: lib3ds 1.3):
// - Frames are floats; keys sit on integer frames.
// - Splines: Kochanek-Bartels (tension, continuity, bias) with 3D Studio's
//   correction for uneven key spacing.  An end key's missing neighbour
//   difference is taken equal to the one it has, then its TCB applies; with
//   default TCB that is the chord to the neighbour, so two default keys
//   interpolate linearly.  (lib3ds 2.0 does the same; lib3ds 1.3 ignores the
//   TCB of end keys and always uses the chord.)
// - Rotation keys are angle-axis deltas relative to the previous key.  The
//   absolute rotation is q_k = q(axis_k, -angle_k) * q_(k-1): the angle is
//   negated, as lib3ds, assimp and Blender all do.  Interpolation is squad
//   with Kochanek-Bartels quaternion tangents.  Each segment turns by its
//   key's own angle: no shortest-arc flip, and a delta of a whole turn or more
//   (a spinning rotor keyed as 360 degrees) spins that far.  lib3ds's slerp
//   agrees below 180 degrees; past that its tangents take the short arc and at
//   360 it leaves the rotation axis.
// - Ease (3D Studio's): the segment from key k to k+1 accelerates over
//   key k's ease_from and decelerates over key k+1's ease_to (fractions of the
//   segment, scaled down when they sum above 1), constant speed between.
//   EvalOptions::ease = false ignores ease, as lib3ds does.
// - Outside the key range a track holds its first (before) or last (after)
//   key.  A looping track ((flags & 3) == 3) wraps time over its key range and
//   takes its end tangents across the wrap (the last key repeats the first,
//   as 3D Studio writes loops); a repeating one ((flags & 3) == 2) wraps time
//   but keeps the end-key rule; (flags & 3) == 1, undefined in 3dsinfo.txt,
//   is single.  (lib3ds 1.3 reads bit 0 as "wrap" and bit 1 as "cyclic
//   tangents", and returns the last key before the first.)  Wrapping maps t
//   to first + (t - first) mod (last - first), in both directions.
// - Hide track: the node is visible before the first key; each key toggles.
//   Morph track: the name of the last key at or before t (the first key's
//   before it).
// - Empty tracks give the node's default: position 0, rotation identity,
//   scale 1, shown; FOV, roll, colour, hotspot, falloff and morph are then
//   absent (std::nullopt) and the camera's or light's own values apply.
#ifndef LIB3DSC_KEYFRAMER_HPP
#define LIB3DSC_KEYFRAMER_HPP

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib3dsc/chunk.hpp"
#include "lib3dsc/lib3dsc.h"

namespace lib3dsc {

// A 4x4 matrix, row-major: m[row * 4 + col]; points are columns (M * p).
using Mat4 = std::array<double, 16>;
Mat4 mat4_identity();
Mat4 mat4_multiply(const Mat4 &a, const Mat4 &b);      // a * b
Mat4 mat4_inverse(const Mat4 &m);                      // affine (last row 0 0 0 1); singular gives identity
std::array<double, 3> mat4_apply(const Mat4 &m, const std::array<double, 3> &p);  // M * (p, 1)

// A unit quaternion w + xi + yj + zk; its matrix is the usual right-handed one.
struct Quat {
    double w = 1, x = 0, y = 0, z = 0;
};
Quat quat_multiply(const Quat &a, const Quat &b);      // a * b (b applied first)
Mat4 quat_matrix(const Quat &q);

// Absolute rotations (one per key, in key order) as ROT_TRACK_TAG key values:
// (angle in radians, axis x, y, z), each the delta from the previous key's
// rotation, q_k = q(axis_k, -angle_k) * q_(k-1) as TrackCurve reads them (the
// first from the identity).  Each delta is taken the short way (angle 0..pi)
// and from the previous rotation as rebuilt from the float key values, so
// float rounding does not accumulate along a track.  A zero delta is
// (0, 0, 0, 1); a rotation that is not unit is normalised first.  The one
// conversion for every writer of rotation keys (the glTF import, Python's
// lib3dsc.rotation_keys and through it Blender's export).
std::vector<std::array<double, 4>> rotation_keys(const std::vector<Quat> &rotations);
// The same, with rebuilt set to the rotation the stored (float) keys give at
// each key, as the reader evaluates them: what a writer places children by.
std::vector<std::array<double, 4>> rotation_keys(const std::vector<Quat> &rotations, std::vector<Quat> &rebuilt);

// One track chunk (0xB020 POS_TRACK_TAG .. 0xB029 HIDE_TRACK_TAG).
struct Track {
    uint16_t chunk_id = 0;       // LIB3DSC_CHUNK_POS_TRACK_TAG ...
    uint16_t flags = 0;          // the track header's flags (lib3dsc_value::track.flags)
    std::array<uint32_t, 2> header_words{{0, 0}};  // the header's two words after the flags, as stored
    std::vector<Key> keys;       // in file order; evaluation sorts by frame, a later key
                                 // of the same frame replacing the earlier (as lib3ds)
    bool loops() const { return (flags & 3u) == 3u; }
    bool repeats() const { return (flags & 3u) == 2u; }
};

// One node chunk (0xB001 AMBIENT_NODE_TAG .. 0xB007 SPOTLIGHT_NODE_TAG).
struct KeyframerNode {
    uint16_t chunk_id = 0;       // LIB3DSC_CHUNK_OBJECT_NODE_TAG, ...
    int32_t id = -1;             // NODE_ID (0xB030), -1 if absent
    uint16_t parent = 0xFFFF;    // NODE_HDR parent id, 0xFFFF for none
    std::string name;            // NODE_HDR name: the mesh, camera or light it animates
    std::string instance;        // INSTANCE_NAME (0xB011), or empty
    uint16_t flags1 = 0, flags2 = 0;
    std::array<float, 3> pivot{{0, 0, 0}};          // PIVOT (0xB013)
    bool has_bbox = false;
    std::array<float, 6> bbox{{0, 0, 0, 0, 0, 0}};  // BOUNDBOX (0xB014): min xyz, max xyz
    float morph_smooth = 0;      // MORPH_SMOOTH (0xB015), degrees; written when stored or non-zero
    std::vector<Track> tracks;   // in file order; at most one of each kind is used (the last)
    ChunkForm stored;            // the node chunk's sub-chunks as stored (chunk.hpp)

    bool is_dummy() const { return name == "$$$DUMMY"; }
    // An object node (0xB002) other than $$$DUMMY draws the mesh it names.
    bool draws_mesh() const;
    const Track *track(uint16_t chunk_id) const;   // the last of that kind, or nullptr
};

// The keyframer section.
struct Keyframer {
    bool has_segment = false;              // KFSEG (0xB008)
    uint32_t segment_start = 0, segment_end = 0;
    bool has_current_frame = false;        // KFCURTIME (0xB009)
    uint32_t current_frame_raw = 0;        // as stored
    std::vector<KeyframerNode> nodes;      // in file order
    bool has_header = false;               // KFHDR (0xB00A): revision, file name, animation length
    uint16_t header_revision = 0;
    std::string header_name;
    uint32_t header_length = 0;
    ChunkForm stored;                      // KFDATA's sub-chunks as stored (chunk.hpp)

    // 3ds Max writes KFCURTIME in ticks (160 per frame): a multiple of 160
    // past the segment's end is read as ticks.
    bool current_frame_in_ticks() const;
    double current_frame() const;          // in frames (raw / 160 when in ticks)
};

struct EvalOptions {
    bool ease = true;                      // false: ignore ease_to / ease_from (as lib3ds)
};

// One track, sorted and with its tangents computed once, ready to evaluate.
class TrackCurve {
public:
    TrackCurve() = default;
    explicit TrackCurve(const Track &track);

    bool empty() const { return frames_.empty(); }
    size_t size() const { return frames_.size(); }
    double first_frame() const;            // 0 if empty
    double last_frame() const;
    bool wraps() const { return wraps_; }  // loops or repeats

    // Position, scale, colour (xyz / rgb) or FOV, roll, hotspot, falloff
    // (value[0]); empty: zeros.
    std::array<double, 4> value(double t, const EvalOptions &opt = {}) const;
    // Rotation tracks: the absolute rotation; empty: identity.
    Quat rotation(double t, const EvalOptions &opt = {}) const;
    // Absolute rotation at key i (accumulated deltas).
    Quat key_rotation(size_t i) const { return rot_[i]; }
    // Hide tracks: hidden at t; empty: false.
    bool hidden(double t) const;
    // Hide tracks: the spans [from, to) within [t0, t1] where the node is hidden
    // (a wrapping track: over at most a million key ranges from t0).
    std::vector<std::array<double, 2>> hidden_spans(double t0, double t1) const;
    // Morph tracks: the object named at t; empty: "".
    const std::string &morph(double t) const;

private:
    // Key index i and local parameter u in [0, 1) for time t (after wrapping);
    // u < 0 means "hold key i".
    void locate(double t, size_t &i, double &u) const;
    double wrap(double t) const;

    uint16_t kind_ = 0;
    bool wraps_ = false;
    std::vector<double> frames_;
    std::vector<Key> keys_;
    std::vector<std::array<double, 4>> in_, out_;   // Hermite tangents per key (vector tracks)
    std::vector<Quat> rot_, rot_in_, rot_out_;      // absolute rotations and squad controls
    std::vector<std::array<double, 4>> rot_step_;   // key i-1 -> i as a log in key i-1's frame, whole turns kept
};

// A node evaluated at a time.
struct NodePose {
    std::array<double, 3> position{{0, 0, 0}};
    Quat rotation;
    std::array<double, 3> scale{{1, 1, 1}};
    bool hidden = false;
    std::optional<double> fov, roll, hotspot, falloff;   // degrees
    std::optional<std::array<double, 3>> color;
    std::optional<std::string> morph;
    // parent chain * T(position) * R(rotation) * S(scale); cameras, lights and
    // targets (every node but 0xB002) take the translation only, as lib3ds.
    Mat4 world = mat4_identity();
};

// The node tree and its curves, built once from a Keyframer.
class KeyframerTree {
public:
    explicit KeyframerTree(const Keyframer &kf);

    size_t size() const { return parent_.size(); }
    // The node's id: NODE_ID, or its sequence number among the nodes (as lib3ds).
    uint32_t node_id(size_t i) const { return ids_[i]; }
    int parent(size_t i) const { return parent_[i]; }          // node index, -1 for the root
    const std::vector<size_t> &children(size_t i) const { return children_[i]; }
    const std::vector<size_t> &roots() const { return roots_; }
    // Unknown parents, cycles and duplicate ids, formatted; the node went to the root.
    const std::vector<std::string> &warnings() const { return warnings_; }
    const TrackCurve *curve(size_t node, uint16_t track_chunk_id) const;  // nullptr if absent

    NodePose evaluate_local(size_t node, double t, const EvalOptions &opt = {}) const;
    // Every node, in the Keyframer's order, world matrices included.
    std::vector<NodePose> evaluate(double t, const EvalOptions &opt = {}) const;

private:
    std::vector<uint16_t> kind_;
    std::vector<uint32_t> ids_;
    std::vector<int> parent_;
    std::vector<std::vector<size_t>> children_;
    std::vector<size_t> roots_, order_;            // order_: parents before children
    std::vector<std::vector<std::pair<uint16_t, TrackCurve>>> curves_;
    std::vector<std::string> warnings_;
};

// Where a node draws the mesh it names: world * T(-pivot) * inverse(M), M the
// mesh matrix (scene.hpp Mesh::matrix: X, Y, Z axes, origin).  When det(M) < 0
// lib3ds mirrors the stored vertices at load (v' = M * S(-1,1,1) * M^-1 * v);
// this transform includes that mirror, which makes it world * T(-pivot) *
// S(-1,1,1) * M^-1: apply it to the vertices as stored.  Its determinant has
// the sign of det(world) whatever det(M) (det(S(-1,1,1) * M^-1) = -1 / det(M)):
// reverse the winding exactly where the transform's own determinant is
// negative (DrawnInstance::mirrors in placement.hpp).
Mat4 mesh_vertex_transform(const Mat4 &world, const std::array<float, 3> &pivot,
                           const std::array<float, 12> &mesh_matrix);
// The mesh matrix as a Mat4 (its columns X, Y, Z, origin).
Mat4 mesh_matrix4(const std::array<float, 12> &mesh_matrix);

}  // namespace lib3dsc

#endif
