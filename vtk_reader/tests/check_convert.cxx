// SPDX-License-Identifier: BSD-3-Clause
// `3dsc convert` end to end: convert a file, read the output back with VTK's
// own reader for that format, and compare it with vtk3DSReader's output.
//   check_convert 3DSC IN WORKDIR EXT      one format
//   check_convert 3DSC --errors DATA WORKDIR   failures and their messages
#include "vtk3DSReader.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkStringArray.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPartitionedDataSetCollectionReader.h"
#include "vtkXMLPolyDataReader.h"

#include <cfloat>
#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "test_support.hpp"

namespace
{

struct Run
{
  int status = -1;
  std::string output;
};

Run Command(const std::string& cmd)
{
  Run r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p)
    return r;
  char buf[512];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

struct Totals
{
  long blocks = 0, points = 0, cells = 0;
  bool tcoords = true, normals = true;
  double bounds[6] = { DBL_MAX, -DBL_MAX, DBL_MAX, -DBL_MAX, DBL_MAX, -DBL_MAX };

  void Add(vtkPolyData* pd)
  {
    ++blocks;
    points += pd->GetNumberOfPoints();
    cells += pd->GetNumberOfCells();
    tcoords = tcoords && pd->GetPointData()->GetTCoords() != nullptr;
    normals = normals && pd->GetPointData()->GetNormals() != nullptr;
    if (pd->GetNumberOfPoints() == 0)
      return;
    double b[6];
    pd->GetBounds(b);
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
    }
  }
  void AddTree(vtkDataObjectTree* tree)
  {
    auto it = vtk::TakeSmartPointer(tree->NewTreeIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
        Add(pd);
  }
};

template <class Reader>
vtkSmartPointer<vtkDataObject> ReadBack(const std::string& path)
{
  vtkNew<Reader> r;
  r->SetFileName(path.c_str());
  r->Update();
  return r->GetOutputDataObject(0);
}

int CheckFormat(const std::string& tool, const std::string& in, const std::string& work, const std::string& ext)
{
  const std::string out = work + "/converted." + ext;
  std::remove(out.c_str());
  Run run = Command("'" + tool + "' convert '" + in + "' '" + out + "'");
  t3::check_eq(run.status, 0, "3dsc convert to ." + ext + " exits 0 (" + run.output + ")");

  vtkNew<vtk3DSReader> source;
  source->SetFileName(in.c_str());
  source->Update();
  Totals want;
  want.AddTree(source->GetOutput());

  vtkSmartPointer<vtkDataObject> back;
  if (ext == "vtpc")
    back = ReadBack<vtkXMLPartitionedDataSetCollectionReader>(out);
  else if (ext == "vtm")
    back = ReadBack<vtkXMLMultiBlockDataReader>(out);
  else if (ext == "vtp")
    back = ReadBack<vtkXMLPolyDataReader>(out);
  else if (ext == "vtk")
    back = ReadBack<vtkPolyDataReader>(out);
  else if (ext == "ply")
    back = ReadBack<vtkPLYReader>(out);
  else if (ext == "stl")
    back = ReadBack<vtkSTLReader>(out);
  else
    back = ReadBack<vtkOBJReader>(out);
  Totals got;
  if (auto* tree = vtkDataObjectTree::SafeDownCast(back))
    got.AddTree(tree);
  else if (auto* pd = vtkPolyData::SafeDownCast(back))
    got.Add(pd);
  if (!t3::check(got.blocks > 0, "." + ext + " reads back"))
    return t3::finish("check_convert");

  const bool whole = ext == "vtpc" || ext == "vtm";
  t3::check_eq(got.blocks, whole ? want.blocks : 1L, "." + ext + " blocks");
  t3::check_eq(got.cells, want.cells, "." + ext + " triangles");
  // STL and OBJ readers rebuild the points (merged, or one per corner).
  if (ext != "stl" && ext != "obj")
    t3::check_eq(got.points, want.points, "." + ext + " points");
  for (int k = 0; k < 6; ++k)
    t3::check_near(got.bounds[k], want.bounds[k], 1e-5 * std::max(1.0, std::fabs(want.bounds[k])),
      "." + ext + " bounds[" + std::to_string(k) + "]");
  if (ext == "vtpc" || ext == "vtm" || ext == "vtp" || ext == "vtk" || ext == "obj")
    t3::check(got.tcoords == want.tcoords && got.normals == want.normals, "." + ext + " keeps TCoords and Normals");
  if (ext == "vtp" || ext == "vtk")
  {
    auto* pd = vtkPolyData::SafeDownCast(back);
    t3::check(pd->GetCellData()->GetArray("MaterialIndex") && pd->GetCellData()->GetArray("ObjectIndex"),
      "." + ext + " keeps the cell arrays");
    t3::check(vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("MaterialNames")) != nullptr,
      "." + ext + " keeps the material table");
  }
  if (ext == "vtpc")
  {
    auto* c = vtkPartitionedDataSetCollection::SafeDownCast(back);
    auto* orig = source->GetOutput();
    for (unsigned i = 0; c && i < c->GetNumberOfPartitionedDataSets(); ++i)
    {
      const char* name = c->HasMetaData(i) ? c->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()) : nullptr;
      t3::check(name && std::string(name) == orig->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()),
        ".vtpc keeps partition names");
    }
  }
  return t3::finish("check_convert");
}

int CheckErrors(const std::string& tool, const std::string& data, const std::string& work)
{
  Run r = Command("'" + tool + "' convert '" + data + "/invalid/utf8-mangled/portalgun.3ds' '" + work + "/x.vtp'");
  t3::check_eq(r.status, 1, "damaged input exits 1");
  t3::check(r.output.find("3dsc convert: Cannot read") != std::string::npos &&
      r.output.find(": offset 190864 (0x2E990): 4D4D/0001: ") != std::string::npos,
    "damaged input: the core's message: " + r.output);
  r = Command("'" + tool + "' convert '" + data + "/assimp/models/3DS/test1.3ds' '" + work + "/x.xyz'");
  t3::check(r.status == 2 && r.output.find("unknown output extension 'xyz'") != std::string::npos,
    "unknown extension exits 2: " + r.output);
  r = Command("'" + tool + "' convert '" + work + "/missing.3ds' '" + work + "/x.vtp'");
  t3::check(r.status == 1 && r.output.find("cannot open") != std::string::npos, "missing input: " + r.output);
  r = Command("'" + tool + "' convert '" + data + "/assimp/models/3DS/test1.3ds' '" + work + "/no/such/dir/x.vtp'");
  t3::check(r.status == 1 && r.output.find("cannot write") != std::string::npos, "unwritable output: " + r.output);
  r = Command("'" + tool + "' convert");
  t3::check(r.status == 2 && r.output.find("usage: 3dsc convert") != std::string::npos, "usage: " + r.output);
  // A 3dsc with no 3dsc-convert beside it or on PATH says how to get one.
  r = Command("mkdir -p '" + work + "/alone' && cp '" + tool + "' '" + work + "/alone/3dsc' && PATH=/usr/bin:/bin '" +
    work + "/alone/3dsc' convert a.3ds b.vtp");
  t3::check(r.status == 2 && r.output.find("-DLIB3DSC_BUILD_VTK=ON") != std::string::npos,
    "3dsc alone explains: " + r.output);
  return t3::finish("check_convert");
}

} // namespace

int main(int argc, char** argv)
{
  if (argc == 5 && std::string(argv[2]) == "--errors")
    return CheckErrors(argv[1], argv[3], argv[4]);
  if (argc == 5)
    return CheckFormat(argv[1], argv[2], argv[3], argv[4]);
  std::fprintf(stderr, "usage: check_convert 3DSC IN WORKDIR EXT | 3DSC --errors DATA WORKDIR\n");
  return 2;
}
