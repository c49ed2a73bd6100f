// SPDX-License-Identifier: BSD-3-Clause
// One glTF animation as keyframer tracks: sparse linear keys where the glTF
// is linear on the frame grid, key pairs for STEP, every frame otherwise;
// then each track checked frame by frame against glTF's own evaluation and
// resampled where it strays (gltf/README.md, "Import: cameras, lights and
// animation").
#include "import_animation.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "import_motion.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

using V4 = std::array<double, 4>;

// Longest animation taken, in frames (every frame may become a key).
constexpr double max_frames = 1e6;
// A time is on the frame grid when t * fps is within this of an integer.
constexpr double grid_slack = 1e-9;

double angle_between(const Quat &a, const Quat &b)
{
    double d = std::fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
    return 2 * std::acos(std::min(1.0, d));
}

struct Run {
    const Motion &motion;
    const SceneBox &box;
    double fps = 30;
    uint32_t end = 0;             // the segment's last frame
    double tol = 0;               // 1e-5 of the diagonal
    std::vector<std::string> &warnings;
};

// A channel's value as the 3DS track holds it: turned Z up for a root
// (translation and rotation; scale is along the node's own axes).
V4 track_value(const ImportedNode &in, Path path, const std::vector<double> &v)
{
    if (path == Path::rotation) {
        Quat q{v[3], v[0], v[1], v[2]};
        if (in.z_up)
            q = quat_multiply(z_up_rotation(), q);
        return {{q.w, q.x, q.y, q.z}};
    }
    V3 p{{v[0], v[1], v[2]}};
    if (path == Path::translation && in.z_up)
        p = z_up(p);
    return {{p[0], p[1], p[2], 0}};
}

uint16_t track_id(Path path)
{
    return path == Path::translation ? LIB3DSC_CHUNK_POS_TRACK_TAG
                                     : path == Path::rotation ? LIB3DSC_CHUNK_ROT_TRACK_TAG : LIB3DSC_CHUNK_SCL_TRACK_TAG;
}

Track build(Path path, const std::vector<uint32_t> &frames, const std::vector<V4> &values)
{
    if (path != Path::rotation)
        return linear_track(track_id(path), frames, values);
    std::vector<Quat> q;
    for (const V4 &v : values)
        q.push_back(Quat{v[0], v[1], v[2], v[3]});
    return linear_track(LIB3DSC_CHUNK_ROT_TRACK_TAG, frames, rotation_keys(q));
}

// How far the track strays from the glTF over the segment's integer frames,
// in lengths: positions directly, rotations as the arc of a point a diagonal
// away, scales as the stretch of a diagonal.
double track_error(const Track &track, Path path, const std::vector<V4> &want, double diagonal)
{
    TrackCurve curve(track);
    double worst = 0;
    for (size_t f = 0; f < want.size(); ++f) {
        double e = 0;
        if (path == Path::rotation) {
            Quat w{want[f][0], want[f][1], want[f][2], want[f][3]};
            e = angle_between(curve.rotation(double(f)), w) * diagonal;
        } else {
            V4 got = curve.value(double(f));
            e = std::sqrt((got[0] - want[f][0]) * (got[0] - want[f][0]) + (got[1] - want[f][1]) * (got[1] - want[f][1]) +
                          (got[2] - want[f][2]) * (got[2] - want[f][2]));
            if (path == Path::scale)
                e *= diagonal;
        }
        worst = std::max(worst, std::isfinite(e) ? e : HUGE_VAL);
    }
    return worst;
}

// The largest stretch of the glTF parent's world matrix over the segment: a
// local error grows by it in the world.
double parent_gain(const Run &run, int gltf_node)
{
    int p = run.motion.parent(gltf_node);
    if (p < 0)
        return 1;
    double gain = 1e-12;
    bool moving = run.motion.moves(p);
    for (uint32_t f = 0; f <= (moving ? run.end : 0); ++f) {
        Mat4 w = run.motion.world(p, f / run.fps);
        for (size_t c = 0; c < 3; ++c)
            gain = std::max(gain, std::sqrt(w[c] * w[c] + w[4 + c] * w[4 + c] + w[8 + c] * w[8 + c]));
    }
    return gain;
}

const char *path_name(Path p)
{
    return p == Path::translation ? "translation" : p == Path::rotation ? "rotation" : "scale";
}

// One object or dummy node's track for one channel.
void object_track(const Run &run, const ImportedNode &in, Path path, const SamplerKeys &k, KeyframerNode &node,
                  const std::string &label)
{
    auto value_at = [&](double t) { return track_value(in, path, k.at(t)); };
    std::vector<V4> want;
    for (uint32_t f = 0; f <= run.end; ++f)
        want.push_back(value_at(f / run.fps));
    const size_t n = k.times.size();
    bool on_grid = true;
    for (double t : k.times)
        on_grid = on_grid && std::fabs(t * run.fps - std::round(t * run.fps)) <= grid_slack;

    std::vector<uint32_t> frames;
    std::vector<V4> values;
    std::string how;
    if (k.interpolation == SamplerKeys::Interpolation::step) {
        // Each value from the first frame at or after its time until the frame
        // before the next one's: a key pair one frame apart at each jump.
        std::vector<uint32_t> first(n);
        for (size_t i = 0; i < n; ++i)
            first[i] = uint32_t(std::max(0.0, std::ceil(k.times[i] * run.fps - grid_slack)));
        for (size_t i = 0; i < n; ++i) {
            uint32_t until = i + 1 < n ? first[i + 1] : first[i] + 1;
            if (until <= first[i] || first[i] > run.end)
                continue;   // no frame shows it
            std::vector<double> raw(k.values.begin() + long(i * k.width), k.values.begin() + long((i + 1) * k.width));
            V4 v = track_value(in, path, raw);
            frames.push_back(first[i]);
            values.push_back(v);
            if (until - 1 > first[i] && i + 1 < n) {
                frames.push_back(until - 1);
                values.push_back(v);
            }
        }
    } else if (k.interpolation == SamplerKeys::Interpolation::linear && on_grid) {
        for (double t : k.times) {
            uint32_t f = uint32_t(std::round(t * run.fps));
            frames.push_back(f);
            values.push_back(value_at(f / run.fps));
        }
    } else {
        how = k.interpolation == SamplerKeys::Interpolation::cubic ? "CUBICSPLINE" : "keys off the frame grid";
        uint32_t from = uint32_t(std::max(0.0, std::floor(k.times.front() * run.fps + grid_slack)));
        uint32_t to = uint32_t(std::min(double(run.end), std::ceil(k.times.back() * run.fps - grid_slack)));
        for (uint32_t f = from; f <= to; ++f) {
            frames.push_back(f);
            values.push_back(want[f]);
        }
    }
    if (frames.empty()) {
        frames.push_back(0);
        values.push_back(want[0]);
    }
    Track track = build(path, frames, values);
    double limit = run.tol / parent_gain(run, in.gltf_node);
    if (how.empty() && track_error(track, path, want, run.box.diagonal) > limit) {
        how = "its keys strayed past 1e-5 of the scene's diagonal";
        std::vector<uint32_t> every;
        for (uint32_t f = 0; f <= run.end; ++f)
            every.push_back(f);
        track = build(path, every, want);
    }
    if (!how.empty())
        run.warnings.push_back(label + ": " + path_name(path) + " resampled at every frame (" + how + ")");
    set_track(node, std::move(track));
}

// Hide keys where the visibility node's scale turns 0 or back.
void hide_track(const Run &run, int vis_node, KeyframerNode &node)
{
    Track track;
    track.chunk_id = LIB3DSC_CHUNK_HIDE_TRACK_TAG;
    bool hidden = false;   // visible before the first key; each key toggles
    for (uint32_t f = 0; f <= (run.motion.animated(vis_node) ? run.end : 0); ++f) {
        V3 s = run.motion.local(vis_node, f / run.fps).s;
        bool h = std::max({std::fabs(s[0]), std::fabs(s[1]), std::fabs(s[2])}) < 1e-9;
        if (h != hidden) {
            Key key;
            key.frame = f;
            track.keys.push_back(key);
            hidden = h;
        }
    }
    node.tracks.erase(std::remove_if(node.tracks.begin(), node.tracks.end(),
                                     [](const Track &t) { return t.chunk_id == LIB3DSC_CHUNK_HIDE_TRACK_TAG; }),
                      node.tracks.end());
    if (!track.keys.empty())
        set_track(node, std::move(track));
}

// Frames 0..end of values, thinned to the keys whose straight segments give
// every frame within slack: a frame is dropped while the chord over it holds.
void thin(const std::vector<V4> &v, double slack, std::vector<uint32_t> &frames, std::vector<V4> &kept)
{
    const size_t n = v.size();
    frames.assign(1, 0);
    kept.assign(1, v[0]);
    const size_t max_span = 1024;   // keeps the scan linear in practice
    size_t a = 0;
    while (a + 1 < n) {
        size_t b = a + 1;
        while (b + 1 < n && b + 1 - a <= max_span) {
            size_t c = b + 1;
            bool holds = true;
            for (size_t j = a + 1; j < c && holds; ++j) {
                double u = double(j - a) / double(c - a), e = 0;
                for (size_t d = 0; d < 4; ++d)
                    e = std::max(e, std::fabs((1 - u) * v[a][d] + u * v[c][d] - v[j][d]));
                holds = e <= slack;
            }
            if (!holds)
                break;
            b = c;
        }
        frames.push_back(uint32_t(b));
        kept.push_back(v[b]);
        a = b;
    }
    bool still = kept.size() == 2;
    for (size_t j = 0; j < n && still; ++j)
        for (size_t d = 0; d < 4; ++d)
            still = still && std::fabs(v[j][d] - v[0][d]) <= slack;
    if (still) {   // one key
        frames.pop_back();
        kept.pop_back();
    }
}

// A camera's, light's or target's world track, sampled at every frame.
void view_tracks(const Run &run, const ImportedNode &in, Scene &scene, const std::string &label)
{
    KeyframerNode &node = scene.keyframer.nodes[in.kf_node];
    bool target = in.role == ImportedNode::Role::camera_target || in.role == ImportedNode::Role::light_target;
    std::vector<V4> pos, roll;
    for (uint32_t f = 0; f <= run.end; ++f) {
        Mat4 w = mat4_multiply(z_up_matrix(), run.motion.world(in.gltf_node, f / run.fps));
        ViewPlace v = view_place(w, in.target_distance, in.directional, run.box);
        const V3 &p = target ? v.target : v.position;
        pos.push_back({{p[0], p[1], p[2], 0}});
        double r = v.roll;
        if (!roll.empty())
            r += 360.0 * std::round((roll.back()[0] - r) / 360.0);   // no turn between frames
        roll.push_back({{r, 0, 0, 0}});
    }
    auto put = [&](uint16_t id, const std::vector<V4> &values, double scale) {
        std::vector<uint32_t> frames;
        std::vector<V4> kept;
        thin(values, 1e-3 * run.tol / scale, frames, kept);
        Track track = linear_track(id, frames, kept);
        TrackCurve curve(track);
        double worst = 0;
        for (uint32_t f = 0; f <= run.end; ++f) {
            V4 got = curve.value(f);
            for (size_t d = 0; d < 3; ++d)
                worst = std::max(worst, std::fabs(got[d] - values[f][d]) * scale);
        }
        if (worst > run.tol) {   // float keys far from the origin: keep them all
            std::vector<uint32_t> every;
            for (uint32_t f = 0; f <= run.end; ++f)
                every.push_back(f);
            track = linear_track(id, every, values);
            run.warnings.push_back(label + ": kept a key at every frame");
        }
        set_track(node, std::move(track));
    };
    put(LIB3DSC_CHUNK_POS_TRACK_TAG, pos, 1.0);
    if (in.role == ImportedNode::Role::camera)
        put(LIB3DSC_CHUNK_ROLL_TRACK_TAG, roll, run.box.diagonal * 3.14159265358979323846 / 180.0);

    // The stored object takes the segment start, as 3D Studio stores the
    // objects at the frame it saved at.
    if (in.object < 0)
        return;
    Vec3 p0{{float(pos[0][0]), float(pos[0][1]), float(pos[0][2])}};
    bool camera = in.role == ImportedNode::Role::camera || in.role == ImportedNode::Role::camera_target;
    if (camera && size_t(in.object) < scene.cameras.size()) {
        Camera &c = scene.cameras[size_t(in.object)];
        (target ? c.target : c.position) = p0;
        if (!target)
            c.roll = float(roll[0][0]);
    } else if (!camera && size_t(in.object) < scene.lights.size()) {
        Light &l = scene.lights[size_t(in.object)];
        (target ? l.target : l.position) = p0;
    }
}

// Which animation opt names: -1 for none (a file without animations).
int choose(const tinygltf::Model &model, const std::string &want, ImportResult &result)
{
    if (want.empty())
        return model.animations.empty() ? -1 : 0;
    bool digits = std::all_of(want.begin(), want.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
    if (digits && want.size() < 10) {
        size_t i = std::stoul(want);
        if (i < model.animations.size())
            return int(i);
        result.ok = false;
        result.message = "no animation " + want + " (the file has " + std::to_string(model.animations.size()) + ")";
        return -2;
    }
    for (size_t i = 0; i < model.animations.size(); ++i)
        if (model.animations[i].name == want)
            return int(i);
    result.ok = false;
    result.message = "no animation named '" + want + "'";
    return -2;
}

}  // namespace

void import_animation(const tinygltf::Model &model, const std::vector<ImportedNode> &nodes, const ImportOptions &opt,
                      Scene &scene, ImportResult &result)
{
    if (!(opt.fps > 0) || !std::isfinite(opt.fps)) {
        result.ok = false;
        result.message = "frames per second must be above 0 (got " + std::to_string(opt.fps) + ")";
        return;
    }
    int anim = choose(model, opt.animation, result);
    if (anim == -2)
        return;
    Motion motion(model, anim, opt.fps, result.warnings);
    double last = motion.end_time() * opt.fps;
    if (last > max_frames) {
        result.ok = false;
        result.message = "animation of " + std::to_string(motion.end_time()) + " s is " + std::to_string(last) +
                         " frames at " + std::to_string(opt.fps) + " per second, over the " +
                         std::to_string(max_frames) + " taken";
        return;
    }
    std::vector<std::string> again;   // the rest pose's warnings were import_views's
    SceneBox box = scene_box(scene, Motion(model, -1, opt.fps, again));   // the size import_views took
    Run run{motion, box, opt.fps, uint32_t(std::max(0.0, std::ceil(last - grid_slack))), 1e-5 * box.diagonal,
            result.warnings};

    // What the animation drives that no keyframer node takes.
    if (anim >= 0) {
        std::vector<bool> taken(model.nodes.size(), false);
        for (const ImportedNode &in : nodes) {
            if (in.gltf_node >= 0 && size_t(in.gltf_node) < taken.size())
                taken[size_t(in.gltf_node)] = true;
            if (in.visibility_node >= 0 && size_t(in.visibility_node) < taken.size())
                taken[size_t(in.visibility_node)] = true;
        }
        const tinygltf::Animation &a = model.animations[size_t(anim)];
        bool weights = false;
        for (const tinygltf::AnimationChannel &ch : a.channels) {
            if (ch.target_path == "weights") {
                weights = true;
                continue;
            }
            if (ch.target_node >= 0 && size_t(ch.target_node) < taken.size() && !taken[size_t(ch.target_node)]) {
                taken[size_t(ch.target_node)] = true;
                const tinygltf::Node &g = model.nodes[size_t(ch.target_node)];
                if (!motion.animated(ch.target_node) || (g.mesh < 0 && g.children.empty()))
                    continue;   // an empty leaf moves nothing (our exporter's keyframer view nodes)
                bool below = false;   // its motion still reaches the views below it
                for (const ImportedNode &in : nodes)
                    for (int p = in.gltf_node; p >= 0 && !below; p = motion.parent(p))
                        below = p == ch.target_node;
                if (!below)
                    result.warnings.push_back("animation '" + a.name + "': node '" +
                                              model.nodes[size_t(ch.target_node)].name +
                                              "' is animated but not imported; its channels are left out");
            }
        }
        if (weights)
            result.warnings.push_back("animation '" + a.name +
                                      "': morph target weights are not imported (3DS morphs whole meshes)");
    }

    for (const ImportedNode &in : nodes) {
        if (in.kf_node >= scene.keyframer.nodes.size() || in.gltf_node < 0 || size_t(in.gltf_node) >= motion.size())
            continue;
        KeyframerNode &node = scene.keyframer.nodes[in.kf_node];
        std::string label = "node '" + model.nodes[size_t(in.gltf_node)].name + "'";
        if (in.role == ImportedNode::Role::object || in.role == ImportedNode::Role::dummy) {
            for (Path path : {Path::translation, Path::rotation, Path::scale})
                if (const SamplerKeys *k = motion.channel(in.gltf_node, path))
                    object_track(run, in, path, *k, node, label);
            if (in.visibility_node >= 0 && size_t(in.visibility_node) < motion.size())
                hide_track(run, in.visibility_node, node);
        } else if (motion.moves(in.gltf_node)) {
            view_tracks(run, in, scene, label);
        }
    }

    Keyframer &kf = scene.keyframer;
    kf.has_segment = true;
    kf.segment_start = 0;
    kf.segment_end = run.end;
    scene.has_frames = true;
    scene.frame_start = 0;
    scene.frame_end = run.end;
    if (!kf.has_header) {
        kf.has_header = true;
        kf.header_revision = 5;   // 3D Studio R4's keyframer
    }
    kf.header_length = run.end;
}

}  // namespace gltf
}  // namespace lib3dsc
