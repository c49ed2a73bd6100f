// SPDX-License-Identifier: BSD-3-Clause
// A .3ds file mapped read-only for the reader, where the system can map.
#ifndef LIB3DSC_OPENMESH_MAPPED_FILE_HPP
#define LIB3DSC_OPENMESH_MAPPED_FILE_HPP

#if defined(__unix__) || defined(__APPLE__)
#  define LIB3DSC_OM_MMAP 1
#  include <fcntl.h>
#  include <sys/mman.h>
#  include <sys/stat.h>
#  include <unistd.h>
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

namespace lib3dsc::openmesh {

// A file mapped read-only: the parser reads the page cache in place, where
// a stream would copy every byte into its buffer first.  No data() where
// there is no mmap.
class MappedFile {
public:
#ifdef LIB3DSC_OM_MMAP
    explicit MappedFile(const std::string& filename)
    {
        const int fd = ::open(filename.c_str(), O_RDONLY);
        if (fd < 0)
            return;
        struct stat st;
        if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
            void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
            if (p != MAP_FAILED) {
                data_ = p;
                size_ = size_t(st.st_size);
                ::madvise(p, size_, MADV_SEQUENTIAL);
            }
        }
        ::close(fd);
    }
    ~MappedFile()
    {
        if (data_)
            ::munmap(data_, size_);
    }

    // The pages before offset done, parsed, leave the process's resident
    // set (a later touch maps them again from the page cache): the mapping
    // then costs no more memory than a stream's buffer.
    void release_before(uint64_t done)
    {
        const uint64_t page = uint64_t(::sysconf(_SC_PAGESIZE));
        const size_t end = size_t(std::min<uint64_t>(done, size_) / page * page);
        if (end > released_) {
            ::madvise(static_cast<char*>(data_) + released_, end - released_, MADV_DONTNEED);
            released_ = end;
        }
    }
#else
    explicit MappedFile(const std::string&) {}
    void release_before(uint64_t) {}
#endif
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const void* data() const { return data_; }
    size_t size() const { return size_; }

private:
    void* data_ = nullptr;
    size_t size_ = 0, released_ = 0;
};

}  // namespace lib3dsc::openmesh

#endif
