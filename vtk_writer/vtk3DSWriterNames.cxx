// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriterNames.h"

#include <algorithm>

namespace vtk3dsw
{

namespace
{
std::string Folded(std::string s)
{
  for (char& c : s)
  {
    if (c >= 'a' && c <= 'z')
    {
      c = char(c - 'a' + 'A');
    }
  }
  return s;
}

bool IsContinuation(char c)
{
  return (static_cast<unsigned char>(c) & 0xC0u) == 0x80u;
}
} // namespace

std::string CutName(const std::string& name, size_t limit)
{
  std::string out = name;
  if (out.size() > limit)
  {
    size_t n = limit;
    // Back to the start of the sequence the cut falls in, unless the cut is right after it.
    while (n > 0 && n < out.size() && IsContinuation(out[n]))
    {
      --n;
    }
    out.resize(n);
  }
  for (char& c : out)
  {
    if (static_cast<unsigned char>(c) < 0x20)
    {
      c = '_';
    }
  }
  return out;
}

std::string UniqueNames::Take(const std::string& wanted, size_t limit)
{
  std::string name = CutName(wanted, limit);
  for (unsigned k = 2; !this->Taken.insert(Folded(name)).second; ++k)
  {
    const std::string suffix = "~" + std::to_string(k);
    name = CutName(wanted, limit > suffix.size() ? limit - suffix.size() : 0) + suffix;
  }
  return name;
}

bool IsDos83(const std::string& fileName)
{
  if (fileName.find_first_of("/\\:") != std::string::npos)
  {
    return false;
  }
  const size_t dot = fileName.find('.');
  const size_t base = dot == std::string::npos ? fileName.size() : dot;
  const size_t ext = dot == std::string::npos ? 0 : fileName.size() - dot - 1;
  return base >= 1 && base <= 8 && ext <= 3 &&
    (dot == std::string::npos || fileName.find('.', dot + 1) == std::string::npos);
}

} // namespace vtk3dsw
