// SPDX-License-Identifier: BSD-3-Clause
// Where the bytes come from: a path, a stream or a buffer, each a Source
// that hands out pieces, and the one read loop they all go through (the
// parser, its batch buffer and the builder of one parse).
#include "builder.hpp"
#include "seekable_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <istream>
#include <memory>

namespace lib3dsc {

namespace {

constexpr size_t kPieceBytes = size_t(1) << 16;   // read and feed size

// A sequence of pieces.  next() points `piece` at the next one (valid until
// the following call) and returns its size; 0 at the end or after a read
// error, which failure() then describes.
class Source {
public:
    virtual ~Source() = default;
    virtual size_t next(const void *&piece) = 0;
    virtual bool failed() const = 0;
    virtual std::string failure() const = 0;
    uint64_t total() const { return total_; }

protected:
    uint64_t total_ = 0;  // bytes in all, 0 if unknown (progress reports it)
};

// Caller-held memory: no copy.  Pieces only so that progress is reported;
// the events are the same whatever the piece size.
class BufferSource final : public Source {
public:
    BufferSource(const void *data, size_t size) : data_(static_cast<const uint8_t *>(data)), size_(size)
    {
        total_ = size;
    }
    size_t next(const void *&piece) override
    {
        if (at_ == size_)
            return 0;  // (data may be null when size is 0)
        const size_t n = std::min(size_ - at_, kPieceBytes * 16);
        piece = data_ + at_;
        at_ += n;
        return n;
    }
    bool failed() const override { return false; }
    std::string failure() const override { return std::string(); }

private:
    const uint8_t *data_;
    size_t size_, at_ = 0;
};

// Reads from the stream's position on; its size when it can seek.
class StreamSource final : public Source {
public:
    explicit StreamSource(std::istream &in) : in_(in), buf_(new char[kPieceBytes])
    {
        std::istream::pos_type here = in.tellg();
        if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
            std::istream::pos_type end = in.tellg();
            if (end != std::istream::pos_type(-1) && end >= here)
                total_ = uint64_t(end - here);
            in.seekg(here);
        }
        in.clear();
    }
    size_t next(const void *&piece) override
    {
        if (!in_)
            return 0;
        in_.read(buf_.get(), std::streamsize(kPieceBytes));
        const std::streamsize n = in_.gcount();
        piece = buf_.get();
        return n > 0 ? size_t(n) : 0;
    }
    bool failed() const override { return in_.bad(); }
    std::string failure() const override { return "read error"; }

private:
    std::istream &in_;
    std::unique_ptr<char[]> buf_;
};

// An open file, read from its start; closes it.
class FileSource final : public Source {
public:
    FileSource(FILE *f, const std::string &path) : f_(f, &std::fclose), path_(path), buf_(new char[kPieceBytes])
    {
        if (std::fseek(f, 0, SEEK_END) == 0) {
            long end = std::ftell(f);
            total_ = end > 0 ? uint64_t(end) : 0;
            std::fseek(f, 0, SEEK_SET);
        }
    }
    size_t next(const void *&piece) override
    {
        piece = buf_.get();
        return std::fread(buf_.get(), 1, kPieceBytes, f_.get());
    }
    bool failed() const override { return std::ferror(f_.get()) != 0; }
    std::string failure() const override { return "read error in '" + path_ + "'"; }

private:
    std::unique_ptr<FILE, int (*)(FILE *)> f_;
    std::string path_;
    std::unique_ptr<char[]> buf_;
};

ReadResult io_failure(const std::string &what)
{
    return detail::failed_read(LIB3DSC_E_IO, what);
}

// The one read loop.  Feeds every piece until the source ends or the parser
// fails; an exception from a callback leaves through here.  A read error
// is reported only when the parser had not failed before it.
ReadResult read_source(Source &src, Scene &scene, const ReadOptions &opt)
{
    scene = Scene();
    detail::SceneBuilder builder(scene, opt);
    std::unique_ptr<uint64_t[]> batch(new uint64_t[detail::kBatchBytes / sizeof(uint64_t)]);
    const lib3dsc_options o = detail::parser_options(opt.strict, batch.get());
    lib3dsc_parser parser;
    lib3dsc_init(&parser, &o, &detail::SceneBuilder::on_event, &builder);

    uint64_t done = 0;
    bool parse_failed = false;
    const void *piece = nullptr;
    while (!parse_failed) {
        const size_t n = src.next(piece);
        if (n == 0)
            break;
        const lib3dsc_status st = lib3dsc_feed(&parser, piece, n, nullptr);
        builder.rethrow();
        done += n;
        if (opt.on_progress)
            opt.on_progress(done, src.total());
        parse_failed = st < 0;
    }
    if (!parse_failed && src.failed())
        return io_failure(src.failure());

    const lib3dsc_status st = lib3dsc_finish(&parser);
    builder.rethrow();
    ReadResult r;
    r.error = *lib3dsc_last_error(&parser);
    r.ok = st == LIB3DSC_OK;
    if (!r.ok)
        r.message = detail::format_error(r.error);
    return r;
}

}  // namespace

bool can_read(const void *head, size_t size)
{
    return lib3dsc_is_root_header(head, size) != 0;
}

ReadResult read_buffer(const void *data, size_t size, Scene &scene, const ReadOptions &opt)
{
    BufferSource src(data, size);
    return read_source(src, scene, opt);
}

ReadResult read_stream(std::istream &in, Scene &scene, const ReadOptions &opt)
{
    StreamSource src(in);
    return read_source(src, scene, opt);
}

ReadResult read_path(const std::string &path, Scene &scene, const ReadOptions &opt)
{
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        int err = errno;
        scene = Scene();
        return io_failure("cannot open '" + path + "': " + std::strerror(err));
    }
    FileSource src(f, path);
    return read_source(src, scene, opt);
}

}  // namespace lib3dsc
