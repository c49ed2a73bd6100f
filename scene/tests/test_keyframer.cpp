// SPDX-License-Identifier: BSD-3-Clause
// The keyframer math on hand-built tracks and nodes.  Every expected value is
// worked out by hand in the comment beside it, from the definitions in
// keyframer.hpp, not printed by the code under test.
//
// Notation: a segment from key i to i+1 is the cubic Hermite curve
//   p(u) = h00 p_i + h01 p_(i+1) + h10 m_i + h11 m_(i+1)
//   h00 = 2u^3 - 3u^2 + 1, h01 = -2u^3 + 3u^2, h10 = u^3 - 2u^2 + u, h11 = u^3 - u^2
// with m_i the outgoing tangent of key i and m_(i+1) the incoming one of key i+1.
// At u = 1/2: h00 = h01 = 1/2, h10 = 1/8, h11 = -1/8.
// At u = 1/4: h00 = 27/32, h01 = 5/32, h10 = 9/64, h11 = -3/64.
#include <lib3dsc/keyframer.hpp>

#include <cmath>

#include "test_support.hpp"

using namespace lib3dsc;

namespace {

const double kPi = 3.14159265358979323846;
const double kTol = 1e-9;   // exact inputs; where a key holds a float angle (pi/3 ...), 1e-6

Key key(uint32_t frame, float x, float y = 0, float z = 0, float w = 0)
{
    Key k;
    k.frame = frame;
    k.value = {{x, y, z, w}};
    return k;
}

Key tcb_key(uint32_t frame, float x, float tension, float continuity, float bias)
{
    Key k = key(frame, x);
    k.spline_flags = LIB3DSC_KEY_TENSION | LIB3DSC_KEY_CONTINUITY | LIB3DSC_KEY_BIAS;
    k.tension = tension;
    k.continuity = continuity;
    k.bias = bias;
    return k;
}

Track track(uint16_t id, std::vector<Key> keys, uint16_t flags = 0)
{
    Track t;
    t.chunk_id = id;
    t.flags = flags;
    t.keys = std::move(keys);
    return t;
}

double x_at(const Track &t, double frame, bool ease = true)
{
    EvalOptions opt;
    opt.ease = ease;
    return TrackCurve(t).value(frame, opt)[0];
}

void near(double got, double want, const std::string &what, double tol = kTol)
{
    t3::check_near(got, want, tol, what);
}

void test_one_key_and_empty()
{
    Track one = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(5, 1, 2, 3)});
    TrackCurve c(one);
    for (double t : {0.0, 5.0, 7.5, 100.0}) {
        auto v = c.value(t);
        near(v[0], 1, "one key x at " + std::to_string(t));
        near(v[1], 2, "one key y");
        near(v[2], 3, "one key z");
    }
    TrackCurve empty(track(LIB3DSC_CHUNK_POS_TRACK_TAG, {}));
    t3::check(empty.empty(), "empty track is empty");
    near(empty.value(3)[0], 0, "empty track gives 0");
    Quat q = TrackCurve(track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {})).rotation(4);
    near(q.w, 1, "empty rotation is identity (w)");
    near(q.z, 0, "empty rotation is identity (z)");
    // A NaN time holds the first key; NaN or infinite span bounds give no spans.
    near(c.value(std::nan(""))[0], 1, "NaN time holds");
    TrackCurve two(track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 1), key(10, 2)}, 3));
    near(two.value(std::nan(""))[0], 1, "NaN time holds the first key (looping)");
    TrackCurve hide(track(LIB3DSC_CHUNK_HIDE_TRACK_TAG, {key(0, 0), key(10, 0)}, 3));
    t3::check(hide.hidden_spans(0, HUGE_VAL).empty(), "no spans to infinity");
    // Two keys on one frame: the later one wins (as lib3ds).
    near(x_at(track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 1), key(0, 4)}), 0), 4, "duplicate frame, later key");
}

void test_two_keys()
{
    // Keys (0, 0) and (10, 10), default TCB: both end tangents are the chord 10,
    // p(u) = 10 (h01 + h10 + h11) = 10 u: linear.
    Track lin = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 0), key(10, 10)});
    near(x_at(lin, 2.5), 2.5, "two keys u=1/4");
    near(x_at(lin, 5), 5, "two keys u=1/2");
    near(x_at(lin, 7.25), 7.25, "two keys u=0.725");
    // Held outside the key range.
    near(x_at(lin, -3), 0, "before the first key: first key");
    near(x_at(lin, 30), 10, "after the last key: last key");
    // Tension 1 on both: zero tangents, p(u) = 10 h01 = 10 (3u^2 - 2u^3);
    // u = 1/4: 10 * 5/32 = 1.5625.
    Track tight = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {tcb_key(0, 0, 1, 0, 0), tcb_key(10, 10, 1, 0, 0)});
    near(x_at(tight, 2.5), 1.5625, "tension 1: zero tangents, u=1/4");
    near(x_at(tight, 5), 5, "tension 1: u=1/2");
}

void test_tcb_extremes()
{
    // Keys (0,0) (10,10) (20,0).  End keys default: key 0 out = 10, key 2 in = -10.
    // Key 1, equal spacing (fp = fn = 1), d_prev = 10, d_next = -10, h = (1-T)/2:
    //   in  = h(1-C)(1+B) d_prev + h(1+C)(1-B) d_next
    //   out = h(1+C)(1+B) d_prev + h(1-C)(1-B) d_next
    auto seg = [](float t, float c, float b) {
        return track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 0), tcb_key(10, 10, t, c, b), key(20, 0)});
    };
    // Default: in = out = 0.  Segment 0 at u=1/2: 10/2 + 10/8 + 0 = 6.25.
    near(x_at(seg(0, 0, 0), 5), 6.25, "TCB 0 0 0 at 5");
    // Continuity 1: in = d_next = -10, out = d_prev = 10.
    //   segment 0 at u=1/2: 5 + 10/8 + (-10)(-1/8) = 7.5.
    near(x_at(seg(0, 1, 0), 5), 7.5, "continuity 1 at 5");
    //   segment 1 (10 -> 0, m0 = out = 10, m1 = -10) at u=1/2: 5 + 10/8 - 10(-1/8) = 7.5.
    near(x_at(seg(0, 1, 0), 15), 7.5, "continuity 1 at 15");
    // Continuity -1: in = d_prev = 10, out = d_next = -10.
    //   segment 0 at u=1/2: 5 + 10/8 + 10(-1/8) = 5.
    near(x_at(seg(0, -1, 0), 5), 5, "continuity -1 at 5");
    //   segment 1 at u=1/2: 5 + (-10)/8 + (-10)(-1/8) = 5.
    near(x_at(seg(0, -1, 0), 15), 5, "continuity -1 at 15");
    // Bias 1: in = out = d_prev = 10.  Segment 0: 5 + 10/8 - 10/8 = 5;
    //   segment 1: 5 + 10/8 + 10/8 = 7.5.
    near(x_at(seg(0, 0, 1), 5), 5, "bias 1 at 5");
    near(x_at(seg(0, 0, 1), 15), 7.5, "bias 1 at 15");
    // Bias -1: in = out = d_next = -10.  Segment 0: 5 + 10/8 + 10/8 = 7.5;
    //   segment 1: 5 - 10/8 + 10/8 = 5.
    near(x_at(seg(0, 0, -1), 5), 7.5, "bias -1 at 5");
    near(x_at(seg(0, 0, -1), 15), 5, "bias -1 at 15");
    // Tension 1 at key 1: in = out = 0, as the default here; tension -1: h = 1,
    //   in = out = d_prev + d_next = 0 too.  Use a rising middle instead:
    //   keys (0,0) (10,10) (20,30): default in = out = (10 + 20)/2 = 15,
    //   tension -1: in = out = 30, tension 1: 0.
    //   Segment 0 at u=1/2: 5 + 10/8 - m1/8.
    auto rise = [](float t) {
        return track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 0), tcb_key(10, 10, t, 0, 0), key(20, 30)});
    };
    near(x_at(rise(0), 5), 5 + 1.25 - 15.0 / 8, "rising, tension 0");
    near(x_at(rise(1), 5), 5 + 1.25, "rising, tension 1");
    near(x_at(rise(-1), 5), 5 + 1.25 - 30.0 / 8, "rising, tension -1");
    // Uneven spacing: keys (0,0) (10,10) (30,40).  mid = 15, fp = 10/15, fn = 20/15,
    //   in = fp (10 + 30)/2 = 40/3, out = fn (10 + 30)/2 = 80/3; key 2 in = chord 30.
    //   Segment 0 at u=1/2: 5 + 10/8 - (40/3)/8 = 55/12.
    //   Segment 1 at u=1/2 (t=20): 5 + 20 + (80/3)/8 - 30/8 = 295/12.
    Track uneven = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 0), key(10, 10), key(30, 40)});
    near(x_at(uneven, 5), 55.0 / 12, "uneven spacing, segment 0");
    near(x_at(uneven, 20), 295.0 / 12, "uneven spacing, segment 1");
    // Keys in file order out of frame order are sorted.
    Track shuffled = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(30, 40), key(0, 0), key(10, 10)});
    near(x_at(shuffled, 20), 295.0 / 12, "keys sorted by frame");
}

void test_ease()
{
    // Keys (0,0) (10,10) are linear (p = 10u).  Key 0 ease_from = 0.5, key 1
    // ease_to = 0.5: speed 2 / (2 - 1) = 2; s = 2u^2 for u < 1/2,
    // 1 - 2(1-u)^2 for u > 1/2.
    Key a = key(0, 0), b = key(10, 10);
    a.ease_from = 0.5f;
    b.ease_to = 0.5f;
    Track t = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {a, b});
    near(x_at(t, 2.5), 1.25, "ease u=1/4: 10 * 2/16");
    near(x_at(t, 5), 5, "ease u=1/2");
    near(x_at(t, 7.5), 8.75, "ease u=3/4: 10 * (1 - 2/16)");
    near(x_at(t, 2.5, false), 2.5, "ease off u=1/4");
    // ease_from = 0.2 only: speed 2 / 1.8 = 10/9; u = 0.1: (10/9) / 0.4 * 0.01 = 1/36;
    // u = 0.6: (10/9)(0.6 - 0.1) = 5/9.
    Key c = key(0, 0);
    c.ease_from = 0.2f;
    Track from_only = track(LIB3DSC_CHUNK_POS_TRACK_TAG, {c, key(10, 10)});
    near(x_at(from_only, 1), 10.0 / 36, "ease from 0.2, u=0.1", 1e-6);
    near(x_at(from_only, 6), 50.0 / 9, "ease from 0.2, u=0.6", 1e-6);
    // Sum above 1 is scaled down: 1 and 1 act as 0.5 and 0.5.
    a.ease_from = 1;
    b.ease_to = 1;
    near(x_at(track(LIB3DSC_CHUNK_POS_TRACK_TAG, {a, b}), 2.5), 1.25, "ease 1+1 scaled to 1/2+1/2");
}

void test_loop_repeat()
{
    // Keys (0,0) (10,10) (20,0).
    std::vector<Key> keys{key(0, 0), key(10, 10), key(20, 0)};
    // Single: segment 0 with key 0 out = 10, key 1 in = 0:
    //   u=1/4: 10 * 5/32 + 10 * 9/64 = 1.5625 + 1.40625 = 2.96875.
    near(x_at(track(LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 0), 2.5), 2.96875, "single u=1/4");
    near(x_at(track(LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 0), 22.5), 0, "single after the end holds");
    // Loop: key 0's predecessor is key 1 (n-2), so d_prev = 0 - 10, d_next = 10:
    //   out = 0 and segment 0 at u=1/4 is 10 * 5/32 = 1.5625; time 22.5 wraps to 2.5.
    Track loop = track(LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 3);
    t3::check(loop.loops() && !loop.repeats(), "flags 3 loops");
    near(x_at(loop, 2.5), 1.5625, "loop u=1/4");
    near(x_at(loop, 22.5), 1.5625, "loop wraps 22.5 -> 2.5");
    near(x_at(loop, 42.5), 1.5625, "loop wraps 42.5 -> 2.5");
    // -7.5 wraps to 12.5: segment 1 (10 -> 0), out of key 1 = 0, key 2 in: its
    //   successor is key 1, d_prev = -10, d_next = 10 -> 0.  10 * h00(1/4) = 8.4375.
    near(x_at(loop, -7.5), 8.4375, "loop wraps -7.5 -> 12.5");
    // Repeat: time wraps, the end keys keep the chord rule: 22.5 -> 2.96875.
    Track rep = track(LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 2);
    t3::check(rep.repeats() && !rep.loops(), "flags 2 repeats");
    near(x_at(rep, 22.5), 2.96875, "repeat wraps 22.5 -> 2.5");
    near(x_at(rep, 15), x_at(track(LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 0), 15), "repeat inside the range = single");
    // Before the first key without wrapping: the first key.
    near(x_at(track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(5, 1), key(10, 2)}), 0), 1, "single before first key");
}

// Rotation about z: angle a (radians, counterclockwise in the usual
// right-handed sense) is the quaternion (cos a/2, 0, 0, sin a/2).
void check_z_quat(const Quat &q, double half_angle_deg, const std::string &what)
{
    double h = half_angle_deg * kPi / 180;
    near(q.w, std::cos(h), what + " w", 1e-6);
    near(q.x, 0, what + " x", 1e-6);
    near(q.y, 0, what + " y", 1e-6);
    near(q.z, std::sin(h), what + " z", 1e-6);
}

void test_rotation_accumulation()
{
    // Four keys of +120 degrees about z at frames 0, 10, 20, 30; each is relative
    // to the previous one and its angle is negated, so key k is the absolute
    // rotation -120 (k+1) degrees: half angles -60, -120, -180, -240.
    const float third = float(2 * kPi / 3);
    std::vector<Key> keys;
    for (uint32_t k = 0; k < 4; ++k)
        keys.push_back(key(10 * k, third, 0, 0, 1));
    TrackCurve c(track(LIB3DSC_CHUNK_ROT_TRACK_TAG, keys));
    for (size_t k = 0; k < 4; ++k) {
        check_z_quat(c.key_rotation(k), -60.0 * double(k + 1), "key " + std::to_string(k));
        check_z_quat(c.rotation(10.0 * double(k)), -60.0 * double(k + 1), "at key " + std::to_string(k));
    }
    // Equal deltas about one axis: every log difference is g = (0, 0, 0, -pi/3)
    // and with default TCB the squad controls equal the keys (out = 0.5 (0.5 g +
    // (0.5 - 1) g) = 0), so squad is slerp: midpoints at half angles -90, -150, -210
    // (rotations of -180, -300, -420 degrees: past a full turn).
    check_z_quat(c.rotation(5), -90, "mid 0-1");
    check_z_quat(c.rotation(15), -150, "mid 1-2");
    check_z_quat(c.rotation(25), -210, "mid 2-3");
    // Quarter: u = 1/4 of -60 degrees of half angle: -60 - 15 = -75.
    check_z_quat(c.rotation(2.5), -75, "quarter 0-1");
    // The matrix at 25: rotation by -420 = -60 degrees; x axis -> (1/2, -sqrt(3)/2, 0).
    Mat4 m = quat_matrix(c.rotation(25));
    near(m[0], 0.5, "R(-60) xx", 1e-6);
    near(m[4], -std::sqrt(3.0) / 2, "R(-60) yx", 1e-6);
    // Tension 1 everywhere: tangents 0, controls a_i = q_i exp(-g/2), b_(i+1) =
    // q_(i+1) exp(g/2).  All about z, so half angles add: chord alpha_i + u d,
    // inner alpha_i - d/2 + 2u d, squad alpha_i + d (u + 2u(1-u)(u - 1/2)),
    // d = -60.  u = 1/4: 1/4 - 3/32 = 5/32 -> -60 - 60 * 5/32 = -69.375.
    std::vector<Key> tight = keys;
    for (Key &k : tight)
        k.tension = 1;
    TrackCurve ct(track(LIB3DSC_CHUNK_ROT_TRACK_TAG, tight));
    check_z_quat(ct.rotation(2.5), -69.375, "tension 1 quarter 0-1");
    check_z_quat(ct.rotation(5), -90, "tension 1 mid 0-1");
    // Whole turns in one key: (0, 0) then (30, 360 degrees) about z.  Two keys with
    // default TCB: controls = keys, so squad is the chord, which turns by the
    // keyed angle: half angle -180 u.  u = 1/4: -45; u = 1/2: -90 (a half turn,
    // about z only).  720 degrees: -360 u; u = 1/4: -90, u = 1/2: -180.
    const float turn = float(2 * kPi);
    TrackCurve spin(track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {key(0, 0, 0, 0, 1), key(30, turn, 0, 0, 1)}));
    check_z_quat(spin.rotation(7.5), -45, "360 spin at 1/4");
    check_z_quat(spin.rotation(15), -90, "360 spin at 1/2");
    check_z_quat(spin.rotation(30), -180, "360 spin at the key");
    TrackCurve spin2(track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {key(0, 0, 0, 0, 1), key(30, 2 * turn, 0, 0, 1)}));
    check_z_quat(spin2.rotation(7.5), -90, "720 spin at 1/4");
    check_z_quat(spin2.rotation(15), -180, "720 spin at 1/2");
    // 270 degrees twice (0, 0) (10, 270) (20, 270): equal steps of half angle -135,
    // so every control equals its key (out = 0.5 (0.5 g + (0.5 - 1) g) = 0) and the
    // curve is the keyed long way round: t = 5: -67.5; t = 15: -135 - 67.5 = -202.5.
    const float three_quarters = float(1.5 * kPi);
    TrackCurve longway(track(LIB3DSC_CHUNK_ROT_TRACK_TAG,
                             {key(0, 0, 0, 0, 1), key(10, three_quarters, 0, 0, 1), key(20, three_quarters, 0, 0, 1)}));
    check_z_quat(longway.rotation(5), -67.5, "270 steps at 5");
    check_z_quat(longway.rotation(15), -202.5, "270 steps at 15");
    // A zero axis is no rotation.
    Quat z = TrackCurve(track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {key(0, 1, 0, 0, 0)})).rotation(0);
    near(z.w, 1, "zero axis: identity");
}

// spans as from, to, from, to, ...
void check_spans(const std::vector<std::array<double, 2>> &spans, const std::vector<double> &want,
                 const std::string &what)
{
    if (!t3::check_eq(spans.size() * 2, want.size(), what + ": count"))
        return;
    for (size_t i = 0; i < want.size(); ++i)
        near(spans[i / 2][i % 2], want[i], what + " [" + std::to_string(i) + "]");
}

void test_hide_and_morph()
{
    // Toggles at 10, 20, 40: hidden [10, 20) and [40, ...).
    TrackCurve h(track(LIB3DSC_CHUNK_HIDE_TRACK_TAG, {key(10, 0), key(20, 0), key(40, 0)}));
    t3::check(!h.hidden(5), "visible before the first toggle");
    t3::check(h.hidden(10) && h.hidden(15), "hidden from 10");
    t3::check(!h.hidden(20) && !h.hidden(39.5), "shown from 20");
    t3::check(h.hidden(50), "hidden from 40");
    check_spans(h.hidden_spans(0, 100), {10, 20, 40, 100}, "hide spans (the last ends where asked)");
    // Looping hide track with toggles at 0, 5, 10 (10 is 0 again): hidden [0,5), [10,15).
    TrackCurve hl(track(LIB3DSC_CHUNK_HIDE_TRACK_TAG, {key(0, 0), key(5, 0), key(10, 0)}, 3));
    t3::check(hl.hidden(12) && !hl.hidden(17), "looping hide wraps");
    check_spans(hl.hidden_spans(0, 20), {0, 5, 10, 15}, "looping hide spans");
    Key a = key(0, 0), b = key(10, 0);
    a.morph_name = "A";
    b.morph_name = "B";
    TrackCurve m(track(LIB3DSC_CHUNK_MORPH_TRACK_TAG, {b, a}));
    t3::check_eq(m.morph(-1), std::string("A"), "morph before the first key");
    t3::check_eq(m.morph(9.9), std::string("A"), "morph steps, no interpolation");
    t3::check_eq(m.morph(10), std::string("B"), "morph at the key");
    t3::check_eq(m.morph(99), std::string("B"), "morph after the last key");
}

KeyframerNode node(uint16_t kind, const std::string &name, int32_t id, uint16_t parent)
{
    KeyframerNode n;
    n.chunk_id = kind;
    n.name = name;
    n.id = id;
    n.parent = parent;
    return n;
}

void near3(const std::array<double, 3> &p, double x, double y, double z, const std::string &what)
{
    near(p[0], x, what + " x", 1e-6);
    near(p[1], y, what + " y", 1e-6);
    near(p[2], z, what + " z", 1e-6);
}

void test_tree_and_placement()
{
    // A (id 0): T(10,0,0) R(+90 about z: key angle -pi/2, negated) S(2).
    // B (id 1, child of A): T(1,0,0).  C (camera, child of A): T(1,0,0), its
    // rotation track ignored.
    Keyframer kf;
    KeyframerNode a = node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "A", 0, 0xFFFF);
    a.tracks = {track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 10, 0, 0)}),
                track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {key(0, float(-kPi / 2), 0, 0, 1)}),
                track(LIB3DSC_CHUNK_SCL_TRACK_TAG, {key(0, 2, 2, 2)})};
    KeyframerNode b = node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "B", 1, 0);
    b.pivot = {{0.5f, 0, 0}};
    b.tracks = {track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 1, 0, 0)})};
    KeyframerNode cam = node(LIB3DSC_CHUNK_CAMERA_NODE_TAG, "Cam", 2, 0);
    cam.tracks = {track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 1, 0, 0)}),
                  track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {key(0, 1, 1, 0, 0)}),
                  track(LIB3DSC_CHUNK_FOV_TRACK_TAG, {key(0, 45)})};
    KeyframerNode dummy = node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "$$$DUMMY", 3, 1);
    kf.nodes = {b, a, cam, dummy};   // a child before its parent: ids decide
    KeyframerTree tree(kf);
    t3::check(tree.warnings().empty(), "no warnings for a sound tree");
    t3::check_eq(tree.parent(0), 1, "B's parent is A (by id)");
    t3::check_eq(tree.parent(1), -1, "A is a root");
    t3::check_eq(tree.parent(3), 0, "the dummy's parent is B");
    t3::check(!kf.nodes[3].draws_mesh() && kf.nodes[0].draws_mesh() && !kf.nodes[2].draws_mesh(),
              "dummies and cameras draw nothing, B does");
    std::vector<NodePose> poses = tree.evaluate(0);
    // A maps p to (10,0,0) + R90 (2p): (x,y,z) -> (10 - 2y, 2x, 2z).
    near3(mat4_apply(poses[1].world, {{1, 0, 0}}), 10, 2, 0, "A * (1,0,0)");
    // B = A * T(1,0,0): (0,1,0) -> A(1,1,0) = (8, 2, 0).
    near3(mat4_apply(poses[0].world, {{0, 1, 0}}), 8, 2, 0, "B * (0,1,0)");
    // Camera = A * T(1,0,0), no rotation of its own: (0,1,0) -> (8, 2, 0) too.
    near3(mat4_apply(poses[2].world, {{0, 1, 0}}), 8, 2, 0, "camera: translation only");
    t3::check(poses[2].fov.has_value() && std::fabs(*poses[2].fov - 45) < 1e-9, "camera FOV 45");
    t3::check(!poses[0].fov.has_value() && !poses[0].morph.has_value(), "no FOV or morph without tracks");
    near(poses[0].scale[0], 1, "no scale track: scale 1");
    // Dummy = B * identity (no tracks).
    near3(mat4_apply(poses[3].world, {{0, 1, 0}}), 8, 2, 0, "dummy without tracks: its parent's matrix");
    // B's mesh: matrix axes identity, origin (5,0,0); pivot (0.5,0,0).  Stored
    // vertex (6,0,0): M^-1 -> (1,0,0), T(-pivot) -> (0.5,0,0), B -> A(1.5,0,0) = (10,3,0).
    std::array<float, 12> mm{{1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0}};
    near3(mat4_apply(mesh_vertex_transform(poses[0].world, b.pivot, mm), {{6, 0, 0}}), 10, 3, 0, "mesh vertex");
    // Mirrored mesh matrix: X axis (-1,0,0), det -1.  lib3ds loads vertex (4,0,0)
    // as M S(-1,1,1) M^-1 (4,0,0): M^-1 -> (1,0,0), S -> (-1,0,0), M -> (6,0,0);
    // then draws it at B T(-pivot) M^-1 (6,0,0) = B (-1.5,0,0) = A(-0.5,0,0) = (10,-1,0).
    std::array<float, 12> mirrored{{-1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0}};
    near3(mat4_apply(mesh_vertex_transform(poses[0].world, b.pivot, mirrored), {{4, 0, 0}}), 10, -1, 0,
          "mirrored mesh vertex");
}

void test_ids_cycles_unknown()
{
    Keyframer kf;
    // No NODE_ID: ids are sequence numbers.  Node 2 names parent 0.
    kf.nodes = {node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "P", -1, 0xFFFF),
                node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "Q", -1, 0xFFFF),
                node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "R", -1, 0)};
    KeyframerTree seq(kf);
    t3::check_eq(seq.node_id(2), 2u, "fallback id is the sequence number");
    t3::check_eq(seq.parent(2), 0, "parent by sequence number");
    t3::check(seq.warnings().empty(), "no warnings");

    // X (5) -> Y (6) -> X: a cycle; X comes first in the file and goes to the root.
    // Z names parent 99 (unknown); W names itself.
    kf.nodes = {node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "X", 5, 6), node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "Y", 6, 5),
                node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "Z", 7, 99), node(LIB3DSC_CHUNK_OBJECT_NODE_TAG, "W", 8, 8)};
    kf.nodes[1].tracks = {track(LIB3DSC_CHUNK_POS_TRACK_TAG, {key(0, 3, 0, 0)})};
    KeyframerTree bad(kf);
    t3::check_eq(bad.parent(0), -1, "cycle: X to the root");
    t3::check_eq(bad.parent(1), 0, "cycle: Y stays under X");
    t3::check_eq(bad.parent(2), -1, "unknown parent: Z to the root");
    t3::check_eq(bad.parent(3), -1, "self parent: W to the root");
    t3::check_eq(bad.warnings().size(), 3u, "three warnings");
    for (const std::string &w : bad.warnings())
        std::printf("  warning: %s\n", w.c_str());
    t3::check_eq(bad.roots().size(), 3u, "three roots");
    near3(mat4_apply(bad.evaluate(0)[1].world, {{0, 0, 0}}), 3, 0, 0, "Y placed under the root X");
}

void test_current_frame()
{
    Keyframer kf;
    kf.has_segment = kf.has_current_frame = true;
    struct Case {
        uint32_t end, raw;
        bool ticks;
        double frame;
    } cases[] = {
        {100, 16000, true, 100},   // 16000 = 100 * 160, past the end
        {300, 640, true, 4},       // 640 = 4 * 160
        {200, 150, false, 150},    // inside the segment: frames
        {100, 100, false, 100},    // the end itself: frames
        {100, 250, false, 250},    // past the end but no multiple of 160
    };
    for (const Case &c : cases) {
        kf.segment_end = c.end;
        kf.current_frame_raw = c.raw;
        std::string what = "current frame " + std::to_string(c.raw) + " of 0.." + std::to_string(c.end);
        t3::check_eq(kf.current_frame_in_ticks(), c.ticks, what + " in ticks");
        near(kf.current_frame(), c.frame, what);
    }
}

void test_from_core()
{
    lib3dsc_key k{};
    k.frame = 7;
    k.spline_flags = LIB3DSC_KEY_EASE_TO;
    k.ease_to = 0.25f;
    k.value[0] = 1.5f;
    k.value[3] = -2;
    k.morph_name = "Box01";
    Key key = Key::from_core(k);
    t3::check(key.frame == 7 && key.spline_flags == LIB3DSC_KEY_EASE_TO && key.ease_to == 0.25f &&
                  key.value[0] == 1.5f && key.value[3] == -2 && key.morph_name == "Box01",
              "Key::from_core copies every field");
}

}  // namespace

int main()
{
    test_one_key_and_empty();
    test_two_keys();
    test_tcb_extremes();
    test_ease();
    test_loop_repeat();
    test_rotation_accumulation();
    test_hide_and_morph();
    test_tree_and_placement();
    test_ids_cycles_unknown();
    test_current_frame();
    test_from_core();
    return tk_finish("test_keyframer");
}
