// SPDX-License-Identifier: BSD-3-Clause
// glTF import: PBR materials as 3DS materials (the inverse of mapping.cpp's
// pbr_material and texture_transform), their images written as 8.3 files.
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "import_internal.hpp"
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/texture.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

constexpr double pi = 3.14159265358979323846;
float clamp01(double x) { return float(std::isfinite(x) ? std::min(1.0, std::max(0.0, x)) : 0.0); }

std::string percent_decoded(const std::string &s)
{
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

std::string image_wanted_name(const tinygltf::Image &im, size_t index)
{
    if (!im.uri.empty() && im.uri.compare(0, 5, "data:") != 0) {
        std::string file = texture_file_name(percent_decoded(im.uri));
        if (!file.empty())
            return file;
    }
    std::string mime = im.mimeType;
    if (mime.empty() && im.uri.compare(0, 5, "data:") == 0)
        mime = im.uri.substr(5, im.uri.find(';') == std::string::npos ? 0 : im.uri.find(';') - 5);
    std::string ext = mime == "image/jpeg" ? ".jpg" : mime == "image/bmp" ? ".bmp" : mime == "image/gif" ? ".gif" : ".png";
    std::string stem = texture_file_name(im.name);
    if (stem.empty())
        stem = "image" + std::to_string(index);
    if (stem.find('.') == std::string::npos)
        stem += ext;
    return stem;
}

// Writes images on first use; the map name of each.
struct Images {
    ImportState &st;
    TextureWriter writer;
    std::map<int, std::string> written;

    explicit Images(ImportState &s) : st(s), writer(s.opt.texture_dir) {}

    std::string file_of(int image, const std::string &preferred)
    {
        auto it = written.find(image);
        if (it != written.end())
            return it->second;
        const tinygltf::Image &im = st.model.images[size_t(image)];
        std::string wanted = preferred.empty() ? image_wanted_name(im, size_t(image)) : preferred;
        std::string name;
        if (st.opt.texture_dir.empty() || im.image.empty()) {
            name = writer.take_name(wanted);
            if (im.image.empty())
                st.result.warnings.push_back("image " + std::to_string(image) + " ('" + wanted +
                                             "'): no data (not found or not loaded); the map names '" + name +
                                             "' without a file");
        } else {
            std::string error;
            name = writer.write(wanted, im.image.data(), im.image.size(), &error);
            if (name.empty()) {
                st.result.warnings.push_back(error);
                name = dos_file_name(wanted);
            }
        }
        return written[image] = name;
    }
};

// A texture reference as a map block; false when it names no usable image.
bool make_map(ImportState &st, Images &images, int texture, int tex_coord, const tinygltf::ExtensionMap &ext,
              uint16_t chunk_id, const std::string &preferred, MapInfo &map)
{
    if (texture < 0 || size_t(texture) >= st.model.textures.size())
        return false;
    const tinygltf::Texture &t = st.model.textures[size_t(texture)];
    if (t.source < 0 || size_t(t.source) >= st.model.images.size())
        return false;
    map.chunk_id = chunk_id;
    map.kind = map_kind_name(chunk_id);
    map.file_name = images.file_of(t.source, preferred);
    int coord = tex_coord;
    auto tt = ext.find("KHR_texture_transform");
    if (tt != ext.end() && tt->second.IsObject()) {
        const tinygltf::Value &v = tt->second;
        TextureTransform x;
        auto num = [](const tinygltf::Value &a, size_t i, double dflt) {
            return a.IsArray() && a.ArrayLen() > i && a.Get(int(i)).IsNumber() ? a.Get(int(i)).GetNumberAsDouble() : dflt;
        };
        if (v.Has("offset"))
            x.offset = {{num(v.Get("offset"), 0, 0), num(v.Get("offset"), 1, 0)}};
        if (v.Has("scale"))
            x.scale = {{num(v.Get("scale"), 0, 1), num(v.Get("scale"), 1, 1)}};
        if (v.Has("rotation") && v.Get("rotation").IsNumber())
            x.rotation = v.Get("rotation").GetNumberAsDouble();
        if (v.Has("texCoord") && v.Get("texCoord").IsInt())
            coord = v.Get("texCoord").GetNumberAsInt();
        MapInfo m = map_of_texture_transform(x);
        map.u_scale = m.u_scale, map.v_scale = m.v_scale;
        map.u_offset = m.u_offset, map.v_offset = m.v_offset, map.rotation = m.rotation;
    }
    if (coord != 0)
        st.warn_once("texcoord", "a texture uses TEXCOORD_" + std::to_string(coord) +
                                     ": 3DS has one UV set, TEXCOORD_0 is used");
    if (t.sampler >= 0 && size_t(t.sampler) < st.model.samplers.size()) {
        int wrap = st.model.samplers[size_t(t.sampler)].wrapS;
        map.tiling = wrap == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE ? 0x10 : wrap == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? 0x02 : 0;
    }
    return true;
}

}  // namespace

MapInfo map_of_texture_transform(const TextureTransform &t)
{
    // texture_transform's inverse: scale and rotation as they are, and
    // (ou, ov) from offset = (ou - sv sin theta, 1 - ov - sv cos theta).
    MapInfo m;
    double theta = t.rotation, su = t.scale[0], sv = t.scale[1];
    m.u_scale = float(su);
    m.v_scale = float(sv);
    m.rotation = float(theta * 180.0 / pi);
    m.u_offset = float(t.offset[0] + sv * std::sin(theta));
    m.v_offset = float(1.0 - t.offset[1] - sv * std::cos(theta));
    if (t.identity())
        m.u_offset = m.v_offset = 0.0f;
    return m;
}

void import_materials(ImportState &st)
{
    Images images(st);
    for (size_t i = 0; i < st.model.materials.size(); ++i) {
        const tinygltf::Material &g = st.model.materials[i];
        const tinygltf::PbrMetallicRoughness &pbr = g.pbrMetallicRoughness;
        Material m;
        m.name = st.material_name(g.name.empty() ? "Material" + std::to_string(i) : g.name);
        m.defined = true;
        std::array<double, 4> base{{1, 1, 1, 1}};
        for (size_t c = 0; c < 4 && c < pbr.baseColorFactor.size(); ++c)
            base[c] = pbr.baseColorFactor[c];
        for (size_t c = 0; c < 3; ++c)
            m.diffuse[c] = clamp01(base[c]);
        m.ambient = m.diffuse;
        m.transparency = g.alphaMode == "BLEND" ? clamp01(1.0 - base[3]) : 0.0f;
        m.shininess = clamp01(1.0 - pbr.roughnessFactor);
        m.specular = {{m.shininess, m.shininess, m.shininess}};
        m.shininess_strength = m.shininess > 0 ? 1.0f : 0.0f;
        // emissive = diffuse * self_illum: the brightest diffuse channel's ratio.
        std::array<double, 3> e{{0, 0, 0}};
        double strength = 1;   // KHR_materials_emissive_strength scales the factor
        auto es = g.extensions.find("KHR_materials_emissive_strength");
        if (es != g.extensions.end() && es->second.Has("emissiveStrength") && es->second.Get("emissiveStrength").IsNumber())
            strength = es->second.Get("emissiveStrength").GetNumberAsDouble();
        for (size_t c = 0; c < 3 && c < g.emissiveFactor.size(); ++c)
            e[c] = g.emissiveFactor[c] * strength;
        size_t k = size_t(std::max_element(m.diffuse.begin(), m.diffuse.end()) - m.diffuse.begin());
        double emax = std::max(e[0], std::max(e[1], e[2]));
        m.self_illum = m.diffuse[k] > 0 ? clamp01(e[k] / m.diffuse[k]) : clamp01(emax);
        m.two_sided = g.doubleSided;
        m.shading = 3;   // Phong
        if (pbr.metallicFactor > 0 && (pbr.metallicFactor != 1 || pbr.metallicRoughnessTexture.index >= 0))
            st.warn_once("metal", "metallic materials are drawn as 3DS's non-metal colours (metallicFactor dropped)");
        std::string texture1_name;
        if (g.extras.IsObject() && g.extras.Has("texture1_file_name") && g.extras.Get("texture1_file_name").IsString())
            texture1_name = g.extras.Get("texture1_file_name").Get<std::string>();
        MapInfo map;
        if (make_map(st, images, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                     pbr.baseColorTexture.extensions, LIB3DSC_CHUNK_MAT_TEXMAP, texture1_name, map)) {
            m.maps.push_back(map);
        } else if (!texture1_name.empty()) {
            // our exporter's texture that was not found: the map name kept, as the 3DS file had it
            map = MapInfo();
            map.chunk_id = LIB3DSC_CHUNK_MAT_TEXMAP;
            map.kind = map_kind_name(map.chunk_id);
            map.file_name = texture1_name;
            m.maps.push_back(map);
        }
        map = MapInfo();
        if (make_map(st, images, g.normalTexture.index, g.normalTexture.texCoord, g.normalTexture.extensions,
                     LIB3DSC_CHUNK_MAT_BUMPMAP, "", map)) {
            st.warn_once("bump", "normal textures become bump maps: 3DS reads a bump map as heights, not normals");
            m.maps.push_back(map);
        }
        map = MapInfo();
        if (make_map(st, images, g.emissiveTexture.index, g.emissiveTexture.texCoord, g.emissiveTexture.extensions,
                     LIB3DSC_CHUNK_MAT_SELFIMAP, "", map))
            m.maps.push_back(map);
        st.material_of.push_back(int(st.scene.materials.size()));
        st.scene.materials.push_back(std::move(m));
    }
}

}  // namespace gltf
}  // namespace lib3dsc
