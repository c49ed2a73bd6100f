// SPDX-License-Identifier: BSD-3-Clause
// Internal to the scene layer: a file read through the core's
// lib3dsc_parse_seekable, one byte range at a time, counting the bytes read
// (the index pass and read_objects share it).
#ifndef LIB3DSC_CXX_SEEKABLE_FILE_HPP
#define LIB3DSC_CXX_SEEKABLE_FILE_HPP

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/scene.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace lib3dsc::detail {

// The core's options of a scene-layer parse: strict or not, array batches
// in batch (kBatchBytes, aligned for floats and pointers).
constexpr size_t kBatchBytes = size_t(1) << 16;
lib3dsc_options parser_options(bool strict, void *batch);

// A failed ReadResult that is not the parser's (I/O, arguments).
ReadResult failed_read(lib3dsc_status code, const std::string &what);

class SeekableFile {
public:
    // Opens path unbuffered (every byte read is one the parse asked for);
    // false with error set when it cannot.
    bool open(const std::string &path, std::string &error);
    uint64_t size() const { return size_; }
    // Parse p (initialised, started at offset) from offset, reading no byte
    // at or past limit and seeking over what p skips.
    lib3dsc_status parse(lib3dsc_parser *p, uint32_t offset, uint64_t limit);
    uint64_t bytes_read() const { return read_; }
    bool failed() const { return error_; }
    std::string failure() const { return "read error in '" + path_ + "'"; }

private:
    static long read_cb(void *ctx, void *buf, size_t n);
    static int seek_cb(void *ctx, uint32_t offset);

    std::unique_ptr<FILE, int (*)(FILE *)> f_{nullptr, &std::fclose};
    std::string path_;
    std::unique_ptr<char[]> buf_;
    uint64_t size_ = 0, pos_ = 0, limit_ = 0, read_ = 0;
    bool error_ = false;
};

}  // namespace lib3dsc::detail

#endif  // LIB3DSC_CXX_SEEKABLE_FILE_HPP
