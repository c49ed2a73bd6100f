// SPDX-License-Identifier: BSD-3-Clause
// Internal to the scene layer: the event handler that turns the core's
// event stream into a Scene.  It knows events, not bytes: sources.cpp owns
// the parser and feeds it; this file never calls back into that one.
#ifndef LIB3DSC_CXX_BUILDER_HPP
#define LIB3DSC_CXX_BUILDER_HPP

#include "lib3dsc/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

namespace lib3dsc::detail {

// The core's error as one line: "offset N (0x..): 4D4D/3D3D/...: message".
std::string format_error(const lib3dsc_error &e);

// One parse's scene under construction.  Meshes go to ReadOptions::on_mesh
// (or Scene::meshes) as their N_TRI_OBJECT ends; everything else is added
// to the Scene as its chunk ends.  Holds references to both arguments.
class SceneBuilder {
public:
    SceneBuilder(Scene &scene, const ReadOptions &opt) : scene_(scene), opt_(opt) {}

    // The lib3dsc_callback; user is the SceneBuilder.  An exception from the
    // handler or from on_mesh stops the parse and is kept for rethrow().
    static lib3dsc_action on_event(void *user, const lib3dsc_event *ev);

    // Rethrows what on_event caught, so it leaves the parse on the caller's side.
    void rethrow() const
    {
        if (failure_)
            std::rethrow_exception(failure_);
    }

private:
    lib3dsc_action handle(const lib3dsc_event &ev);
    void begin(const lib3dsc_chunk &c);
    void end(const lib3dsc_chunk &c);
    void value(const lib3dsc_chunk &c, const lib3dsc_value &v);
    void color(const lib3dsc_chunk &c, const lib3dsc_value &v);
    void percent(const lib3dsc_chunk &c, const lib3dsc_value &v);
    void array(const lib3dsc_chunk &c, const lib3dsc_array &a);
    void note(std::string text);
    void start_mesh();
    void finish_mesh();
    void recycle_mesh();
    void keep_irregular_groups(Mesh &m);
    void finish_node();
    int32_t material_index(const char *name);
    void commit_material();

    // How the file stored what the model holds (forms.cpp): the order of
    // each modelled container's sub-chunks, the Chunks it does not name,
    // and which colour or percent chunk each value came from.
    struct Frame {
        uint16_t id = 0;
        ChunkForm *form = nullptr;     // a modelled container's form
        HolderForm *holder = nullptr;  // ... that also holds colours or percents
        Chunk *capture = nullptr;      // inside a chunk kept whole
    };
    void form_begin(const lib3dsc_chunk &c);
    void form_event(const lib3dsc_event &ev);
    void form_end(const lib3dsc_chunk &c);
    void open_container(const lib3dsc_chunk &c, Frame &f);
    void settle(uint16_t id, HolderForm &h);
    void finish_object();
    template <class T>
    void adopt_object(T &held);
    std::vector<Frame> frames_;
    ObjectFlags object_flags_;
    ObjectForm object_form_;
    uint32_t objects_seen_ = 0;
    enum class Made { none, mesh, light, camera } object_made_ = Made::none;

    Scene &scene_;
    const ReadOptions &opt_;
    std::exception_ptr failure_;

    std::string object_name_;
    bool object_hidden_ = false;
    bool in_mesh_ = false;
    Mesh mesh_;
    size_t points_filled_ = 0, uvs_filled_ = 0, faces_filled_ = 0;
    int32_t group_material_ = -1;
    std::vector<std::vector<uint16_t>> group_faces_;   // the open mesh's face lists as stored
    bool edited_color_ = false;
    bool in_material_ = false, in_map_ = false;
    Material material_;
    MapInfo map_;
    bool in_light_ = false, in_camera_ = false, in_node_ = false;
    Light light_;
    Camera camera_;
    bool in_track_ = false;
    KeyframerNode node_;   // the node being read, tracks included
    Track track_;
};

}  // namespace lib3dsc::detail

#endif  // LIB3DSC_CXX_BUILDER_HPP
