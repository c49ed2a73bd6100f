// SPDX-License-Identifier: BSD-3-Clause
#include "materials.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <utility>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/text.hpp"

namespace lib3dsc {
namespace gltf {

std::string path_uri(const std::string &path)
{
    std::string out;
    for (unsigned char c : path) {
        bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '.' || c == '_' || c == '~' || c == '/';
        if (keep) {
            out += char(c);
        } else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", unsigned(c));
            out += buf;
        }
    }
    return out;
}

namespace {

// glTF's wrap modes from MAT_MAP_TILING: bit 0x10 no tiling (clamp), bit
// 0x02 mirror; otherwise tiled.
int wrap_mode(uint16_t tiling)
{
    if (tiling & 0x10u)
        return 33071;   // CLAMP_TO_EDGE
    if (tiling & 0x02u)
        return 33648;   // MIRRORED_REPEAT
    return 10497;       // REPEAT
}

class Textures {
public:
    Textures(Document &doc, TextureFinder &finder, std::string out_dir)
        : doc_(doc), finder_(finder), out_dir_(std::move(out_dir)) {}

    // The texture index of a map, or -1 (no usable name: a warning).
    int texture(const MapInfo &map, const std::string &material)
    {
        std::string name = texture_file_name(map.file_name);
        if (name.empty()) {
            doc_.warn("material '" + material + "': texture map without a usable file name");
            return -1;
        }
        std::string warning;
        std::string found = finder_.find(map.file_name, &warning);
        if (found.empty()) {
            // The project's rule: a missing texture is a warning and the
            // surface stays untextured (the name stays in the material's extras).
            doc_.warn("material '" + material + "': " + warning + "; the material is untextured");
            return -1;
        }
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::path rel = fs::relative(fs::absolute(found, ec), fs::absolute(out_dir_.empty() ? "." : out_dir_, ec), ec);
        std::string uri = path_uri(ec || rel.empty() ? fs::path(found).generic_string() : rel.generic_string());
        int image = index_of(images_, uri, [&] {
            json::Value im = json::Value::object();
            im["uri"] = uri;
            im["name"] = name;
            doc_.images.push(std::move(im));
        });
        int wrap = wrap_mode(map.tiling);
        int sampler = index_of(samplers_, wrap, [&] {
            json::Value s = json::Value::object();
            s["wrapS"] = wrap;
            s["wrapT"] = wrap;
            doc_.samplers.push(std::move(s));
        });
        return index_of(textures_, std::make_pair(image, sampler), [&] {
            json::Value t = json::Value::object();
            t["source"] = image;
            t["sampler"] = sampler;
            doc_.textures.push(std::move(t));
        });
    }

private:
    template <typename K, typename Make> int index_of(std::map<K, int> &seen, const K &key, Make make)
    {
        auto it = seen.find(key);
        if (it != seen.end())
            return it->second;
        int index = int(seen.size());
        seen.emplace(key, index);
        make();
        return index;
    }

    Document &doc_;
    TextureFinder &finder_;
    std::string out_dir_;
    std::map<std::string, int> images_;
    std::map<int, int> samplers_;
    std::map<std::pair<int, int>, int> textures_;
};

}  // namespace

void add_materials(Document &doc, const Scene &scene, TextureFinder &finder, const std::string &out_dir)
{
    Textures textures(doc, finder, out_dir);
    for (const Material &m : scene.materials) {
        json::Value out = json::Value::object();
        std::string name = to_utf8(m.name);
        out["name"] = name;
        json::Value pbr = json::Value::object();
        if (!m.defined) {
            // Only a face list named it: glTF's default look, but not metal.
            pbr["metallicFactor"] = 0.0;
            out["pbrMetallicRoughness"] = std::move(pbr);
            doc.materials.push(std::move(out));
            continue;
        }
        PbrMaterial p = pbr_material(m);
        pbr["baseColorFactor"] = json::Value::numbers(p.base_color.data(), 4);
        pbr["metallicFactor"] = p.metallic;
        pbr["roughnessFactor"] = p.roughness;
        if (const MapInfo *map = m.find_map(LIB3DSC_CHUNK_MAT_TEXMAP)) {
            if (!texture_file_name(map->file_name).empty())
                out["extras"]["texture1_file_name"] = texture_file_name(map->file_name);
            int t = textures.texture(*map, name);
            if (t >= 0) {
                json::Value info = json::Value::object();
                info["index"] = t;
                TextureTransform tt = texture_transform(*map);
                if (!tt.identity()) {
                    json::Value x = json::Value::object();
                    x["offset"] = json::Value::numbers(tt.offset.data(), 2);
                    x["rotation"] = tt.rotation;
                    x["scale"] = json::Value::numbers(tt.scale.data(), 2);
                    info["extensions"]["KHR_texture_transform"] = std::move(x);
                    doc.use_extension("KHR_texture_transform");
                }
                pbr["baseColorTexture"] = std::move(info);
            }
        }
        out["pbrMetallicRoughness"] = std::move(pbr);
        if (p.emissive[0] > 0 || p.emissive[1] > 0 || p.emissive[2] > 0)
            out["emissiveFactor"] = json::Value::numbers(p.emissive.data(), 3);
        if (p.blend)
            out["alphaMode"] = "BLEND";
        if (p.double_sided)
            out["doubleSided"] = true;
        doc.materials.push(std::move(out));
    }
}

}  // namespace gltf
}  // namespace lib3dsc
