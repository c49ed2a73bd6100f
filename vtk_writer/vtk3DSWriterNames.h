// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: the rules for the names it writes (internal).
#ifndef vtk3DSWriterNames_h
#define vtk3DSWriterNames_h

#include <cstddef>
#include <set>
#include <string>

namespace vtk3dsw
{

// 3D Studio's limits in bytes, and the longest name lib3ds 1.3 keeps (64-byte buffers).
constexpr size_t ObjectNameLimit = 10;
constexpr size_t MaterialNameLimit = 16;
constexpr size_t LongNameLimit = 63;

// name cut to at most limit bytes, never inside a UTF-8 sequence; bytes
// below 0x20 become '_'; empty stays empty.
std::string CutName(const std::string& name, size_t limit);

// Hands out names that differ ignoring ASCII case: a taken name gets ~2, ~3, ...
// in place of its tail, within the limit.
class UniqueNames
{
public:
  std::string Take(const std::string& wanted, size_t limit);

private:
  std::set<std::string> Taken; // folded to upper case
};

// Whether a map's file name is a DOS 8.3 name (at most 8 bytes, then at most one '.' and 3
// bytes; no folder), the only kind 3D Studio (DOS) opens.  The writer keeps map names as
// given (they name files) and warns about the others.
bool IsDos83(const std::string& fileName);

} // namespace vtk3dsw

#endif
