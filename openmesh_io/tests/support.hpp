// SPDX-License-Identifier: BSD-3-Clause
// What the reader's and the writer's tests share: the mesh types, the
// options they ask for, the check macros, and a capture of OpenMesh's log.
#ifndef LIB3DSC_OM_TEST_SUPPORT_HPP
#define LIB3DSC_OM_TEST_SUPPORT_HPP

// MeshIO before the kernels, as OpenMesh asks.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <map>
#include <sstream>
#include <string>

#include "testkit.h"

namespace om_test {

using OpenMesh::IO::Options;
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
using Vec3f = OpenMesh::Vec3f;

const Options attributes = Options(Options::VertexTexCoord) + Options::FaceColor;

// Everything one OpenMesh stream (omerr or omlog) says while alive.  Each
// stream is connected once to a text sink that lives to the end of the
// program: OpenMesh 9's mostream::disconnect() leaks the wrapper connect()
// made, which valgrind reports.
class Capture {
public:
    explicit Capture(OpenMesh::mostream& s) : text_(sink(s)), start_(text_.str().size()) {}
    std::string str() const { return text_.str().substr(start_); }
    bool has(const std::string& s) const { return str().find(s) != std::string::npos; }

private:
    static std::ostringstream& sink(OpenMesh::mostream& s)
    {
        static auto* sinks = new std::map<OpenMesh::mostream*, std::ostringstream>;  // never freed, see above
        auto [it, added] = sinks->try_emplace(&s);
        if (added)
            s.connect(it->second);
        return it->second;
    }

    const std::ostringstream& text_;
    const size_t start_;
};

}  // namespace om_test

#endif
