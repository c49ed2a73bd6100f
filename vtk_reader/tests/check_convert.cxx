// SPDX-License-Identifier: BSD-3-Clause
// `3dsc convert` end to end: convert a file, read the output back with VTK's
// own reader for that format, and compare it with vtk3DSReader's output.
//   check_convert 3DSC IN WORKDIR EXT      one format
//   check_convert 3DSC --errors DATA WORKDIR   failures and their messages
//   check_convert 3DSC --placement DATA WORKDIR   keyframer placement, --frame, --as-stored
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
    return tk_finish("check_convert");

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
  return tk_finish("check_convert");
}

// The totals of a vtk3DSReader run (placement and frame as `convert` is told).
Totals ReaderTotals(const std::string& in, bool asStored, const double* frame)
{
  vtkNew<vtk3DSReader> r;
  r->SetFileName(in.c_str());
  if (asStored)
    r->SetPlacementToAsStored();
  if (frame)
    r->UpdateTimeStep(*frame);
  else
    r->Update();
  Totals t;
  t.AddTree(r->GetOutput());
  return t;
}

Totals ConvertTotals(const std::string& tool, const std::string& args, const std::string& out, const std::string& what)
{
  std::remove(out.c_str());
  Run run = Command("'" + tool + "' convert " + args + " '" + out + "'");
  t3::check_eq(run.status, 0, what + ": exits 0 (" + run.output + ")");
  Totals t;
  const std::string ext = out.substr(out.rfind('.') + 1);
  vtkSmartPointer<vtkDataObject> back = ext == "vtpc" ? ReadBack<vtkXMLPartitionedDataSetCollectionReader>(out)
    : ext == "stl"                                    ? ReadBack<vtkSTLReader>(out)
                                                      : ReadBack<vtkXMLPolyDataReader>(out);
  if (auto* tree = vtkDataObjectTree::SafeDownCast(back))
    t.AddTree(tree);
  else if (auto* pd = vtkPolyData::SafeDownCast(back))
    t.Add(pd);
  return t;
}

void SameBounds(const Totals& got, const double* want, const std::string& what)
{
  for (int k = 0; k < 6; ++k)
    t3::check_near(got.bounds[k], want[k], 1e-5 * std::max(1.0, std::fabs(want[k])), what + " bounds[" + std::to_string(k) + "]");
}

// Placed by default (instances included, lib3ds's drawn counts), --as-stored
// the file's meshes, --frame F the reader's geometry at F, in whole and merged formats.
int CheckPlacement(const std::string& tool, const std::string& data, const std::string& work)
{
  const std::string city = data + "/secondreality/VISU/C/CITY.3DS";
  t3::Expected row;
  for (const t3::Expected& e : t3::read_expected(data))
    if (e.file() == "secondreality/VISU/C/CITY.3DS")
      row = e;
  Totals placed = ConvertTotals(tool, "'" + city + "'", work + "/city.vtpc", "CITY.3DS to .vtpc");
  t3::check_eq(placed.blocks, row.num("drawn_nodes"), "CITY.3DS .vtpc: a block per drawing node (57)");
  t3::check_eq(placed.cells, row.num("drawn_faces"), "CITY.3DS .vtpc: the drawn faces");
  std::vector<double> box = row.list("drawn_bbox");
  const double drawn[6] = { box.at(0), box.at(3), box.at(1), box.at(4), box.at(2), box.at(5) };
  SameBounds(placed, drawn, "CITY.3DS .vtpc: lib3ds's drawn");
  Totals merged = ConvertTotals(tool, "'" + city + "'", work + "/city.vtp", "CITY.3DS to .vtp");
  t3::check_eq(merged.cells, row.num("drawn_faces"), "CITY.3DS .vtp: the drawn faces, merged");
  Totals stored = ConvertTotals(tool, "--as-stored '" + city + "'", work + "/city-stored.vtp", "CITY.3DS --as-stored");
  t3::check_eq(stored.cells, row.num("faces"), "CITY.3DS --as-stored: the stored faces");
  std::vector<double> sbox = row.list("bbox");
  const double storedBox[6] = { sbox.at(0), sbox.at(3), sbox.at(1), sbox.at(4), sbox.at(2), sbox.at(5) };
  SameBounds(stored, storedBox, "CITY.3DS --as-stored: the stored");

  const std::string cube = data + "/assimp/models/3DS/RotatingCube.3DS";
  const double f = 37.5;
  Totals want = ReaderTotals(cube, false, &f);
  Totals start = ReaderTotals(cube, false, nullptr);
  for (const char* args : { "--frame 37.5 ", "--frame=37.5 " })
  {
    Totals at = ConvertTotals(tool, args + ("'" + cube + "'"), work + "/cube.stl", std::string("RotatingCube ") + args);
    t3::check_eq(at.cells, want.cells, std::string("RotatingCube ") + args + "cells");
    SameBounds(at, want.bounds, std::string("RotatingCube ") + args + "the reader's at frame 37.5:");
  }
  double moved = 0;
  for (int k = 0; k < 6; ++k)
    moved = std::max(moved, std::fabs(want.bounds[k] - start.bounds[k]));
  t3::check(moved > 1e-3, "RotatingCube moves between frames 0 and 37.5");

  for (const char* bad : { "--frame x", "--frame", "--frame 1e999", "--frame 3 --as-stored" })
  {
    Run r = Command("'" + tool + "' convert " + bad + " '" + cube + "' '" + work + "/x.vtp'");
    t3::check(r.status == 2 && r.output.find("usage: 3dsc convert") != std::string::npos,
      std::string("convert ") + bad + ": exits 2 with the usage (" + r.output + ")");
  }
  return tk_finish("check_convert");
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
  t3::check(r.status == 2 && r.output.find("cannot write") != std::string::npos, "unwritable output exits 2: " + r.output);
  r = Command("'" + tool + "' convert");
  t3::check(r.status == 2 && r.output.find("usage: 3dsc convert") != std::string::npos, "usage: " + r.output);
  // A 3dsc with no 3dsc-convert beside it or on PATH says how to get one.
  r = Command("mkdir -p '" + work + "/alone' && cp '" + tool + "' '" + work + "/alone/3dsc' && PATH=/usr/bin:/bin '" +
    work + "/alone/3dsc' convert a.3ds b.vtp");
  t3::check(r.status == 2 && r.output.find("-DLIB3DSC_BUILD_VTK=ON") != std::string::npos,
    "3dsc alone explains: " + r.output);
  return tk_finish("check_convert");
}

} // namespace

int main(int argc, char** argv)
{
  if (argc == 5 && std::string(argv[2]) == "--errors")
    return CheckErrors(argv[1], argv[3], argv[4]);
  if (argc == 5 && std::string(argv[2]) == "--placement")
    return CheckPlacement(argv[1], argv[3], argv[4]);
  if (argc == 5)
    return CheckFormat(argv[1], argv[2], argv[3], argv[4]);
  std::fprintf(stderr, "usage: check_convert 3DSC IN WORKDIR EXT | 3DSC --errors|--placement DATA WORKDIR\n");
  return 2;
}
