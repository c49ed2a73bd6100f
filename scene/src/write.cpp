// SPDX-License-Identifier: BSD-3-Clause
// write_scene: the model walked into the core's writer (the contract is in
// write.hpp; how forms are kept, in chunk.hpp).
#include "lib3dsc/write.hpp"
#include "lib3dsc/names.hpp"

#include "builder.hpp"
#include "values.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <ostream>

namespace lib3dsc {

namespace {

using namespace detail;

constexpr uint32_t kBatch = 4096;   // elements per write_array call

struct Failure {};   // the core's writer failed: its error says why

// Which ids of one container were written already.
class Done {
public:
    bool take(uint16_t id)
    {
        if (std::find(ids_.begin(), ids_.end(), id) != ids_.end())
            return false;
        ids_.push_back(id);
        return true;
    }

private:
    std::vector<uint16_t> ids_;
};

bool in_range(uint16_t id, uint16_t first, uint16_t last)
{
    return id >= first && id <= last;
}

// One colour or percentage to write into a holder.
struct Value {
    bool color = true;
    Rgb rgb{{0, 0, 0}};
    float fraction = 0;
    // what a read gives when the holder has none (a light: white; a map's amount: 1)
    Rgb default_rgb{{0, 0, 0}};
    float default_fraction = 0;
    bool at_default() const { return color ? rgb == default_rgb : fraction == default_fraction; }
};

// The values to write into a holder a read kept (stored) or a new one.  A
// read holder without a value chunk (none stored, or its fields cut off)
// gains none while its value is what such a read gives: otherwise its file
// would read back with a value, and not write the same bytes again.
std::vector<Value> held(const Value &v, const HolderForm &h, bool stored)
{
    if (stored && h.values.empty() && v.at_default())
        return {};
    return {v};
}

// A mesh as the core's splitter takes it; the vectors hold what `in` points at.
struct CoreMesh {
    std::vector<uint32_t> corners;
    std::vector<uint16_t> flags, mats;
    std::vector<const char *> names;
    lib3dsc_mesh in{};
    std::vector<uint32_t> scratch;
};

void core_mesh(const Mesh &m, const std::vector<Material> &materials, CoreMesh &c)
{
    const bool wide = m.wide_corners.size() == m.faces.size() * 3;
    for (const Face &f : m.faces) {
        if (!wide)
            c.corners.insert(c.corners.end(), {f.a, f.b, f.c});
        c.flags.push_back(f.flags);
    }
    for (const Material &mat : materials)
        c.names.push_back(mat.name.c_str());
    for (int32_t g : m.face_material)
        c.mats.push_back(g < 0 ? uint16_t(LIB3DSC_NO_MATERIAL) : uint16_t(g));
    lib3dsc_mesh &in = c.in;
    in.name = m.name.c_str();
    in.vertex_count = uint32_t(m.vertex_count());
    in.vertices = m.points.data();
    in.uvs = m.uvs.size() == m.points.size() / 3 * 2 && !m.uvs.empty() ? m.uvs.data() : nullptr;
    in.face_count = uint32_t(m.face_count());
    in.faces = wide ? m.wide_corners.data() : c.corners.data();
    in.face_flags = c.flags.data();
    in.smoothing = m.has_smoothing ? m.smoothing.data() : nullptr;
    in.face_materials = c.mats.data();
    in.material_names = c.names.data();
    in.material_count = uint32_t(c.names.size());
    in.matrix = m.has_matrix ? m.matrix.data() : nullptr;
    c.scratch.resize((lib3dsc_mesh_scratch_size(&in) + 3) / 4 + 1);
}

bool is_split(const Mesh &m)
{
    return m.vertex_count() > 0xFFFF || m.face_count() > 0xFFFF || !m.wide_corners.empty();
}

// The object names a mesh is written as: its own, or its parts' (the core's
// split and part names), so the nodes that name it can name its parts.
std::vector<std::string> written_names(const Mesh &m, const std::vector<Material> &materials)
{
    if (!is_split(m))
        return {m.name};
    CoreMesh c;
    core_mesh(m, materials, c);
    const uint32_t n = lib3dsc_mesh_part_count(&c.in, c.scratch.data(), c.scratch.size() * 4);
    std::vector<std::string> out;
    char name[LIB3DSC_WRITER_STRING_MAX + 1];
    for (uint32_t k = 1; k == 1 || k <= n; ++k) {   // a mesh the core refuses: the writer reports it
        lib3dsc_mesh_part_name(name, m.name.c_str(), k);
        out.push_back(name);
    }
    return out;
}

class Emitter {
public:
    // counting: no core writer, only the chunks that take a planned length are counted.
    Emitter(lib3dsc_writer *w, const Scene &s, const WriteOptions &opt) : w_(w), s_(s), opt_(opt) {}
    uint32_t planned() const { return planned_; }

    void scene();

private:
    void check(lib3dsc_status st)
    {
        if (st != LIB3DSC_OK)
            throw Failure();
    }
    void begin(uint16_t id, const lib3dsc_value *v = nullptr)
    {
        ++planned_;
        open_.push_back(id);
        if (!w_)
            return;
        check(lib3dsc_write_begin(w_, id, LIB3DSC_LENGTH_PATCH));
        if (v)
            check(lib3dsc_write_value(w_, v));
    }
    void end()
    {
        open_.pop_back();
        if (w_)
            check(lib3dsc_write_end(w_));
    }
    void leaf(uint16_t id, const lib3dsc_value *v = nullptr)
    {
        if (w_)
            check(lib3dsc_write_chunk(w_, id, v));
    }
    void leaf_f32(uint16_t id, float f)
    {
        lib3dsc_value v{};
        v.f32 = f;
        leaf(id, &v);
    }
    void leaf_u16(uint16_t id, uint16_t x)
    {
        lib3dsc_value v{};
        v.u16 = x;
        leaf(id, &v);
    }
    void leaf_u32(uint16_t id, uint32_t x)
    {
        lib3dsc_value v{};
        v.u32 = x;
        leaf(id, &v);
    }
    void leaf_str(uint16_t id, const std::string &s)
    {
        lib3dsc_value v{};
        v.str = s.c_str();
        leaf(id, &v);
    }
    void leaf_rgb24(uint16_t id, const std::array<uint8_t, 3> &c)
    {
        lib3dsc_value v{};
        std::copy(c.begin(), c.end(), v.color_24);
        leaf(id, &v);
    }
    // Elements [0, count) of an open array chunk, `per` words of T each.
    template <class T>
    void elements(const T *data, uint32_t count, uint32_t per)
    {
        if (!w_)
            return;
        for (uint32_t first = 0; first < count; first += kBatch) {
            lib3dsc_array a{};
            a.first = first;
            a.count = std::min(kBatch, count - first);
            a.total = count;
            const T *p = data + size_t(first) * per;
            std::memcpy(&a.data, &p, sizeof p);
            check(lib3dsc_write_array(w_, &a));
        }
    }
    void keys(const std::vector<Key> &ks)
    {
        if (!w_)
            return;
        std::vector<lib3dsc_key> batch;
        for (size_t first = 0; first < ks.size(); first += kBatch) {
            batch.clear();
            for (size_t i = first; i < ks.size() && i < first + kBatch; ++i)
                batch.push_back(ks[i].to_core());
            lib3dsc_array a{};
            a.first = uint32_t(first);
            a.count = uint32_t(batch.size());
            a.total = uint32_t(ks.size());
            a.data.keys = batch.data();
            check(lib3dsc_write_array(w_, &a));
        }
    }

    // A flag chunk, written when set; a float chunk, when stored or off its
    // default; a string chunk, when stored or not empty; each once.
    bool string_item(uint16_t c, const std::string &text, bool stored, Done &done)
    {
        if ((!stored && text.empty()) || !done.take(c))
            return false;
        leaf_str(c, text);
        return true;
    }
    bool flag_item(uint16_t c, bool on, Done &done)
    {
        if (!on || !done.take(c))
            return false;
        leaf(c);
        return true;
    }
    bool float_item(uint16_t c, float x, float def, bool stored, Done &done)
    {
        if ((!stored && x == def) || !done.take(c))
            return false;
        leaf_f32(c, x);
        return true;
    }

    void chunk(const Chunk &k);
    void value(const Value &v, const ValueForm *form);
    bool follows_value(const Chunk &k, const HolderForm *h, const std::vector<Value> *values);
    // A container's sub-chunks: the stored order (value slots, then the
    // model's items, then the kept Chunks), then what is left.
    template <class Item>
    void walk(const ChunkForm &f, const std::vector<uint16_t> &canonical, Item item,
              const HolderForm *h = nullptr, const std::vector<Value> *values = nullptr);

    void root();
    void mdata();
    bool mdata_item(uint16_t id, bool stored, Done &done);
    void material(const Material &m);
    void holder(uint16_t id, const HolderForm &h, const Value &v, bool stored);
    void setting(uint16_t id, const lib3dsc_value &v, const ChunkForm &f, const HolderForm *h,
                 const std::vector<Value> &values, uint16_t flag_id, bool flag_on);
    void map(const MapInfo &m, bool stored);
    void objects_in_order();
    void object(const std::string &name, bool hidden, const ObjectFlags &flags, const ChunkForm &form,
                uint16_t body, const std::function<void()> &write_body);
    void mesh(const Mesh &m);
    void big_mesh(const Mesh &m);
    void faces(const Mesh &m);
    void light(const Light &l);
    bool light_item(const Light &l, uint16_t id, bool stored, Done &done);
    void camera(const Camera &c);
    void keyframer();
    void node_and_parts(const KeyframerNode &n);
    void node(const KeyframerNode &n);
    void track(const Track &t);

    lib3dsc_writer *w_;
    const Scene &s_;
    const WriteOptions &opt_;
    uint32_t planned_ = 0;
    std::vector<uint16_t> open_;   // ids of the chunks begun and not ended
    // Objects in the order MDATA writes them, and the next one due.
    struct ObjectRef {
        uint32_t position;
        int kind;       // 0 mesh, 1 light, 2 camera, 3 other
        size_t index;
    };
    std::vector<ObjectRef> objects_;
    size_t next_object_ = 0, next_material_ = 0, next_node_ = 0;
    // Split meshes' names and their parts' names, found at the first object node.
    bool parts_known_ = false;
    std::vector<std::pair<std::string, std::vector<std::string>>> parts_;
    int32_t next_id_ = 0;
};

void Emitter::chunk(const Chunk &k)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(k.id);
    const bool typed = info && lib3dsc_chunk_allowed_in(k.id, open_.empty() ? 0 : open_.back());
    const bool has_fields = typed && info->layout != LIB3DSC_LAYOUT_CONTAINER && info->layout != LIB3DSC_LAYOUT_FLAG &&
                            info->layout != LIB3DSC_LAYOUT_OPAQUE;
    if (has_fields && !k.has_value)
        return;   // its fields never arrived (a damaged file): nothing to write
    lib3dsc_value v = k.value;
    uint16_t id = k.id;
    if (has_fields) {
        std::vector<const char **> slots = string_members(id, v);
        for (size_t i = 0; i < slots.size(); ++i)
            *slots[i] = i < k.strings.size() ? k.strings[i].c_str() : "";
        if (uint32_t *count = element_count_member(id, v))
            *count = k.element_count;
        if (id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE) {   // the writer takes the standard form only
            id = LIB3DSC_CHUNK_FLOAT_PERCENTAGE;
            v.f32 = float(k.value.f64);
        }
    }
    begin(id, has_fields ? &v : nullptr);
    if (has_fields && !k.keys.empty())
        keys(k.keys);
    else if (has_fields && k.element_count)
        elements(k.elements.data(), k.element_count, uint32_t(element_bytes(id)));
    if (!k.raw.empty() && w_)
        check(lib3dsc_write_raw(w_, k.raw.data(), k.raw.size()));
    for (const Chunk &c : k.children)
        chunk(c);
    end();
}

// A colour chunk beside a holder's edited colour that held the same colour
// (writers store the linear form equal to the edited one) takes the new
// colour, in its own form; written here, true.
bool Emitter::follows_value(const Chunk &k, const HolderForm *h, const std::vector<Value> *values)
{
    if (!h || !values || values->size() != 1 || h->values.size() != 1 || !(*values)[0].color ||
        !k.has_value || !is_color_chunk(k.id))
        return false;
    const ValueForm &vf = h->values[0];
    lib3dsc_value was{};
    for (int c = 0; c < 3; ++c) {
        was.color_f[c] = float(vf.stored[c]);
        was.color_24[c] = uint8_t(vf.stored[c]);
    }
    const Rgb stored = is_float_color(vf.chunk_id) ? Rgb{{was.color_f[0], was.color_f[1], was.color_f[2]}}
                                                   : Rgb{{was.color_24[0] / 255.0f, was.color_24[1] / 255.0f,
                                                          was.color_24[2] / 255.0f}};
    if ((*values)[0].rgb == stored || to_rgb(k.id, k.value) != stored)
        return false;
    ValueForm own;
    own.chunk_id = k.id;
    own.stored = stored_value(k.id, k.value);
    value((*values)[0], &own);
    return true;
}

template <class Item>
void Emitter::walk(const ChunkForm &f, const std::vector<uint16_t> &canonical, Item item, const HolderForm *h,
                   const std::vector<Value> *values)
{
    std::vector<bool> value_done(values ? values->size() : 0, false);
    size_t extra = 0;
    for (size_t i = 0; i < f.order.size(); ++i) {
        const uint16_t id = f.order[i];
        bool slot = false;
        if (h && values)
            for (size_t n = 0; n < h->values.size() && n < values->size(); ++n)
                if (h->values[n].slot == i && !value_done[n]) {
                    value((*values)[n], &h->values[n]);
                    value_done[n] = slot = true;
                }
        if (slot || item(id, true))
            continue;
        if (extra < f.extras.size() && f.extras[extra].id == id) {
            const Chunk &k = f.extras[extra++];
            if (!follows_value(k, h, values))
                chunk(k);
        }
    }
    // A value the holder did not store: a new holder's, or one set since (a read
    // holder without a value chunk leaves the model's value at 0).
    for (size_t n = 0; n < value_done.size(); ++n) {
        const Value &v = (*values)[n];
        if (!value_done[n] && (f.order.empty() || n < h->values.size() || !v.at_default()))
            value(v, n < h->values.size() ? &h->values[n] : nullptr);
    }
    for (uint16_t id : canonical)
        while (item(id, false)) {
        }
    while (extra < f.extras.size())
        chunk(f.extras[extra++]);
}

// A colour or percentage in the form it was read from while it still reads
// as the model's value; new ones as COLOR_F or FLOAT_PERCENTAGE 0..1.
void Emitter::value(const Value &v, const ValueForm *form)
{
    lib3dsc_value out{};
    uint16_t id = form && form->chunk_id ? form->chunk_id
                : v.color ? uint16_t(LIB3DSC_CHUNK_COLOR_F) : uint16_t(LIB3DSC_CHUNK_FLOAT_PERCENTAGE);
    if (v.color && !is_color_chunk(id))
        id = LIB3DSC_CHUNK_COLOR_F;
    if (!v.color && !is_percent_chunk(id))
        id = LIB3DSC_CHUNK_FLOAT_PERCENTAGE;
    const bool same_form = form && form->chunk_id == id;
    if (v.color && is_float_color(id)) {
        std::copy(v.rgb.begin(), v.rgb.end(), out.color_f);
    } else if (v.color) {
        for (int c = 0; c < 3; ++c) {
            bool kept = same_form && float(form->stored[c]) / 255.0f == v.rgb[c];
            double x = std::round(std::min(1.0f, std::max(0.0f, v.rgb[c])) * 255.0);
            out.color_24[c] = uint8_t(kept ? form->stored[c] : x);
        }
    } else if (id == LIB3DSC_CHUNK_INT_PERCENTAGE) {
        bool kept = same_form && percent_fraction(id, form->stored[0]) == v.fraction;
        out.u16 = uint16_t(kept ? form->stored[0] : std::round(std::min(655.35f, std::max(0.0f, v.fraction)) * 100.0));
    } else {
        // DOUBLE_PERCENTAGE is not written (the writer refuses it): FLOAT instead
        double stored = form ? form->stored[0] : 0.0;
        bool kept = form && is_percent_chunk(form->chunk_id) && form->chunk_id != LIB3DSC_CHUNK_INT_PERCENTAGE &&
                    percent_fraction(LIB3DSC_CHUNK_FLOAT_PERCENTAGE, float(stored)) == v.fraction;
        id = LIB3DSC_CHUNK_FLOAT_PERCENTAGE;
        out.f32 = kept ? float(stored) : stored > 1.0 ? v.fraction * 100.0f : v.fraction;
    }
    leaf(id, &out);
}

void Emitter::scene()
{
    for (size_t i = 0; i < s_.meshes.size(); ++i)
        objects_.push_back({s_.meshes[i].stored.position, 0, i});
    for (size_t i = 0; i < s_.lights.size(); ++i)
        objects_.push_back({s_.lights[i].stored.position, 1, i});
    for (size_t i = 0; i < s_.cameras.size(); ++i)
        objects_.push_back({s_.cameras[i].stored.position, 2, i});
    for (size_t i = 0; i < s_.other_objects.size(); ++i)
        objects_.push_back({s_.other_objects[i].position, 3, i});
    std::stable_sort(objects_.begin(), objects_.end(),
                     [](const ObjectRef &a, const ObjectRef &b) { return a.position < b.position; });
    root();
}

void Emitter::root()
{
    const uint16_t id = s_.root == RootKind::project ? uint16_t(LIB3DSC_CHUNK_CMAGIC)
                      : s_.root == RootKind::library ? uint16_t(LIB3DSC_CHUNK_MLIBMAGIC)
                      : uint16_t(LIB3DSC_CHUNK_M3DMAGIC);
    const bool library = id == LIB3DSC_CHUNK_MLIBMAGIC;
    const Keyframer &kf = s_.keyframer;
    begin(id);
    Done done;
    auto item = [&](uint16_t c, bool stored) {
        switch (c) {
        case LIB3DSC_CHUNK_M3D_VERSION:   // a .3ds root's only (a project's is kept as a Chunk)
            if (id != LIB3DSC_CHUNK_M3DMAGIC || !done.take(c) || (!stored && !s_.version))
                return false;
            leaf_u32(c, s_.version);
            return true;
        case LIB3DSC_CHUNK_MDATA:
            if (library || (!stored && !s_.stored.root.order.empty() && s_.stored.mdata.order.empty() &&
                            objects_.empty() && s_.materials.empty()) ||
                !done.take(c))
                return false;
            mdata();
            return true;
        case LIB3DSC_CHUNK_KFDATA:
            if (library || !done.take(c) ||
                (!stored && kf.nodes.empty() && !kf.has_segment && !kf.has_header && !kf.has_current_frame))
                return false;
            keyframer();
            return true;
        default:
            if (library)
                return mdata_item(c, stored, done);
            return false;
        }
    };
    walk(s_.stored.root, library ? std::vector<uint16_t>{LIB3DSC_CHUNK_MESH_VERSION, LIB3DSC_CHUNK_MAT_ENTRY}
                                 : std::vector<uint16_t>{LIB3DSC_CHUNK_M3D_VERSION, LIB3DSC_CHUNK_MDATA,
                                                         LIB3DSC_CHUNK_KFDATA},
         item);
    end();
}

void Emitter::mdata()
{
    begin(LIB3DSC_CHUNK_MDATA);
    Done done;
    static const std::vector<uint16_t> canonical = {
        LIB3DSC_CHUNK_MESH_VERSION, LIB3DSC_CHUNK_MASTER_SCALE, LIB3DSC_CHUNK_LO_SHADOW_BIAS,
        LIB3DSC_CHUNK_HI_SHADOW_BIAS, LIB3DSC_CHUNK_SHADOW_MAP_SIZE, LIB3DSC_CHUNK_SHADOW_SAMPLES,
        LIB3DSC_CHUNK_SHADOW_RANGE, LIB3DSC_CHUNK_SHADOW_FILTER, LIB3DSC_CHUNK_RAY_BIAS, LIB3DSC_CHUNK_RAYSHADE,
        LIB3DSC_CHUNK_O_CONSTS, LIB3DSC_CHUNK_AMBIENT_LIGHT, LIB3DSC_CHUNK_BIT_MAP, LIB3DSC_CHUNK_USE_BIT_MAP,
        LIB3DSC_CHUNK_SOLID_BGND, LIB3DSC_CHUNK_USE_SOLID_BGND, LIB3DSC_CHUNK_V_GRADIENT,
        LIB3DSC_CHUNK_USE_V_GRADIENT, LIB3DSC_CHUNK_FOG, LIB3DSC_CHUNK_USE_FOG, LIB3DSC_CHUNK_LAYER_FOG,
        LIB3DSC_CHUNK_USE_LAYER_FOG, LIB3DSC_CHUNK_DISTANCE_CUE, LIB3DSC_CHUNK_USE_DISTANCE_CUE,
        LIB3DSC_CHUNK_MAT_ENTRY, LIB3DSC_CHUNK_NAMED_OBJECT};
    walk(s_.stored.mdata, canonical, [&](uint16_t c, bool stored) { return mdata_item(c, stored, done); });
    end();
}

bool Emitter::mdata_item(uint16_t c, bool stored, Done &done)
{
    const Background &bg = s_.background;
    const Atmosphere &at = s_.atmosphere;
    const ShadowSettings &sh = s_.shadows;
    auto flag = [&](bool on) { return flag_item(c, on, done); };
    auto f32 = [&](float x, float def) { return float_item(c, x, def, stored, done); };
    switch (c) {
    case LIB3DSC_CHUNK_MESH_VERSION:
        if ((!stored && !s_.mesh_version) || !done.take(c))
            return false;
        leaf_u32(c, s_.mesh_version);
        return true;
    case LIB3DSC_CHUNK_MASTER_SCALE: return f32(s_.master_scale, 1.0f);
    case LIB3DSC_CHUNK_LO_SHADOW_BIAS: return f32(sh.low_bias, 0);
    case LIB3DSC_CHUNK_HI_SHADOW_BIAS: return f32(sh.high_bias, 0);
    case LIB3DSC_CHUNK_SHADOW_FILTER: return f32(sh.filter, 0);
    case LIB3DSC_CHUNK_RAY_BIAS: return f32(sh.ray_bias, 0);
    case LIB3DSC_CHUNK_SHADOW_MAP_SIZE: case LIB3DSC_CHUNK_SHADOW_SAMPLES: {
        uint16_t x = c == LIB3DSC_CHUNK_SHADOW_MAP_SIZE ? sh.map_size : sh.samples;
        if ((!stored && !x) || !done.take(c))
            return false;
        leaf_u16(c, x);
        return true;
    }
    case LIB3DSC_CHUNK_SHADOW_RANGE:
        if ((!stored && !sh.range) || !done.take(c))
            return false;
        leaf_u32(c, sh.range);
        return true;
    case LIB3DSC_CHUNK_RAYSHADE: return flag(sh.ray_shade);
    case LIB3DSC_CHUNK_O_CONSTS: {
        if (!s_.has_o_consts || !done.take(c))
            return false;
        lib3dsc_value v{};
        std::copy(s_.o_consts.begin(), s_.o_consts.end(), v.vec);
        leaf(c, &v);
        return true;
    }
    case LIB3DSC_CHUNK_AMBIENT_LIGHT:
        if (!s_.has_ambient || !done.take(c))
            return false;
        holder(c, s_.stored.ambient, Value{true, s_.ambient, 0}, stored);
        return true;
    case LIB3DSC_CHUNK_BIT_MAP: return string_item(c, bg.bitmap, stored, done);
    case LIB3DSC_CHUNK_USE_BIT_MAP: return flag(bg.use_bitmap);
    case LIB3DSC_CHUNK_SOLID_BGND:
        if (!bg.has_solid || !done.take(c))
            return false;
        holder(c, s_.stored.solid, Value{true, bg.solid, 0}, stored);
        return true;
    case LIB3DSC_CHUNK_USE_SOLID_BGND: return flag(bg.use_solid);
    case LIB3DSC_CHUNK_V_GRADIENT: {
        if (!bg.has_gradient || !done.take(c))
            return false;
        lib3dsc_value v{};
        v.gradient = bg.gradient_position;
        std::vector<Value> values;
        for (const Rgb &rgb : bg.gradient)
            values.push_back(Value{true, rgb, 0});
        setting(c, v, s_.stored.gradient.chunks, &s_.stored.gradient, values, 0, false);
        return true;
    }
    case LIB3DSC_CHUNK_USE_V_GRADIENT: return flag(bg.use_gradient);
    case LIB3DSC_CHUNK_FOG: {
        if (!at.has_fog || !done.take(c))
            return false;
        lib3dsc_value v{};
        v.fog = {at.fog_near_plane, at.fog_near_density, at.fog_far_plane, at.fog_far_density};
        setting(c, v, s_.stored.fog.chunks, &s_.stored.fog, {Value{true, at.fog_color, 0}}, LIB3DSC_CHUNK_FOG_BGND,
                at.fog_background);
        return true;
    }
    case LIB3DSC_CHUNK_USE_FOG: return flag(at.use_fog);
    case LIB3DSC_CHUNK_LAYER_FOG: {
        if (!at.has_layer_fog || !done.take(c))
            return false;
        lib3dsc_value v{};
        v.layer_fog = {at.layer_near_y, at.layer_far_y, at.layer_density, at.layer_flags};
        setting(c, v, s_.stored.layer_fog.chunks, &s_.stored.layer_fog, {Value{true, at.layer_color, 0}}, 0, false);
        return true;
    }
    case LIB3DSC_CHUNK_USE_LAYER_FOG: return flag(at.use_layer_fog);
    case LIB3DSC_CHUNK_DISTANCE_CUE: {
        if (!at.has_distance_cue || !done.take(c))
            return false;
        lib3dsc_value v{};
        v.dcue = {at.cue_near_plane, at.cue_near_dim, at.cue_far_plane, at.cue_far_dim};
        setting(c, v, s_.stored.distance_cue, nullptr, {}, LIB3DSC_CHUNK_DCUE_BGND, at.cue_background);
        return true;
    }
    case LIB3DSC_CHUNK_USE_DISTANCE_CUE: return flag(at.use_distance_cue);
    case LIB3DSC_CHUNK_MAT_ENTRY:
        while (next_material_ < s_.materials.size() && !s_.materials[next_material_].defined)
            ++next_material_;
        if (next_material_ == s_.materials.size())
            return false;
        material(s_.materials[next_material_++]);
        return true;
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        if (next_object_ == objects_.size())
            return false;
        objects_in_order();
        return true;
    default:
        return false;
    }
}

// A settings chunk (gradient, fog, layered fog, distance cue): its fields, its
// colours, and its background flag (flag_id 0: none).
void Emitter::setting(uint16_t id, const lib3dsc_value &v, const ChunkForm &f, const HolderForm *h,
                      const std::vector<Value> &values, uint16_t flag_id, bool flag_on)
{
    begin(id, &v);
    Done done;
    walk(f, {flag_id}, [&](uint16_t c, bool) { return flag_id && c == flag_id && flag_item(c, flag_on, done); },
         h, &values);
    end();
}

// stored: the holder is one a read kept (in its container's order).
void Emitter::holder(uint16_t id, const HolderForm &h, const Value &v, bool stored)
{
    begin(id);
    std::vector<Value> values = held(v, h, stored);
    walk(h.chunks, {}, [](uint16_t, bool) { return false; }, &h, &values);
    end();
}

void Emitter::material(const Material &m)
{
    begin(LIB3DSC_CHUNK_MAT_ENTRY);
    const Material::Form &f = m.stored;
    const bool fresh = f.entry.order.empty();   // built, not read: 3D Studio's usual chunks
    Done done;
    size_t next_map = 0;
    struct Percent {
        uint16_t id;
        float value;
        const HolderForm *form;
        bool always;
    };
    const Percent percents[] = {
        {LIB3DSC_CHUNK_MAT_SHININESS, m.shininess, &f.shininess, true},
        {LIB3DSC_CHUNK_MAT_SHIN2PCT, m.shininess_strength, &f.shininess_strength, true},
        {LIB3DSC_CHUNK_MAT_SHIN3PCT, m.shininess_3, &f.shininess_3, false},
        {LIB3DSC_CHUNK_MAT_TRANSPARENCY, m.transparency, &f.transparency, true},
        {LIB3DSC_CHUNK_MAT_XPFALL, m.transparency_falloff, &f.transparency_falloff, false},
        {LIB3DSC_CHUNK_MAT_REFBLUR, m.reflection_blur, &f.reflection_blur, false},
        {LIB3DSC_CHUNK_MAT_SELF_ILPCT, m.self_illum, &f.self_illum, false},
    };
    const std::pair<uint16_t, bool> flags[] = {
        {LIB3DSC_CHUNK_MAT_TWO_SIDE, m.two_sided}, {LIB3DSC_CHUNK_MAT_SELF_ILLUM, m.self_illum_flag},
        {LIB3DSC_CHUNK_MAT_DECAL, m.decal}, {LIB3DSC_CHUNK_MAT_ADDITIVE, m.additive},
        {LIB3DSC_CHUNK_MAT_WIRE, m.wire}, {LIB3DSC_CHUNK_MAT_FACEMAP, m.face_map},
        {LIB3DSC_CHUNK_MAT_XPFALLIN, m.falloff_in}, {LIB3DSC_CHUNK_MAT_PHONGSOFT, m.soften},
        {LIB3DSC_CHUNK_MAT_WIREABS, m.wire_absolute}, {LIB3DSC_CHUNK_MAT_USE_XPFALL, m.use_falloff},
        {LIB3DSC_CHUNK_MAT_USE_REFBLUR, m.use_blur},
    };
    auto item = [&](uint16_t c, bool stored) {
        switch (c) {
        case LIB3DSC_CHUNK_MAT_NAME:
            if ((!stored && !fresh && m.name.empty()) || !done.take(c))
                return false;
            leaf_str(c, m.name);
            return true;
        case LIB3DSC_CHUNK_MAT_AMBIENT: case LIB3DSC_CHUNK_MAT_DIFFUSE: case LIB3DSC_CHUNK_MAT_SPECULAR: {
            const Rgb &rgb = c == LIB3DSC_CHUNK_MAT_AMBIENT ? m.ambient : c == LIB3DSC_CHUNK_MAT_DIFFUSE ? m.diffuse : m.specular;
            if ((!stored && !fresh && rgb == Rgb{{0, 0, 0}}) || !done.take(c))
                return false;
            holder(c, c == LIB3DSC_CHUNK_MAT_AMBIENT ? f.ambient : c == LIB3DSC_CHUNK_MAT_DIFFUSE ? f.diffuse : f.specular,
                   Value{true, rgb, 0}, stored);
            return true;
        }
        case LIB3DSC_CHUNK_MAT_WIRE_SIZE: return float_item(c, m.wire_size, 0, stored, done);
        case LIB3DSC_CHUNK_MAT_SHADING:
            if ((!stored && m.shading == 0) || !done.take(c))
                return false;
            leaf_u16(c, m.shading);
            return true;
        default:
            break;
        }
        for (const Percent &p : percents)
            if (p.id == c) {
                if ((!stored && !(p.always && fresh) && p.value == 0) || !done.take(c))
                    return false;
                holder(c, *p.form, Value{false, {{0, 0, 0}}, p.value}, stored);
                return true;
            }
        for (const auto &fl : flags)
            if (fl.first == c)
                return flag_item(c, fl.second, done);
        if (map_kind_name(c) && next_map < m.maps.size()) {
            map(m.maps[next_map++], stored);
            return true;
        }
        return false;
    };
    std::vector<uint16_t> canonical = {LIB3DSC_CHUNK_MAT_NAME, LIB3DSC_CHUNK_MAT_AMBIENT, LIB3DSC_CHUNK_MAT_DIFFUSE,
                                       LIB3DSC_CHUNK_MAT_SPECULAR};
    for (const Percent &p : percents)
        canonical.push_back(p.id);
    canonical.push_back(LIB3DSC_CHUNK_MAT_SHADING);
    for (const auto &fl : flags)
        canonical.push_back(fl.first);
    canonical.push_back(LIB3DSC_CHUNK_MAT_WIRE_SIZE);
    canonical.push_back(LIB3DSC_CHUNK_MAT_TEXMAP);
    walk(f.entry, canonical, item);
    end();
}

// stored: as for holder(); a read map block gains no name nor amount it lacked.
void Emitter::map(const MapInfo &m, bool stored_block)
{
    begin(m.chunk_id);
    Done done;
    auto tint = [&](uint16_t c, const std::array<uint8_t, 3> &t, bool stored) {
        if ((!stored && t[0] == 0 && t[1] == 0 && t[2] == 0) || !done.take(c))
            return false;
        leaf_rgb24(c, t);
        return true;
    };
    auto item = [&](uint16_t c, bool stored) {
        switch (c) {
        case LIB3DSC_CHUNK_MAT_MAPNAME:
            if ((!stored && (stored_block || !m.stored.chunks.order.empty()) && m.file_name.empty()) ||
                !done.take(c))
                return false;
            leaf_str(c, opt_.dos_texture_names ? dos_file_name(m.file_name) : m.file_name);
            return true;
        case LIB3DSC_CHUNK_MAT_MAP_TILING:
            if ((!stored && m.tiling == 0) || !done.take(c))
                return false;
            leaf_u16(c, m.tiling);
            return true;
        case LIB3DSC_CHUNK_MAT_MAP_TEXBLUR: return float_item(c, m.blur, 0, stored, done);
        case LIB3DSC_CHUNK_MAT_MAP_USCALE: return float_item(c, m.u_scale, 1, stored, done);
        case LIB3DSC_CHUNK_MAT_MAP_VSCALE: return float_item(c, m.v_scale, 1, stored, done);
        case LIB3DSC_CHUNK_MAT_MAP_UOFFSET: return float_item(c, m.u_offset, 0, stored, done);
        case LIB3DSC_CHUNK_MAT_MAP_VOFFSET: return float_item(c, m.v_offset, 0, stored, done);
        case LIB3DSC_CHUNK_MAT_MAP_ANG: return float_item(c, m.rotation, 0, stored, done);
        case LIB3DSC_CHUNK_MAT_MAP_COL1: return tint(c, m.tint_1, stored);
        case LIB3DSC_CHUNK_MAT_MAP_COL2: return tint(c, m.tint_2, stored);
        case LIB3DSC_CHUNK_MAT_MAP_RCOL: return tint(c, m.red_tint, stored);
        case LIB3DSC_CHUNK_MAT_MAP_GCOL: return tint(c, m.green_tint, stored);
        case LIB3DSC_CHUNK_MAT_MAP_BCOL: return tint(c, m.blue_tint, stored);
        default: return false;
        }
    };
    std::vector<Value> values = held(Value{false, {{0, 0, 0}}, m.amount, {{0, 0, 0}}, 1.0f}, m.stored, stored_block);
    walk(m.stored.chunks,
         {LIB3DSC_CHUNK_MAT_MAPNAME, LIB3DSC_CHUNK_MAT_MAP_TILING, LIB3DSC_CHUNK_MAT_MAP_TEXBLUR,
          LIB3DSC_CHUNK_MAT_MAP_USCALE, LIB3DSC_CHUNK_MAT_MAP_VSCALE, LIB3DSC_CHUNK_MAT_MAP_UOFFSET,
          LIB3DSC_CHUNK_MAT_MAP_VOFFSET, LIB3DSC_CHUNK_MAT_MAP_ANG, LIB3DSC_CHUNK_MAT_MAP_COL1,
          LIB3DSC_CHUNK_MAT_MAP_COL2, LIB3DSC_CHUNK_MAT_MAP_RCOL, LIB3DSC_CHUNK_MAT_MAP_GCOL,
          LIB3DSC_CHUNK_MAT_MAP_BCOL},
         item, &m.stored, &values);
    end();
}

void Emitter::objects_in_order()
{
    const ObjectRef &r = objects_[next_object_++];
    switch (r.kind) {
    case 0: {
        const Mesh &m = s_.meshes[r.index];
        if (is_split(m))
            big_mesh(m);
        else
            object(m.name, m.hidden, m.object, m.stored.object, LIB3DSC_CHUNK_N_TRI_OBJECT, [&] { mesh(m); });
        break;
    }
    case 1: {
        const Light &l = s_.lights[r.index];
        object(l.name, l.hidden, l.object, l.stored.object, LIB3DSC_CHUNK_N_DIRECT_LIGHT, [&] { light(l); });
        break;
    }
    case 2: {
        const Camera &c = s_.cameras[r.index];
        object(c.name, c.hidden, c.object, c.stored.object, LIB3DSC_CHUNK_N_CAMERA, [&] { camera(c); });
        break;
    }
    default: chunk(s_.other_objects[r.index].chunk); break;
    }
}

void Emitter::object(const std::string &name, bool hidden, const ObjectFlags &flags, const ChunkForm &form,
                     uint16_t body, const std::function<void()> &write_body)
{
    lib3dsc_value v{};
    v.str = name.c_str();
    begin(LIB3DSC_CHUNK_NAMED_OBJECT, &v);
    const std::pair<uint16_t, bool> bits[] = {
        {LIB3DSC_CHUNK_OBJ_HIDDEN, hidden}, {LIB3DSC_CHUNK_OBJ_VIS_LOFTER, flags.lofter_visible},
        {LIB3DSC_CHUNK_OBJ_DOESNT_CAST, flags.no_cast}, {LIB3DSC_CHUNK_OBJ_MATTE, flags.matte},
        {LIB3DSC_CHUNK_OBJ_FAST, flags.fast}, {LIB3DSC_CHUNK_OBJ_PROCEDURAL, flags.procedural},
        {LIB3DSC_CHUNK_OBJ_FROZEN, flags.frozen}, {LIB3DSC_CHUNK_OBJ_DONT_RCVSHADOW, flags.no_receive},
    };
    Done done;
    auto item = [&](uint16_t c, bool) {
        if (c == body) {
            if (!done.take(c))
                return false;
            write_body();
            return true;
        }
        for (const auto &b : bits)
            if (b.first == c && b.second && done.take(c)) {
                leaf(c);
                return true;
            }
        return false;
    };
    std::vector<uint16_t> canonical;
    for (const auto &b : bits)
        canonical.push_back(b.first);
    canonical.push_back(body);
    walk(form, canonical, item);
    end();
}

void Emitter::mesh(const Mesh &m)
{
    begin(LIB3DSC_CHUNK_N_TRI_OBJECT);
    Done done;
    const uint32_t nv = uint32_t(m.vertex_count());
    auto item = [&](uint16_t c, bool stored) {
        lib3dsc_value v{};
        switch (c) {
        case LIB3DSC_CHUNK_POINT_ARRAY:
            if (!done.take(c))
                return false;
            v.count = nv;
            begin(c, &v);
            elements(m.points.data(), nv, 3);
            end();
            return true;
        case LIB3DSC_CHUNK_POINT_FLAG_ARRAY:
            if (m.point_flags.empty() || !done.take(c))
                return false;
            v.count = uint32_t(m.point_flags.size());
            begin(c, &v);
            elements(m.point_flags.data(), v.count, 1);
            end();
            return true;
        case LIB3DSC_CHUNK_TEX_VERTS:
            if ((m.uvs.empty() && !(stored && nv == 0)) || !done.take(c))
                return false;
            v.count = uint32_t(m.uvs.size() / 2);
            begin(c, &v);
            elements(m.uvs.data(), v.count, 2);
            end();
            return true;
        case LIB3DSC_CHUNK_MESH_MATRIX:
            if (!m.has_matrix || !done.take(c))
                return false;
            std::copy(m.matrix.begin(), m.matrix.end(), v.matrix);
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_MESH_COLOR:
            if (!m.has_color || !done.take(c))
                return false;
            v.u8 = m.color;
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_FACE_ARRAY:
            if ((m.faces.empty() && !stored) || !done.take(c))
                return false;
            faces(m);
            return true;
        default:
            return false;
        }
    };
    walk(m.stored.mesh,
         {LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_CHUNK_POINT_FLAG_ARRAY, LIB3DSC_CHUNK_TEX_VERTS,
          LIB3DSC_CHUNK_MESH_MATRIX, LIB3DSC_CHUNK_MESH_COLOR, LIB3DSC_CHUNK_FACE_ARRAY},
         item);
    end();
}

void Emitter::faces(const Mesh &m)
{
    const uint32_t nf = uint32_t(m.face_count());
    lib3dsc_value v{};
    v.count = nf;
    begin(LIB3DSC_CHUNK_FACE_ARRAY, &v);
    elements(m.faces.empty() ? nullptr : &m.faces[0].a, nf, 4);
    // Materials in the order of the stored lists, then the others by first use.
    std::vector<int32_t> order;
    for (int32_t g : m.stored.groups)
        if (std::find(order.begin(), order.end(), g) == order.end())
            order.push_back(g);
    const size_t stored_groups = order.size();
    int32_t last = -1;   // faces come in runs of one material: look each run up once
    for (int32_t g : m.face_material)
        if (g >= 0 && g != last) {
            last = g;
            if (std::find(order.begin(), order.end(), g) == order.end())
                order.push_back(g);
        }
    // Lists kept as stored (irregular ones) are written so while they still give face_material.
    const auto &kept = m.stored.group_faces;
    bool as_stored = !kept.empty() && kept.size() == m.stored.groups.size();
    if (as_stored) {
        std::vector<int32_t> from_lists(nf, -1);
        for (size_t k = 0; k < kept.size(); ++k) {
            as_stored = as_stored && m.stored.groups[k] >= 0 && size_t(m.stored.groups[k]) < s_.materials.size();
            for (uint16_t f : kept[k]) {
                as_stored = as_stored && f < nf;
                if (f < nf)
                    from_lists[f] = m.stored.groups[k];
            }
        }
        as_stored = as_stored && from_lists == m.face_material;
    }
    size_t next_group = 0;
    bool smoothing_done = false;
    // Each material's faces (order's entries), in rising order, in one pass
    // over the faces when the first list is written.
    std::vector<std::vector<uint16_t>> lists;
    bool lists_filled = false;
    auto fill_lists = [&] {
        lists_filled = true;
        std::vector<int32_t> slot(s_.materials.size(), -1);
        for (size_t k = 0; k < order.size(); ++k)
            if (order[k] >= 0 && size_t(order[k]) < slot.size())
                slot[size_t(order[k])] = int32_t(k);
        const uint32_t n = uint32_t(std::min<size_t>(nf, m.face_material.size()));
        std::vector<uint32_t> count(order.size(), 0);
        for (uint32_t f = 0; f < n; ++f) {
            const int32_t g = m.face_material[f];
            if (g >= 0 && size_t(g) < slot.size() && slot[size_t(g)] >= 0)
                ++count[size_t(slot[size_t(g)])];
        }
        lists.resize(order.size());
        for (size_t k = 0; k < order.size(); ++k)
            lists[k].resize(count[k]);
        std::fill(count.begin(), count.end(), 0);
        for (uint32_t f = 0; f < n; ++f) {
            const int32_t g = m.face_material[f];
            if (g >= 0 && size_t(g) < slot.size() && slot[size_t(g)] >= 0) {
                const size_t k = size_t(slot[size_t(g)]);
                lists[k][count[k]++] = uint16_t(f);
            }
        }
    };
    auto item = [&](uint16_t c, bool stored) {
        if (c == LIB3DSC_CHUNK_SMOOTH_GROUP) {
            if (smoothing_done || (!m.has_smoothing && !stored))
                return false;
            smoothing_done = true;
            lib3dsc_value s{};
            s.count = nf;
            begin(c, &s);
            std::vector<uint32_t> masks(m.smoothing);
            masks.resize(nf, 0);
            elements(masks.data(), nf, 1);
            end();
            return true;
        }
        if (c != LIB3DSC_CHUNK_MSH_MAT_GROUP)
            return false;
        if (as_stored) {
            if (next_group == kept.size())
                return false;
            const size_t k = next_group++;
            lib3dsc_value gv{};
            gv.mat_group.name = s_.materials[size_t(m.stored.groups[k])].name.c_str();
            gv.mat_group.count = uint32_t(kept[k].size());
            begin(c, &gv);
            elements(kept[k].data(), gv.mat_group.count, 1);
            end();
            return true;
        }
        if (!lists_filled)
            fill_lists();
        while (next_group < order.size()) {
            const size_t k = next_group++;
            const int32_t g = order[k];
            if (g < 0 || size_t(g) >= s_.materials.size())
                continue;
            const std::vector<uint16_t> &list = lists[k];
            if (list.empty() && next_group > stored_groups)
                continue;
            lib3dsc_value gv{};
            gv.mat_group.name = s_.materials[size_t(g)].name.c_str();
            gv.mat_group.count = uint32_t(list.size());
            begin(c, &gv);
            elements(list.data(), gv.mat_group.count, 1);
            end();
            return true;
        }
        return false;
    };
    walk(m.stored.faces, {LIB3DSC_CHUNK_MSH_MAT_GROUP, LIB3DSC_CHUNK_SMOOTH_GROUP}, item);
    end();
}

// Over 65535 vertices or faces: the core's splitter, in the canonical form.
void Emitter::big_mesh(const Mesh &m)
{
    CoreMesh c;
    core_mesh(m, s_.materials, c);
    // every part's NAMED_OBJECT, N_TRI_OBJECT, arrays and face lists take planned lengths
    const size_t parts = (std::max(c.in.vertex_count, c.in.face_count) / 0xFFFF + 2) * 2;
    planned_ += uint32_t(parts * (6 + c.names.size()) + 8);
    if (!w_)
        return;
    check(lib3dsc_write_mesh(w_, &c.in, c.scratch.data(), c.scratch.size() * 4));
}

void Emitter::light(const Light &l)
{
    lib3dsc_value v{};
    std::copy(l.position.begin(), l.position.end(), v.light.pos);
    begin(LIB3DSC_CHUNK_N_DIRECT_LIGHT, &v);
    Done done;
    std::vector<Value> values{Value{true, l.color, 0, {{1, 1, 1}}}};
    size_t next_exclude = 0;
    auto item = [&](uint16_t c, bool stored) {
        if (c == LIB3DSC_CHUNK_DL_SPOTLIGHT) {
            if (!l.spot || !done.take(c))
                return false;
            lib3dsc_value s{};
            std::copy(l.target.begin(), l.target.end(), s.spot.target);
            s.spot.hotspot = l.hotspot;
            s.spot.falloff = l.falloff;
            begin(c, &s);
            static const std::vector<uint16_t> spot_fields = {
                LIB3DSC_CHUNK_DL_SHADOWED, LIB3DSC_CHUNK_DL_LOCAL_SHADOW2, LIB3DSC_CHUNK_DL_SEE_CONE,
                LIB3DSC_CHUNK_DL_SPOT_RECTANGULAR, LIB3DSC_CHUNK_DL_SPOT_OVERSHOOT, LIB3DSC_CHUNK_DL_SPOT_PROJECTOR,
                LIB3DSC_CHUNK_DL_SPOT_ROLL, LIB3DSC_CHUNK_DL_SPOT_ASPECT, LIB3DSC_CHUNK_DL_RAYSHADE,
                LIB3DSC_CHUNK_DL_RAY_BIAS};
            walk(l.stored.spot, spot_fields, [&](uint16_t i, bool st) { return light_item(l, i, st, done); });
            end();
            return true;
        }
        if (c == LIB3DSC_CHUNK_DL_EXCLUDE) {
            if (next_exclude == l.excludes.size())
                return false;
            leaf_str(c, l.excludes[next_exclude++]);
            return true;
        }
        return light_item(l, c, stored, done);
    };
    std::vector<uint16_t> canonical = {LIB3DSC_CHUNK_DL_SPOTLIGHT, LIB3DSC_CHUNK_DL_OFF,
                                       LIB3DSC_CHUNK_DL_ATTENUATE, LIB3DSC_CHUNK_DL_EXCLUDE,
                                       LIB3DSC_CHUNK_DL_INNER_RANGE, LIB3DSC_CHUNK_DL_OUTER_RANGE,
                                       LIB3DSC_CHUNK_DL_MULTIPLIER};
    if (!l.spot)   // the spot's own fields, for a light that has no spot to hold them
        canonical.insert(canonical.end(), {LIB3DSC_CHUNK_DL_SHADOWED, LIB3DSC_CHUNK_DL_LOCAL_SHADOW2,
                                           LIB3DSC_CHUNK_DL_RAYSHADE, LIB3DSC_CHUNK_DL_RAY_BIAS});
    walk(l.stored.light.chunks, canonical, item, &l.stored.light, &values);
    end();
}

bool Emitter::light_item(const Light &l, uint16_t c, bool stored, Done &done)
{
    auto flag = [&](bool on) { return flag_item(c, on, done); };
    auto f32 = [&](float x, float def) { return float_item(c, x, def, stored, done); };
    switch (c) {
    case LIB3DSC_CHUNK_DL_OFF: return flag(l.off);
    case LIB3DSC_CHUNK_DL_ATTENUATE: return flag(l.attenuate);
    case LIB3DSC_CHUNK_DL_RAYSHADE: return flag(l.ray_shade);
    case LIB3DSC_CHUNK_DL_SHADOWED: return flag(l.shadowed);
    case LIB3DSC_CHUNK_DL_SEE_CONE: return flag(l.see_cone);
    case LIB3DSC_CHUNK_DL_SPOT_RECTANGULAR: return flag(l.rectangular);
    case LIB3DSC_CHUNK_DL_SPOT_OVERSHOOT: return flag(l.overshoot);
    case LIB3DSC_CHUNK_DL_LOCAL_SHADOW2: {
        if (!l.has_local_shadow || !done.take(c))
            return false;
        lib3dsc_value v{};
        v.shadow.bias = l.shadow_bias;
        v.shadow.filter = l.shadow_filter;
        v.shadow.size = l.shadow_map_size;
        leaf(c, &v);
        return true;
    }
    case LIB3DSC_CHUNK_DL_SPOT_PROJECTOR: return string_item(c, l.projector, stored, done);
    case LIB3DSC_CHUNK_DL_SPOT_ROLL: return f32(l.spot_roll, 0);
    case LIB3DSC_CHUNK_DL_SPOT_ASPECT: return f32(l.spot_aspect, 0);
    case LIB3DSC_CHUNK_DL_RAY_BIAS: return f32(l.ray_bias, 0);
    case LIB3DSC_CHUNK_DL_INNER_RANGE: return f32(l.inner_range, 0);
    case LIB3DSC_CHUNK_DL_OUTER_RANGE: return f32(l.outer_range, 0);
    case LIB3DSC_CHUNK_DL_MULTIPLIER: return f32(l.multiplier, 1);
    default: return false;
    }
}

void Emitter::camera(const Camera &k)
{
    lib3dsc_value v{};
    std::copy(k.position.begin(), k.position.end(), v.camera.pos);
    std::copy(k.target.begin(), k.target.end(), v.camera.target);
    v.camera.roll = k.roll;
    v.camera.lens = k.lens;
    begin(LIB3DSC_CHUNK_N_CAMERA, &v);
    Done done;
    walk(k.stored.camera, {LIB3DSC_CHUNK_CAM_SEE_CONE, LIB3DSC_CHUNK_CAM_RANGES}, [&](uint16_t c, bool) {
        if (c == LIB3DSC_CHUNK_CAM_SEE_CONE && k.see_cone && done.take(c)) {
            leaf(c);
            return true;
        }
        if (c == LIB3DSC_CHUNK_CAM_RANGES && k.has_ranges && done.take(c)) {
            lib3dsc_value r{};
            r.range[0] = k.near_range;
            r.range[1] = k.far_range;
            leaf(c, &r);
            return true;
        }
        return false;
    });
    end();
}

void Emitter::keyframer()
{
    const Keyframer &kf = s_.keyframer;
    begin(LIB3DSC_CHUNK_KFDATA);
    Done done;
    auto item = [&](uint16_t c, bool) {
        lib3dsc_value v{};
        switch (c) {
        case LIB3DSC_CHUNK_KFHDR:
            if (!kf.has_header || !done.take(c))
                return false;
            v.kfhdr.revision = kf.header_revision;
            v.kfhdr.name = kf.header_name.c_str();
            v.kfhdr.anim_length = kf.header_length;
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_KFSEG:
            if (!kf.has_segment || !done.take(c))
                return false;
            v.kfseg.start = kf.segment_start;
            v.kfseg.end = kf.segment_end;
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_KFCURTIME:
            if (!kf.has_current_frame || !done.take(c))
                return false;
            leaf_u32(c, kf.current_frame_raw);
            return true;
        default:
            if (!in_range(c, LIB3DSC_CHUNK_AMBIENT_NODE_TAG, LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG) ||
                next_node_ == kf.nodes.size())
                return false;
            node_and_parts(kf.nodes[next_node_++]);
            return true;
        }
    };
    walk(kf.stored, {LIB3DSC_CHUNK_KFHDR, LIB3DSC_CHUNK_KFSEG, LIB3DSC_CHUNK_KFCURTIME, LIB3DSC_CHUNK_OBJECT_NODE_TAG},
         item);
    end();
}

// An object node naming a mesh written as parts names the first; each
// other part gets a copy of the node (its tracks, pivot and parent, a new
// id), so the keyframer moves every part as it moved the mesh.
void Emitter::node_and_parts(const KeyframerNode &n)
{
    if (n.chunk_id != LIB3DSC_CHUNK_OBJECT_NODE_TAG) {
        node(n);
        return;
    }
    if (!parts_known_) {
        parts_known_ = true;
        // only the split meshes a node names: each costs a walk of the split
        for (const Mesh &m : s_.meshes)
            if (is_split(m) && std::any_of(s_.keyframer.nodes.begin(), s_.keyframer.nodes.end(), [&](const auto &k) {
                    return k.chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG && k.name == m.name;
                }))
                parts_.emplace_back(m.name, written_names(m, s_.materials));
        for (const KeyframerNode &k : s_.keyframer.nodes)
            next_id_ = std::max(next_id_, k.id + 1);
    }
    const auto of = std::find_if(parts_.begin(), parts_.end(), [&](const auto &p) { return p.first == n.name; });
    if (of == parts_.end()) {
        node(n);
        return;
    }
    KeyframerNode part = n;
    for (size_t k = 0; k < of->second.size(); ++k) {
        part.name = of->second[k];
        if (k > 0)
            part.id = n.id < 0 || next_id_ > 0xFFFF ? -1 : next_id_++;
        node(part);
    }
}

void Emitter::node(const KeyframerNode &n)
{
    begin(n.chunk_id);
    Done done;
    size_t next_track = 0;
    auto item = [&](uint16_t c, bool stored) {
        lib3dsc_value v{};
        switch (c) {
        case LIB3DSC_CHUNK_NODE_ID:
            if (n.id < 0 || !done.take(c))
                return false;
            leaf_u16(c, uint16_t(n.id));
            return true;
        case LIB3DSC_CHUNK_NODE_HDR:
            if ((!stored && !n.stored.order.empty() && n.name.empty()) || !done.take(c))
                return false;
            v.node_hdr.name = n.name.c_str();
            v.node_hdr.flags1 = n.flags1;
            v.node_hdr.flags2 = n.flags2;
            v.node_hdr.parent = n.parent;
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_INSTANCE_NAME: return string_item(c, n.instance, stored, done);
        case LIB3DSC_CHUNK_PIVOT:
            if ((!stored && n.pivot == std::array<float, 3>{{0, 0, 0}}) || !done.take(c))
                return false;
            std::copy(n.pivot.begin(), n.pivot.end(), v.vec);
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_BOUNDBOX:
            if (!n.has_bbox || !done.take(c))
                return false;
            std::copy(n.bbox.begin(), n.bbox.end(), v.box);
            leaf(c, &v);
            return true;
        case LIB3DSC_CHUNK_MORPH_SMOOTH: return float_item(c, n.morph_smooth, 0, stored, done);
        default:
            if (!in_range(c, LIB3DSC_CHUNK_POS_TRACK_TAG, LIB3DSC_CHUNK_HIDE_TRACK_TAG) ||
                next_track == n.tracks.size())
                return false;
            track(n.tracks[next_track++]);
            return true;
        }
    };
    walk(n.stored,
         {LIB3DSC_CHUNK_NODE_ID, LIB3DSC_CHUNK_NODE_HDR, LIB3DSC_CHUNK_INSTANCE_NAME, LIB3DSC_CHUNK_PIVOT,
          LIB3DSC_CHUNK_BOUNDBOX, LIB3DSC_CHUNK_MORPH_SMOOTH, LIB3DSC_CHUNK_POS_TRACK_TAG},
         item);
    end();
}

void Emitter::track(const Track &t)
{
    lib3dsc_value v{};
    v.track.flags = t.flags;
    v.track.unknown[0] = t.header_words[0];
    v.track.unknown[1] = t.header_words[1];
    v.track.count = uint32_t(t.keys.size());
    begin(t.chunk_id, &v);
    keys(t.keys);
    end();
}

struct SinkState {
    const WriteSink *sink;
    bool discard;
};

int sink_write(void *ctx, const void *data, size_t n)
{
    SinkState *s = static_cast<SinkState *>(ctx);
    return s->discard || s->sink->write(data, n) ? 0 : 1;
}

int sink_seek(void *ctx, uint64_t offset)
{
    SinkState *s = static_cast<SinkState *>(ctx);
    return s->sink->seek(offset) ? 0 : 1;
}

WriteResult failed(const lib3dsc_writer &w)
{
    WriteResult r;
    r.error = *lib3dsc_writer_error(&w);
    r.message = format_error(r.error);
    return r;
}

}  // namespace

WriteResult write_scene(const Scene &scene, const WriteSink &sink, const WriteOptions &opt)
{
    const bool patch = opt.lengths == WriteOptions::Lengths::patched ||
                       (opt.lengths == WriteOptions::Lengths::automatic && sink.seek);
    if (!sink.write || (patch && !sink.seek)) {
        WriteResult r;
        r.error.code = LIB3DSC_E_ARG;
        r.message = !sink.write ? "no write function" : "patched lengths need a sink that seeks";
        return r;
    }
    SinkState state{&sink, false};
    lib3dsc_writer w;
    std::vector<uint32_t> plan;
    if (!patch) {
        // measure: count the chunks, then record their lengths, then write
        Emitter counter(nullptr, scene, opt);
        counter.scene();
        plan.assign(counter.planned() + 1, 0);
        state.discard = true;
        lib3dsc_writer_init(&w, sink_write, nullptr, &state);
        lib3dsc_writer_plan(&w, LIB3DSC_PLAN_RECORD, plan.data(), uint32_t(plan.size()));
        try {
            Emitter(&w, scene, opt).scene();
        } catch (const Failure &) {
            return failed(w);
        }
        state.discard = false;
    }
    lib3dsc_writer_init(&w, sink_write, patch ? sink_seek : nullptr, &state);
    if (!patch)
        lib3dsc_writer_plan(&w, LIB3DSC_PLAN_REPLAY, plan.data(), uint32_t(plan.size()));
    try {
        Emitter(&w, scene, opt).scene();
    } catch (const Failure &) {
        return failed(w);
    }
    if (lib3dsc_writer_flush(&w) != LIB3DSC_OK)
        return failed(w);
    WriteResult r;
    r.ok = true;
    r.bytes = lib3dsc_writer_offset(&w);
    return r;
}

WriteResult write_path(const std::string &path, const Scene &scene, const WriteOptions &opt)
{
    // 1 MiB of buffer (the default, a few KiB, costs a system call every few
    // KiB); declared before the FILE, so that it outlives the fclose.
    std::vector<char> buffer(size_t(1) << 20);
    std::unique_ptr<std::FILE, int (*)(std::FILE *)> f(std::fopen(path.c_str(), "wb"), std::fclose);
    if (!f) {
        WriteResult r;
        r.error.code = LIB3DSC_E_IO;
        r.message = "cannot create '" + path + "': " + std::strerror(errno);
        return r;
    }
    std::setvbuf(f.get(), buffer.data(), _IOFBF, buffer.size());
    WriteSink sink;
    sink.write = [&](const void *data, size_t n) { return std::fwrite(data, 1, n, f.get()) == n; };
    sink.seek = [&](uint64_t offset) { return std::fseek(f.get(), long(offset), SEEK_SET) == 0; };
    WriteResult r = write_scene(scene, sink, opt);
    // the writer's last seek may leave the file short of its end: nothing follows the root
    if (std::fflush(f.get()) != 0 && r.ok) {
        r.ok = false;
        r.error.code = LIB3DSC_E_IO;
        r.message = "cannot write '" + path + "': " + std::strerror(errno);
    }
    return r;
}

WriteResult write_stream(std::ostream &out, const Scene &scene, const WriteOptions &opt)
{
    const std::streampos start = out.tellp();
    WriteSink sink;
    sink.write = [&](const void *data, size_t n) {
        out.write(static_cast<const char *>(data), std::streamsize(n));
        return bool(out);
    };
    if (start != std::streampos(-1))
        sink.seek = [&](uint64_t offset) {
            out.seekp(start + std::streamoff(offset));
            return bool(out);
        };
    return write_scene(scene, sink, opt);
}

WriteResult write_buffer(const Scene &scene, std::vector<uint8_t> &out, const WriteOptions &opt)
{
    const size_t start = out.size();
    size_t at = start;
    WriteSink sink;
    sink.write = [&](const void *data, size_t n) {
        const uint8_t *p = static_cast<const uint8_t *>(data);
        if (at + n > out.size())
            out.resize(at + n);
        std::memcpy(out.data() + at, p, n);
        at += n;
        return true;
    };
    sink.seek = [&](uint64_t offset) {
        at = start + size_t(offset);
        return true;
    };
    WriteResult r = write_scene(scene, sink, opt);
    return r;
}

}  // namespace lib3dsc
