// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: the one rule that turns a string stored in a 3DS file
// into UTF-8, for every adapter (VTK array and assembly names, glTF, Python).
//
// A 3DS file stores names as NUL-terminated bytes in whatever code page the
// exporter's machine used, and says which nowhere.  The rule:
// - bytes that are valid UTF-8 (strict: no overlong forms, no surrogates,
//   nothing above U+10FFFF) are kept as they are; plain ASCII is such a case,
//   and so are the names of exporters that write UTF-8;
// - otherwise every byte is one character of Windows-1252 (3ds Max's western
//   code page; bytes 0xA0..0xFF are Latin-1's), its five undefined bytes
//   (0x81, 0x8D, 0x8F, 0x90, 0x9D) becoming the C1 controls of the same value,
//   as Latin-1 would read them.
// It never fails and never drops a byte; an all-ASCII name is unchanged.
#ifndef LIB3DSC_TEXT_HPP
#define LIB3DSC_TEXT_HPP

#include <string>

namespace lib3dsc {

std::string to_utf8(const std::string &stored);

// Whether bytes are valid UTF-8 by the strict rule above.
bool is_valid_utf8(const std::string &bytes);

}  // namespace lib3dsc

#endif  // LIB3DSC_TEXT_HPP
