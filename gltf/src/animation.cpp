// SPDX-License-Identifier: BSD-3-Clause
#include "animation.hpp"

#include <cmath>

#include "lib3dsc/gltf.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

bool varies(const std::vector<float> &v, size_t ncomp)
{
    for (size_t i = ncomp; i < v.size(); ++i)
        if (v[i] != v[i % ncomp])
            return true;
    return false;
}

}  // namespace

void add_animation(Document &doc, const Poser &poser, const std::vector<Driven> &driven, double start, double end)
{
    if (!(end > start) || driven.empty())
        return;
    double span = end - start;
    double step = std::ceil(span / double(max_samples - 1));
    if (step < 1)
        step = 1;
    if (step > 1)
        doc.warn("animation: " + std::to_string(size_t(span) + 1) + " frames sampled every " +
                 std::to_string(size_t(step)) + " frames");
    std::vector<float> times;
    std::vector<std::vector<float>> t(driven.size()), r(driven.size()), s(driven.size());
    for (double f = start;; f += step) {
        if (f > end)
            f = end;
        times.push_back(float((f - start) / frames_per_second));
        std::vector<Trs> at = poser.at(driven, f);
        for (size_t i = 0; i < driven.size(); ++i) {
            Quat q = at[i].rotation;
            // Keep each sample in the previous one's hemisphere, so that
            // LINEAR (slerp) turns the short way between frames.
            if (!r[i].empty()) {
                const float *p = &r[i][r[i].size() - 4];
                if (p[0] * q.x + p[1] * q.y + p[2] * q.z + p[3] * q.w < 0)
                    q = Quat{-q.w, -q.x, -q.y, -q.z};
            }
            for (double x : at[i].translation)
                t[i].push_back(float(x));
            for (double x : {q.x, q.y, q.z, q.w})
                r[i].push_back(float(x));
            for (double x : at[i].scale)
                s[i].push_back(float(x));
        }
        if (f >= end)
            break;
    }
    json::Value channels = json::Value::array(), samplers = json::Value::array();
    size_t input = 0;
    bool have_input = false;
    auto channel = [&](size_t node, const char *path, const std::vector<float> &values, size_t ncomp,
                       const char *type, const char *interpolation) {
        if (!have_input) {
            input = doc.add_floats(times, 1, "SCALAR", 0);
            have_input = true;
        }
        json::Value sampler = json::Value::object();
        sampler["input"] = input;
        sampler["output"] = doc.add_floats(values, ncomp, type, 0);
        sampler["interpolation"] = interpolation;
        samplers.push(std::move(sampler));
        json::Value ch = json::Value::object();
        ch["sampler"] = samplers.size() - 1;
        ch["target"]["node"] = node;
        ch["target"]["path"] = path;
        channels.push(std::move(ch));
    };
    for (size_t i = 0; i < driven.size(); ++i) {
        size_t node = driven[i].gltf_node;
        if (driven[i].kind == Driven::Kind::visibility) {
            if (varies(s[i], 3))
                channel(node, "scale", s[i], 3, "VEC3", "STEP");
            continue;
        }
        if (varies(t[i], 3))
            channel(node, "translation", t[i], 3, "VEC3", "LINEAR");
        if (varies(r[i], 4))
            channel(node, "rotation", r[i], 4, "VEC4", "LINEAR");
        if (varies(s[i], 3))
            channel(node, "scale", s[i], 3, "VEC3", "LINEAR");
    }
    if (channels.empty())
        return;
    json::Value anim = json::Value::object();
    anim["name"] = "keyframer";
    anim["channels"] = std::move(channels);
    anim["samplers"] = std::move(samplers);
    doc.animations.push(std::move(anim));
}

}  // namespace gltf
}  // namespace lib3dsc
