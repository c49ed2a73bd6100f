// SPDX-License-Identifier: BSD-3-Clause
// The range caches the reader fills: present on every numeric array of its
// output, and equal to what VTK computes on a copy of the same values
// without them (per component, finite, L2 norm, finite L2 norm).  Hand-made
// arrays with NaN, infinities, one component and no tuples first; then every
// data file, and an animated one after a change of time step.
#include "vtk3DSPoints.h"
#include "vtk3DSRangeCache.h"
#include "vtk3DSReader.h"

#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace
{
int checkedArrays = 0, checkedBounds = 0;

// a's values in a new array of its type, without its information
vtkSmartPointer<vtkDataArray> Copy(vtkDataArray* a)
{
  vtkSmartPointer<vtkDataArray> b;
  b.TakeReference(a->NewInstance());
  b->SetNumberOfComponents(a->GetNumberOfComponents());
  b->SetNumberOfTuples(a->GetNumberOfTuples());
  if (a->GetNumberOfValues() > 0)
  {
    std::memcpy(b->GetVoidPointer(0), a->GetVoidPointer(0),
      size_t(a->GetNumberOfValues()) * size_t(a->GetDataTypeSize()));
  }
  return b;
}

// equal, or both NaN (VTK's norm range where no norm counts); not a zero's
// sign, which VTK's own finite ranges leave to its threads' merge order
bool Same(double x, double y)
{
  return x == y || (std::isnan(x) && std::isnan(y));
}

// a's caches are there and hold what VTK computes for the same values
void Compare(vtkDataArray* a, const std::string& what)
{
  vtkInformation* info = a->HasInformation() ? a->GetInformation() : nullptr;
  const bool cached = info && info->Has(vtkAbstractArray::PER_COMPONENT()) &&
    info->Has(vtkAbstractArray::PER_FINITE_COMPONENT()) && info->Has(vtkDataArray::L2_NORM_RANGE()) &&
    info->Has(vtkDataArray::L2_NORM_FINITE_RANGE());
  if (!t3::check(cached, what + ": range caches filled"))
  {
    return;
  }
  auto fresh = Copy(a);
  bool same = true;
  for (int c = -1; c < a->GetNumberOfComponents(); ++c)
  {
    double r[2], f[2], rr[2], ff[2];
    a->GetRange(r, c);
    a->GetFiniteRange(f, c);
    fresh->GetRange(rr, c);
    fresh->GetFiniteRange(ff, c);
    same = same && Same(r[0], rr[0]) && Same(r[1], rr[1]) && Same(f[0], ff[0]) && Same(f[1], ff[1]);
  }
  // still the cache answering, not a recomputation
  t3::check(same && info->Has(vtkAbstractArray::PER_COMPONENT()), what + ": cached ranges equal VTK's");
  ++checkedArrays;
}

// points' bounds as plain vtkPoints compute them from the same values
bool SameBounds(vtkPoints* points)
{
  vtkNew<vtkPoints> plain;
  plain->SetData(Copy(points->GetData()));
  double got[6], want[6];
  points->GetBounds(got);
  plain->GetBounds(want);
  return std::equal(got, got + 6, want);
}

void CompareFields(vtkFieldData* fd, const std::string& what)
{
  for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i)
  {
    if (vtkDataArray* a = fd->GetArray(i))
    {
      Compare(a, what + " " + (a->GetName() ? a->GetName() : "(unnamed)"));
    }
  }
}

void CompareOutput(vtkPartitionedDataSetCollection* out, const std::string& what)
{
  CompareFields(out->GetFieldData(), what + " collection");
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(out->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* ps = vtkPointSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ps)
    {
      continue;
    }
    const std::string part = what + " partition " + std::to_string(it->GetCurrentFlatIndex());
    if (ps->GetPoints())
    {
      Compare(ps->GetPoints()->GetData(), part + " points");
      t3::check(ps->GetPoints()->IsA("vtk3DSPoints") && SameBounds(ps->GetPoints()),
        part + ": bounds from the caches, equal to vtkPoints' own");
      ++checkedBounds;
    }
    CompareFields(ps->GetPointData(), part);
    CompareFields(ps->GetCellData(), part);
    CompareFields(ps->GetFieldData(), part);
  }
}

void CheckHandMade()
{
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(3);
    const float v[] = { 1, 2, 3, -4, nan, 6, inf, 0.5f, -7, 1e30f, 1e30f, 1e30f, -0.f, 0, 0 };
    a->SetNumberOfTuples(5);
    std::memcpy(a->GetPointer(0), v, sizeof v);
    vtk3ds::FillRangeCaches(a);
    Compare(a, "3 components with NaN, inf and 1e30");
    double r[2];
    a->GetRange(r, 0);
    t3::check(r[0] == -4 && r[1] == double(inf), "component 0 range takes inf, as VTK does");
    a->GetFiniteRange(r, 0);
    t3::check(r[0] == -4 && r[1] == 1e30f, "finite range leaves inf out");
  }
  {
    vtkNew<vtkFloatArray> a;
    const float v[] = { -3, 2, nan, -inf };
    a->SetNumberOfTuples(4);
    std::memcpy(a->GetPointer(0), v, sizeof v);
    vtk3ds::FillRangeCaches(a);
    Compare(a, "1 component");
  }
  {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(2);
    vtk3ds::FillRangeCaches(a);
    Compare(a, "no tuples");
  }
  {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(2);
    std::fill(a->GetPointer(0), a->GetPointer(0) + 6, nan);
    vtk3ds::FillRangeCaches(a);
    Compare(a, "only NaN");
  }
  {
    vtkNew<vtkFloatArray> a; // the first blocks NaN only, then values: merged over the blocks
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(60000);
    for (vtkIdType i = 0; i < 180000; ++i)
    {
      a->SetValue(i, i < 150000 ? nan : float(i % 977) - 400);
    }
    vtk3ds::FillRangeCaches(a);
    Compare(a, "NaN blocks, then values");
    double r[2];
    a->GetRange(r, 1);
    t3::check(r[0] >= -400 && r[1] <= 576, "NaN blocks leave the range to the values");
  }
  for (int first : { 3, 37, 98 }) // the sign of a zero min or max: the first zero's, as a sequential scan keeps it
  {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(100);
    for (vtkIdType i = 0; i < 100; ++i)
    {
      const bool neg = first != 37; // the first zero is -0 but at 37
      a->SetComponent(i, 0, i == first ? (neg ? -0.f : 0.f) : i == first + 1 ? (neg ? 0.f : -0.f) : float(i % 7 + 1));
      a->SetComponent(i, 1, i == first ? (neg ? 0.f : -0.f) : i == first + 1 ? (neg ? -0.f : 0.f) : -float(i % 5 + 1));
      a->SetComponent(i, 2, float(i) - 50);
    }
    vtk3ds::FillRangeCaches(a);
    Compare(a, "signed zeros, the first at " + std::to_string(first));
    double r[2], s[2];
    a->GetRange(r, 0);
    a->GetRange(s, 1);
    t3::check(r[0] == 0 && std::signbit(r[0]) == (first != 37) && s[1] == 0 && std::signbit(s[1]) == (first == 37),
      "signed zeros, the first at " + std::to_string(first) + ": min and max keep the first zero's sign");
  }
  {
    vtkNew<vtkIntArray> a;
    a->SetNumberOfTuples(3);
    a->SetValue(0, -5);
    a->SetValue(1, 7);
    a->SetValue(2, 0);
    vtk3ds::FillRangeCaches(a);
    Compare(a, "int");
  }
  {
    vtkNew<vtkUnsignedShortArray> a; // many blocks, spread over the threads
    a->SetNumberOfTuples(200000);
    for (vtkIdType i = 0; i < 200000; ++i)
    {
      a->SetValue(i, static_cast<unsigned short>(i * 7));
    }
    vtk3ds::FillRangeCaches(a);
    Compare(a, "200000 unsigned shorts");
  }
  {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(300000);
    for (vtkIdType i = 0; i < 900000; ++i)
    {
      a->SetValue(i, std::sin(float(i) * 0.37f) * 1000);
    }
    vtk3ds::FillRangeCaches(a);
    Compare(a, "300000 float triples");
    a->SetValue(0, 5000);
    a->Modified(); // VTK drops the caches of a modified array
    double r[2];
    a->GetRange(r, 0);
    t3::check(r[1] == 5000, "a modified array's range is computed again");
  }
}

// vtk3DSPoints: bounds from current caches; vtkPoints' own where the caches
// are stale or hold an infinity, or the points hold only NaN.
void CheckPointsBounds()
{
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  auto make = [](std::initializer_list<float> xyz) {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(3);
    for (float v : xyz)
      a->InsertNextValue(v);
    auto p = vtkSmartPointer<vtk3DSPoints>::New();
    p->SetData(a);
    vtk3ds::FillRangeCaches(a);
    return p;
  };
  auto p = make({ 1, 2, 3, -4, 5, 6, 7, -8, nan });
  double b[6];
  p->GetBounds(b);
  t3::check(b[0] == -4 && b[1] == 7 && b[2] == -8 && b[3] == 5 && b[4] == 3 && b[5] == 6 && SameBounds(p),
    "bounds from the caches, NaN left out as vtkPoints does");
  p->GetData()->SetComponent(0, 0, 100);
  p->GetData()->Modified(); // stale caches: computed again
  p->GetBounds(b);
  t3::check(b[1] == 100 && SameBounds(p), "a changed point array's bounds are computed again");
  auto q = make({ 1, 2, 3, inf, 5, 6 });
  t3::check(SameBounds(q), "with an infinity, vtkPoints' own bounds");
  auto n = make({ nan, nan, nan });
  t3::check(SameBounds(n), "only NaN: vtkPoints' own bounds");
}

void CheckFiles(const std::string& data)
{
  int files = 0, found = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data))
  {
    std::string ext = e.path().extension().string();
    for (char& ch : ext)
    {
      ch = char(std::tolower(static_cast<unsigned char>(ch)));
    }
    if (!e.is_regular_file() || (ext != ".3ds" && ext != ".prj") ||
      e.path().string().find("/invalid/") != std::string::npos)
    {
      continue;
    }
    ++found;
    vtkNew<vtk3DSReader> r;
    r->SetFileName(e.path().string().c_str());
    r->MaterialColorsOn(); // with every array the ParaView plugin reads
    r->ResolveTexturesOn();
    r->Update();
    if (auto* out = vtkPartitionedDataSetCollection::SafeDownCast(r->GetOutputDataObject(0)))
    {
      CompareOutput(out, e.path().filename().string());
      ++files;
    }
  }
  t3::check(found >= 40 && files == found,
    "every data file read (" + std::to_string(files) + " of " + std::to_string(found) + ")");
}

// After a change of time step the placed points are new values: their
// caches must be too.
void CheckTimeStep(const std::string& path)
{
  vtkNew<vtk3DSReader> r;
  r->SetFileName(path.c_str());
  r->MaterialColorsOn();
  r->UpdateInformation();
  vtkInformation* info = r->GetOutputInformation(0);
  const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  if (!t3::check(n > 2, path + ": animated"))
  {
    return;
  }
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  for (double t : { steps[0], steps[n / 2], steps[n - 1] })
  {
    r->UpdateTimeStep(t);
    auto* out = vtkPartitionedDataSetCollection::SafeDownCast(r->GetOutputDataObject(0));
    if (t3::check(out != nullptr, "output at frame " + std::to_string(t)))
    {
      CompareOutput(out, "frame " + std::to_string(t));
    }
  }
}
}

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: test_range_cache DATA_DIR ANIMATED_FILE\n");
    return 2;
  }
  CheckHandMade();
  CheckPointsBounds();
  CheckFiles(argv[1]);
  CheckTimeStep(argv[2]);
  t3::check(checkedArrays > 1000, "arrays compared: " + std::to_string(checkedArrays));
  t3::check(checkedBounds > 300, "bounds compared: " + std::to_string(checkedBounds));
  return tk_finish("test_range_cache");
}
