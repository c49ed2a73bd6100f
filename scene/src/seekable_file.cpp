// SPDX-License-Identifier: BSD-3-Clause
#include "seekable_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace lib3dsc::detail {

namespace {
constexpr size_t kReadBytes = size_t(1) << 16;  // largest read
}

lib3dsc_options parser_options(bool strict, void *batch)
{
    lib3dsc_options o{};
    o.flags = strict ? LIB3DSC_STRICT : 0u;
    o.batch_buffer = batch;
    o.batch_buffer_size = kBatchBytes;
    return o;
}

ReadResult failed_read(lib3dsc_status code, const std::string &what)
{
    ReadResult r;
    r.error.code = code;
    r.error.message = lib3dsc_strerror(code);
    r.message = what;
    return r;
}

bool SeekableFile::open(const std::string &path, std::string &error)
{
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        error = "cannot open '" + path + "': " + std::strerror(errno);
        return false;
    }
    f_.reset(f);
    path_ = path;
    std::setvbuf(f, nullptr, _IONBF, 0);
    if (std::fseek(f, 0, SEEK_END) != 0 || std::ftell(f) < 0) {
        error = "cannot seek in '" + path + "'";
        return false;
    }
    size_ = uint64_t(std::ftell(f));
    std::fseek(f, 0, SEEK_SET);
    pos_ = 0;
    buf_.reset(new char[kReadBytes]);
    return true;
}

long SeekableFile::read_cb(void *ctx, void *buf, size_t n)
{
    SeekableFile *self = static_cast<SeekableFile *>(ctx);
    if (self->pos_ >= self->limit_)
        return 0;
    n = size_t(std::min<uint64_t>(n, self->limit_ - self->pos_));
    size_t got = std::fread(buf, 1, n, self->f_.get());
    if (got == 0 && std::ferror(self->f_.get())) {
        self->error_ = true;
        return -1;
    }
    self->pos_ += got;
    self->read_ += got;
    return long(got);
}

int SeekableFile::seek_cb(void *ctx, uint32_t offset)
{
    SeekableFile *self = static_cast<SeekableFile *>(ctx);
    if (offset > self->limit_)
        return 1;  // the parser reads on and finds the range cut short
    if (std::fseek(self->f_.get(), long(offset), SEEK_SET) != 0) {
        self->error_ = true;
        return -1;
    }
    self->pos_ = offset;
    return 0;
}

lib3dsc_status SeekableFile::parse(lib3dsc_parser *p, uint32_t offset, uint64_t limit)
{
    limit_ = std::min(limit, size_);
    if (pos_ != offset) {
        if (std::fseek(f_.get(), long(offset), SEEK_SET) != 0) {
            error_ = true;
            return LIB3DSC_E_IO;
        }
        pos_ = offset;
    }
    return lib3dsc_parse_seekable(p, &read_cb, &seek_cb, this, buf_.get(), kReadBytes);
}

}  // namespace lib3dsc::detail
