// SPDX-License-Identifier: BSD-3-Clause
// Track evaluation: Kochanek-Bartels splines, squad over accumulated
// rotations, 3D Studio's ease, loop/repeat, hide and morph tracks.
// The conventions are documented in keyframer.hpp.
#include "lib3dsc/keyframer.hpp"

#include <algorithm>
#include <cmath>

namespace lib3dsc {

Key Key::from_core(const lib3dsc_key &k)
{
    Key key;
    key.frame = k.frame;
    key.spline_flags = k.spline_flags;
    key.tension = k.tension;
    key.continuity = k.continuity;
    key.bias = k.bias;
    key.ease_to = k.ease_to;
    key.ease_from = k.ease_from;
    std::copy(k.value, k.value + 4, key.value.begin());
    if (k.morph_name)
        key.morph_name = k.morph_name;
    return key;
}

lib3dsc_key Key::to_core() const
{
    lib3dsc_key k{};
    k.frame = frame;
    k.spline_flags = spline_flags;
    k.tension = tension;
    k.continuity = continuity;
    k.bias = bias;
    k.ease_to = ease_to;
    k.ease_from = ease_from;
    std::copy(value.begin(), value.end(), k.value);
    k.morph_name = morph_name.c_str();
    return k;
}

Quat quat_multiply(const Quat &a, const Quat &b)
{
    return Quat{a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z,
                a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x};
}

namespace {

using Vec4d = std::array<double, 4>;
const double kHalfTurn = 3.14159265358979323846;   // of a quaternion log: a whole turn of rotation

bool is_rotation(uint16_t kind) { return kind == LIB3DSC_CHUNK_ROT_TRACK_TAG; }
bool is_step(uint16_t kind) { return kind == LIB3DSC_CHUNK_HIDE_TRACK_TAG || kind == LIB3DSC_CHUNK_MORPH_TRACK_TAG; }

// The rotation of a key: its angle negated (see keyframer.hpp); a zero axis
// is no rotation.
Quat key_delta(const Key &k)
{
    double ax = k.value[1], ay = k.value[2], az = k.value[3];
    double len = std::sqrt(ax * ax + ay * ay + az * az);
    if (len < 1e-12)
        return Quat{};
    double half = -0.5 * double(k.value[0]);
    double s = std::sin(half) / len;
    return Quat{std::cos(half), s * ax, s * ay, s * az};
}

Quat conjugate(const Quat &q) { return Quat{q.w, -q.x, -q.y, -q.z}; }

// log of a unit quaternion: the pure quaternion (0, v), v = axis * half angle.
Vec4d quat_log(const Quat &q)
{
    double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    double k = s < 1e-15 ? 1.0 : std::atan2(s, q.w) / s;
    return Vec4d{{0, q.x * k, q.y * k, q.z * k}};
}

Quat quat_exp(const Vec4d &v)
{
    double om = std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    double k = om < 1e-15 ? 1.0 : std::sin(om) / om;
    return Quat{std::cos(om), v[1] * k, v[2] * k, v[3] * k};
}

// Spherical interpolation along the arc from a to b as given (no flip to the
// shorter arc: accumulated relative keys already carry the keyed direction).
Quat slerp(const Quat &a, const Quat &b, double u)
{
    double d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    d = std::max(-1.0, std::min(1.0, d));
    double om = std::acos(d), s = std::sin(om);
    double ka, kb;
    Quat bb = b;
    if (s > 1e-9) {
        ka = std::sin((1 - u) * om) / s;
        kb = std::sin(u * om) / s;
    } else if (d > 0) {
        ka = 1 - u;
        kb = u;
    } else {
        // Antipodal (a whole-turn delta): go through a perpendicular quaternion.
        bb = Quat{a.z, -a.y, a.x, -a.w};
        const double quarter_turn = 1.5707963267948966;
        ka = std::sin((1 - u) * quarter_turn);
        kb = std::sin(u * quarter_turn);
    }
    Quat r{ka * a.w + kb * bb.w, ka * a.x + kb * bb.x, ka * a.y + kb * bb.y, ka * a.z + kb * bb.z};
    double n = std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z);
    return Quat{r.w / n, r.x / n, r.y / n, r.z / n};
}

// 3D Studio's ease: accelerate over `from` (a fraction of the segment),
// constant speed, decelerate over `to`; the speed keeps the total at 1.
double ease(double u, double from, double to)
{
    double sum = from + to;
    if (sum <= 0)
        return u;
    if (sum > 1) {
        from /= sum;
        to /= sum;
    }
    double speed = 2.0 / (2.0 - from - to);
    if (u < from)
        return speed / (2 * from) * u * u;
    if (u > 1 - to)
        return 1 - speed / (2 * to) * (1 - u) * (1 - u);
    return speed * (u - from / 2);
}

// Kochanek-Bartels coefficients at a key: incoming (in) and outgoing (out)
// tangents are in = a_prev * d_prev + a_next * d_next and likewise out, with
// d_prev the difference to the previous key and d_next to the next.
struct TcbWeights {
    double in_prev, in_next, out_prev, out_next;
};

TcbWeights tcb_weights(const Key &k, double frames_prev, double frames_next, bool both_sides)
{
    double fp = 1, fn = 1;
    if (both_sides) {
        // 3D Studio's correction for uneven spacing, damped by |continuity|.
        double mid = 0.5 * (frames_prev + frames_next);
        fp = frames_prev / mid;
        fn = frames_next / mid;
        double c = std::fabs(double(k.continuity));
        fp = fp + c - c * fp;
        fn = fn + c - c * fn;
    }
    double t = k.tension, c = k.continuity, b = k.bias;
    double h = 0.5 * (1 - t);
    return TcbWeights{h * (1 - c) * (1 + b) * fp, h * (1 + c) * (1 - b) * fp,
                      h * (1 + c) * (1 + b) * fn, h * (1 - c) * (1 - b) * fn};
}

}  // namespace

TrackCurve::TrackCurve(const Track &track) : kind_(track.chunk_id), wraps_(track.loops() || track.repeats())
{
    std::vector<Key> sorted = track.keys;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Key &a, const Key &b) { return a.frame < b.frame; });
    for (const Key &k : sorted) {
        if (!keys_.empty() && keys_.back().frame == k.frame)
            keys_.back() = k;    // the later key of a frame wins
        else
            keys_.push_back(k);
    }
    const size_t n = keys_.size();
    for (const Key &k : keys_)
        frames_.push_back(double(k.frame));
    if (n == 0 || is_step(kind_))
        return;
    const bool cyclic = track.loops();

    // Neighbours of key i: across the wrap for a loop (the last key repeats
    // the first, so key 0's predecessor is key n-2 and key n-1's successor key 1).
    auto prev_of = [&](size_t i, double &frames) -> long {
        if (i > 0) {
            frames = frames_[i] - frames_[i - 1];
            return long(i) - 1;
        }
        if (!cyclic || n < 2)
            return -1;
        frames = frames_[n - 1] - frames_[n - 2];
        return long(n) - 2;
    };
    auto next_of = [&](size_t i, double &frames) -> long {
        if (i + 1 < n) {
            frames = frames_[i + 1] - frames_[i];
            return long(i) + 1;
        }
        if (!cyclic || n < 2)
            return -1;
        frames = frames_[1] - frames_[0];
        return 1;
    };

    const bool rotation = is_rotation(kind_);
    if (rotation) {
        Quat q;
        for (size_t i = 0; i < n; ++i) {
            q = quat_multiply(key_delta(keys_[i]), q);
            rot_.push_back(q);
        }
        rot_in_ = rot_out_ = rot_;
        // Each step from its key's angle and axis, so whole turns survive.
        rot_step_.assign(n, Vec4d{});
        for (size_t i = 1; i < n; ++i) {
            const Key &k = keys_[i];
            double ax = k.value[1], ay = k.value[2], az = k.value[3];
            double len = std::sqrt(ax * ax + ay * ay + az * az);
            if (len < 1e-12)
                continue;
            Quat axis = quat_multiply(quat_multiply(conjugate(rot_[i - 1]), Quat{0, ax / len, ay / len, az / len}),
                                      rot_[i - 1]);
            double half = -0.5 * double(k.value[0]);
            rot_step_[i] = Vec4d{{0, axis.x * half, axis.y * half, axis.z * half}};
        }
    } else {
        in_.assign(n, Vec4d{});
        out_.assign(n, Vec4d{});
    }
    if (n < 2)
        return;
    // From key `from` to key `to`: the value difference, or for rotations the
    // log of the relative rotation (a pure quaternion in [1..3]).
    auto difference = [&](size_t from, size_t to) {
        if (rotation)
            return to == from + 1 ? rot_step_[to] : quat_log(quat_multiply(conjugate(rot_[from]), rot_[to]));
        Vec4d d{};
        for (size_t c = 0; c < 4; ++c)
            d[c] = double(keys_[to].value[c]) - keys_[from].value[c];
        return d;
    };
    for (size_t i = 0; i < n; ++i) {
        double fprev = 0, fnext = 0;
        long ip = prev_of(i, fprev), in = next_of(i, fnext);
        Vec4d d_prev = ip >= 0 ? difference(size_t(ip), i) : Vec4d{};
        Vec4d d_next = in >= 0 ? difference(i, size_t(in)) : Vec4d{};
        if (ip < 0)
            d_prev = d_next;   // an end key: its one neighbour difference on both sides
        if (in < 0)
            d_next = d_prev;
        TcbWeights w = tcb_weights(keys_[i], fprev, fnext, ip >= 0 && in >= 0);
        if (rotation) {
            // Squad controls from the tangents T: in: q exp((d_prev - T_in) / 2),
            // out: q exp((T_out - d_next) / 2).
            Vec4d e_in{}, e_out{};
            for (size_t c = 1; c < 4; ++c) {
                e_in[c] = 0.5 * ((1 - w.in_prev) * d_prev[c] - w.in_next * d_next[c]);
                e_out[c] = 0.5 * (w.out_prev * d_prev[c] + (w.out_next - 1) * d_next[c]);
            }
            rot_in_[i] = quat_multiply(rot_[i], quat_exp(e_in));
            rot_out_[i] = quat_multiply(rot_[i], quat_exp(e_out));
        } else {
            for (size_t c = 0; c < 4; ++c) {
                in_[i][c] = w.in_prev * d_prev[c] + w.in_next * d_next[c];
                out_[i][c] = w.out_prev * d_prev[c] + w.out_next * d_next[c];
            }
        }
    }
}

double TrackCurve::first_frame() const { return frames_.empty() ? 0.0 : frames_.front(); }
double TrackCurve::last_frame() const { return frames_.empty() ? 0.0 : frames_.back(); }

double TrackCurve::wrap(double t) const
{
    if (!wraps_ || frames_.size() < 2)
        return t;
    double f0 = frames_.front(), span = frames_.back() - f0;
    if (span <= 0)
        return t;
    double r = std::fmod(t - f0, span);
    if (r < 0)
        r += span;
    return f0 + r;
}

void TrackCurve::locate(double t, size_t &i, double &u) const
{
    t = wrap(t);
    u = -1;
    if (!(t > frames_.front())) {   // also NaN: hold the first key
        i = 0;
        return;
    }
    if (t >= frames_.back()) {
        i = frames_.size() - 1;
        return;
    }
    i = size_t(std::upper_bound(frames_.begin(), frames_.end(), t) - frames_.begin()) - 1;
    u = (t - frames_[i]) / (frames_[i + 1] - frames_[i]);
}

std::array<double, 4> TrackCurve::value(double t, const EvalOptions &opt) const
{
    std::array<double, 4> r{{0, 0, 0, 0}};
    if (frames_.empty())
        return r;
    size_t i;
    double u;
    locate(t, i, u);
    if (u < 0) {
        for (size_t c = 0; c < 4; ++c)
            r[c] = keys_[i].value[c];
        return r;
    }
    if (opt.ease)
        u = ease(u, keys_[i].ease_from, keys_[i + 1].ease_to);
    // Cubic Hermite basis.
    double u2 = u * u, u3 = u2 * u;
    double h00 = 2 * u3 - 3 * u2 + 1, h01 = -2 * u3 + 3 * u2, h10 = u3 - 2 * u2 + u, h11 = u3 - u2;
    for (size_t c = 0; c < 4; ++c)
        r[c] = h00 * keys_[i].value[c] + h01 * keys_[i + 1].value[c] + h10 * out_[i][c] + h11 * in_[i + 1][c];
    return r;
}

Quat TrackCurve::rotation(double t, const EvalOptions &opt) const
{
    if (rot_.empty())
        return Quat{};
    size_t i;
    double u;
    locate(t, i, u);
    if (u < 0)
        return rot_[i];
    if (opt.ease)
        u = ease(u, keys_[i].ease_from, keys_[i + 1].ease_to);
    // squad = slerp(chord(u), inner(u), 2u(1-u)), chord from key i to i+1 and
    // inner between their controls, both along the keyed turn: the chord is
    // q_i exp(u G) with G the step, the inner arc takes the log of its ends
    // that is nearest G (a log is defined up to half turns of its axis).
    const Vec4d &step = rot_step_[i + 1];
    Quat chord = quat_multiply(rot_[i], quat_exp(Vec4d{{0, u * step[1], u * step[2], u * step[3]}}));
    Vec4d arc = quat_log(quat_multiply(conjugate(rot_out_[i]), rot_in_[i + 1]));
    double phi = std::sqrt(arc[1] * arc[1] + arc[2] * arc[2] + arc[3] * arc[3]);
    double step_len = std::sqrt(step[1] * step[1] + step[2] * step[2] + step[3] * step[3]);
    const Vec4d &dir = phi > 1e-9 ? arc : step;
    double dir_len = phi > 1e-9 ? phi : step_len;
    if (dir_len > 1e-12) {
        double along = (dir[1] * step[1] + dir[2] * step[2] + dir[3] * step[3]) / dir_len;
        double turns = std::round((along - phi) / kHalfTurn);
        double len = phi + turns * kHalfTurn;
        for (size_t c = 1; c < 4; ++c)
            arc[c] = dir[c] / dir_len * len;
    }
    Quat inner = quat_multiply(rot_out_[i], quat_exp(Vec4d{{0, u * arc[1], u * arc[2], u * arc[3]}}));
    if (chord.w * inner.w + chord.x * inner.x + chord.y * inner.y + chord.z * inner.z < 0)
        inner = Quat{-inner.w, -inner.x, -inner.y, -inner.z};   // same rotation, near side
    return slerp(chord, inner, 2 * u * (1 - u));
}

bool TrackCurve::hidden(double t) const
{
    t = wrap(t);
    size_t toggles = size_t(std::upper_bound(frames_.begin(), frames_.end(), t) - frames_.begin());
    return toggles % 2 == 1;
}

std::vector<std::array<double, 2>> TrackCurve::hidden_spans(double t0, double t1) const
{
    std::vector<std::array<double, 2>> spans;
    if (frames_.empty() || !std::isfinite(t0) || !std::isfinite(t1) || t1 < t0)
        return spans;
    // Times where the state may change within (t0, t1]: the key frames, and
    // for a wrapping track their copies one key range apart.
    std::vector<double> cuts{t0};
    double span = frames_.back() - frames_.front();
    if (wraps_ && frames_.size() >= 2 && span > 0) {
        double first_period = std::floor((t0 - frames_.front()) / span);
        double last_period = std::min(std::floor((t1 - frames_.front()) / span), first_period + 1e6);
        for (double p = first_period; p <= last_period; p += 1)
            for (double f : frames_)
                if (f + p * span > t0 && f + p * span <= t1)
                    cuts.push_back(f + p * span);
    } else {
        for (double f : frames_)
            if (f > t0 && f <= t1)
                cuts.push_back(f);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.push_back(t1);
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
        double a = cuts[k], b = cuts[k + 1];
        if (b <= a || !hidden(a))
            continue;
        if (!spans.empty() && spans.back()[1] == a)
            spans.back()[1] = b;
        else
            spans.push_back({{a, b}});
    }
    return spans;
}

const std::string &TrackCurve::morph(double t) const
{
    static const std::string none;
    if (keys_.empty())
        return none;
    t = wrap(t);
    size_t i = size_t(std::upper_bound(frames_.begin(), frames_.end(), t) - frames_.begin());
    return keys_[i == 0 ? 0 : i - 1].morph_name;
}

std::vector<std::array<double, 4>> rotation_keys(const std::vector<Quat> &absolute)
{
    std::vector<Quat> rebuilt;
    return rotation_keys(absolute, rebuilt);
}

std::vector<std::array<double, 4>> rotation_keys(const std::vector<Quat> &absolute, std::vector<Quat> &rebuilt)
{
    std::vector<std::array<double, 4>> out;
    out.reserve(absolute.size());
    rebuilt.clear();
    rebuilt.reserve(absolute.size());
    Quat have;   // what the keys so far give, as stored
    for (const Quat &a : absolute) {
        double n = std::sqrt(a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z);
        Quat q = n > 0 && std::isfinite(n) ? Quat{a.w / n, a.x / n, a.y / n, a.z / n} : Quat{};
        Quat d = quat_multiply(q, conjugate(have));
        if (d.w < 0)
            d = Quat{-d.w, -d.x, -d.y, -d.z};   // the same rotation, turning the short way
        double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        // key_delta(k) is q(axis, -angle): angle 2 atan2(s, w) about -v / s.
        std::array<double, 4> v = s < 1e-12 ? std::array<double, 4>{{0, 0, 0, 1}}
                                            : std::array<double, 4>{{2 * std::atan2(s, d.w), -d.x / s, -d.y / s, -d.z / s}};
        out.push_back(v);
        Key stored;
        for (size_t c = 0; c < 4; ++c)
            stored.value[c] = float(v[c]);
        have = quat_multiply(key_delta(stored), have);
        double hn = std::sqrt(have.w * have.w + have.x * have.x + have.y * have.y + have.z * have.z);
        have = Quat{have.w / hn, have.x / hn, have.y / hn, have.z / hn};
        rebuilt.push_back(have);
    }
    return out;
}

}  // namespace lib3dsc
