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

#include <sstream>
#include <string>

extern "C" {
#include "testkit.h"
}

namespace om_test {

using OpenMesh::IO::Options;
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
using Vec3f = OpenMesh::Vec3f;

const Options attributes = Options(Options::VertexTexCoord) + Options::FaceColor;

// Everything one OpenMesh stream (omerr or omlog) says while alive.
class Capture {
public:
    explicit Capture(OpenMesh::mostream& s) : stream_(s) { stream_.connect(text_); }
    ~Capture() { stream_.disconnect(text_); }
    std::string str() const { return text_.str(); }
    bool has(const std::string& s) const { return str().find(s) != std::string::npos; }

private:
    OpenMesh::mostream& stream_;
    std::ostringstream text_;
};

}  // namespace om_test

#endif
