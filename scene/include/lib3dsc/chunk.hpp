// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: chunks the model does not name, and how the chunks it
// does name were stored.  Plain data, filled by the read functions and used
// by write_scene (write.hpp); a scene built from nothing leaves them empty.
//
// Chunk: one chunk and its sub-chunks as the core's events give them (the
// decoded fields, the array elements or keys, the raw payload bytes), so
// write_scene hands the same events back to the core's writer and gets the
// same bytes.  Unknown chunks, and known ones the model has no field for
// (viewports, default views, lofter data, ...), are kept as Chunks where
// they stood.
//
// ChunkForm: the sub-chunks of one modelled container (a mesh, a material,
// a node, ...) as stored: their ids in file order, and the Chunks among them
// that the model does not name.  write_scene writes a container's chunks in
// that order (a named field at its id's place, the Chunks at theirs), then
// what the model holds and the order does not list (added by the user) in
// the canonical order.  An id whose field is gone is passed over.
//
// ValueForm: which colour or percentage chunk a modelled value was read
// from (COLOR_24, LIN_COLOR_F, INT_PERCENTAGE, ...) and its value as
// stored.  While the model's value still equals what the stored one reads
// as, the stored one is written (the same bytes); an edited value is written
// in the same form, rounded as that form needs.
#ifndef LIB3DSC_CHUNK_HPP
#define LIB3DSC_CHUNK_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lib3dsc/lib3dsc.h"

namespace lib3dsc {

// One track key, as the core delivers it (lib3dsc_key) but owning its name.
struct Key {
    uint32_t frame = 0;
    uint16_t spline_flags = 0;   // LIB3DSC_KEY_*: which TCB/ease values were stored
    float tension = 0, continuity = 0, bias = 0;   // -1..1
    float ease_to = 0, ease_from = 0;              // 0..1
    std::array<float, 4> value{{0, 0, 0, 0}};      // see lib3dsc_key: xyz, angle + axis, value[0], rgb
    std::string morph_name;                        // MORPH_TRACK_TAG keys only
    static Key from_core(const lib3dsc_key &k);
    lib3dsc_key to_core() const;                   // morph_name points into this Key
};

// A chunk the model does not name, with its sub-chunks.
struct Chunk {
    uint16_t id = 0;
    // The decoded fields (LIB3DSC_EV_VALUE), when its layout has any.  Its
    // string members are null: the strings are in `strings`, in the
    // layout's order (boxmap: six).
    bool has_value = false;
    lib3dsc_value value{};
    std::vector<std::string> strings;
    // Array elements in the element form of lib3dsc_array (f32, u16 or u32
    // words, little-endian as in memory), `element_count` of them; track
    // keys in `keys`.
    uint32_t element_count = 0;
    std::vector<uint8_t> elements;
    std::vector<Key> keys;
    // Payload bytes: the whole payload of an unknown or opaque chunk, or
    // the bytes after a known chunk's data.
    std::vector<uint8_t> raw;
    std::vector<Chunk> children;
};

// The sub-chunks of a modelled container as stored.
struct ChunkForm {
    std::vector<uint16_t> order;   // ids of every sub-chunk, in file order
    std::vector<Chunk> extras;     // the ones the model does not name, in file order
};

// The colour or percentage chunk a value came from.
struct ValueForm {
    uint16_t chunk_id = 0;         // 0x0010..0x0013, 0x0030..0x0032; 0: none (new value)
    uint32_t slot = 0;             // its place in the holder's ChunkForm::order
    std::array<double, 3> stored{{0, 0, 0}};  // as stored: bytes, floats or the percent
};

// A chunk that holds colour or percentage chunks (MAT_DIFFUSE, AMBIENT_LIGHT,
// a map block's amount, ...): its sub-chunks, and where each value came from.
struct HolderForm {
    ChunkForm chunks;
    std::vector<ValueForm> values; // in the model's value order
};

}  // namespace lib3dsc

#endif
