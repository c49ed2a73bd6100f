// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSRangeCache.h"

#include "vtk3DSParallel.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationInformationVectorKey.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>
#include <vtkTypeTraits.h>

#include <lib3dsc/cpu.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <unordered_set>
#include <vector>

namespace
{
// The most components an array of ours has (MeshMatrix: 12, NodeMatrix: 16).
constexpr int MaxComponents = 16;

// One block of tuples' share of every range.
struct Ranges
{
  double all[MaxComponents][2];
  double finite[MaxComponents][2];
  double norm[2], finiteNorm[2]; // of the squared L2 norm
  Ranges()
  {
    for (int c = 0; c < MaxComponents; ++c)
    {
      all[c][0] = finite[c][0] = VTK_DOUBLE_MAX;
      all[c][1] = finite[c][1] = VTK_DOUBLE_MIN;
    }
    norm[0] = finiteNorm[0] = VTK_DOUBLE_MAX;
    norm[1] = finiteNorm[1] = VTK_DOUBLE_MIN;
  }
  void Widen(double r[2], double v)
  {
    r[0] = std::min(r[0], v);
    r[1] = std::max(r[1], v);
  }
  // o's range into r, unless o found nothing (its sentinels, low above high)
  void WidenBy(double r[2], const double o[2])
  {
    if (o[0] <= o[1])
    {
      Widen(r, o[0]);
      Widen(r, o[1]);
    }
  }
  void Merge(const Ranges& o, int nc)
  {
    for (int c = 0; c < nc; ++c)
    {
      WidenBy(all[c], o.all[c]);
      WidenBy(finite[c], o.finite[c]);
    }
    WidenBy(norm, o.norm);
    WidenBy(finiteNorm, o.finiteNorm);
  }
};

// As vtkDataArray computes them: NaN is left out of every range, infinities
// out of the finite ones; a norm counts when it is not NaN (finite: when it
// is finite).
template <typename T>
void Scan(const T* v, vtkIdType begin, vtkIdType end, int nc, Ranges& r)
{
  for (vtkIdType t = begin; t < end; ++t)
  {
    const T* tuple = v + t * nc;
    double squared = 0;
    for (int c = 0; c < nc; ++c)
    {
      const double x = static_cast<double>(tuple[c]);
      squared += x * x;
      if (std::isnan(x))
      {
        continue;
      }
      r.Widen(r.all[c], x);
      if (std::isfinite(x))
      {
        r.Widen(r.finite[c], x);
      }
    }
    if (!std::isnan(squared))
    {
      r.Widen(r.norm, squared);
      if (std::isfinite(squared))
      {
        r.Widen(r.finiteNorm, squared);
      }
    }
  }
}

// The same for float tuples of NC components with no NaN or infinity, in
// one pass of compares and selects (the common case, and most of a time
// step's cost): false, with r unchanged, when the block holds a value that is
// not finite, which Scan then takes.  Ties keep the earlier value, as
// std::min / std::max in Scan do, so the results are Scan's bit for bit.
// Integer tuples take it (never NaN or infinite: it never fails); float
// tuples ScanFiniteFloat, its results in fewer steps.
template <int NC, typename T>
bool ScanFinite(const T* v, vtkIdType begin, vtkIdType end, Ranges& r)
{
  double lo[NC], hi[NC], nlo = r.norm[0], nhi = r.norm[1];
  for (int c = 0; c < NC; ++c)
  {
    lo[c] = r.all[c][0];
    hi[c] = r.all[c][1];
  }
  float bad = 0.0f; // x - x is 0 for a finite x, NaN otherwise
  for (vtkIdType t = begin; t < end; ++t)
  {
    const T* tuple = v + t * NC;
    double squared = 0;
    for (int c = 0; c < NC; ++c)
    {
      const T f = tuple[c];
      if (std::is_floating_point<T>::value)
      {
        bad += float(f - f);
      }
      const double x = double(f);
      squared += x * x;
      lo[c] = x < lo[c] ? x : lo[c];
      hi[c] = hi[c] < x ? x : hi[c];
    }
    nlo = squared < nlo ? squared : nlo;
    nhi = nhi < squared ? squared : nhi;
  }
  if (bad != 0.0f || bad != bad)
  {
    return false;
  }
  for (int c = 0; c < NC; ++c)
  {
    r.all[c][0] = r.finite[c][0] = lo[c];
    r.all[c][1] = r.finite[c][1] = hi[c];
  }
  r.norm[0] = r.finiteNorm[0] = nlo;
  r.norm[1] = r.finiteNorm[1] = nhi;
  return true;
}

// The first zero of component c in the block (0.0 if none): which of +0 and
// -0 a min or max of zero is, as the sequential scan keeps the first.
template <int NC>
double FirstZero(const float* v, vtkIdType begin, vtkIdType end, int c)
{
  for (vtkIdType t = begin; t < end; ++t)
  {
    if (v[t * NC + c] == 0.0f)
    {
      return double(v[t * NC + c]);
    }
  }
  return 0.0;
}

#ifdef LIB3DSC_X86_AVX2
// Float triples 4 at a time, x, y and z each in a vector: their min, max,
// bad sum and squared norms' min and max (as ScanFiniteFloat's lanes keep
// them) into lane 0 of lo, hi, bad, nlo and nhi.  Returns the tuples it
// took (a multiple of 4).
LIB3DSC_AVX2 vtkIdType ScanTriplesAvx2(
  const float* v, vtkIdType begin, vtkIdType end, float* lo, float* hi, float* bad, double* nlo, double* nhi)
{
  const float inf = std::numeric_limits<float>::infinity();
  __m128 vlo[3], vhi[3], vbad[3];
  for (int c = 0; c < 3; ++c)
  {
    vlo[c] = _mm_set1_ps(inf);
    vhi[c] = _mm_set1_ps(-inf);
    vbad[c] = _mm_setzero_ps();
  }
  __m256d vnlo = _mm256_set1_pd(double(inf)), vnhi = _mm256_set1_pd(-double(inf));
  vtkIdType t = begin;
  for (; t + 4 <= end; t += 4)
  {
    __m128 f[3];
    lib3dsc::load_triples4(v + 3 * t, f);
    const __m256d x = _mm256_cvtps_pd(f[0]), y = _mm256_cvtps_pd(f[1]), z = _mm256_cvtps_pd(f[2]);
    const __m256d squared =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)), _mm256_mul_pd(z, z));
    for (int c = 0; c < 3; ++c)
    {
      vbad[c] = _mm_add_ps(vbad[c], _mm_sub_ps(f[c], f[c]));
      vlo[c] = _mm_min_ps(f[c], vlo[c]);
      vhi[c] = _mm_max_ps(f[c], vhi[c]);
    }
    vnlo = _mm256_min_pd(squared, vnlo);
    vnhi = _mm256_max_pd(squared, vnhi);
  }
  alignas(32) float fl[3][4], fh[3][4], fb[3][4];
  alignas(32) double dl[4], dh[4];
  for (int c = 0; c < 3; ++c)
  {
    _mm_store_ps(fl[c], vlo[c]);
    _mm_store_ps(fh[c], vhi[c]);
    _mm_store_ps(fb[c], vbad[c]);
  }
  _mm256_store_pd(dl, vnlo);
  _mm256_store_pd(dh, vnhi);
  for (int i = 0; i < 4; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], fl[c][i]);
      hi[c] = std::max(hi[c], fh[c][i]);
      bad[c] += fb[c][i];
    }
    nlo[0] = std::min(nlo[0], dl[i]);
    nhi[0] = std::max(nhi[0], dh[i]);
  }
  return t - begin;
}
#endif

// ScanFinite's results for float tuples, 8 tuples a step in lanes the
// compiler turns into vector compares and selects.  The lanes find the same
// values in another order; for finite values only the sign of a zero could
// tell, and that is taken from the block's first zero, as Scan takes it.
// The squared norms are summed per tuple in Scan's order, so they are its
// own; none is -0 or NaN, and their min and max are order-free.
template <int NC>
bool ScanFiniteFloat(const float* v, vtkIdType begin, vtkIdType end, Ranges& r)
{
  constexpr int Lanes = 8, W = Lanes * NC;
  const float inf = std::numeric_limits<float>::infinity();
  float lo[W], hi[W], bad[W];
  double nlo[Lanes], nhi[Lanes];
  for (int k = 0; k < W; ++k)
  {
    lo[k] = inf;
    hi[k] = -inf;
    bad[k] = 0.0f;
  }
  for (int j = 0; j < Lanes; ++j)
  {
    nlo[j] = double(inf);
    nhi[j] = -double(inf);
  }
  vtkIdType t = begin;
#ifdef LIB3DSC_X86_AVX2
  if (NC == 3 && lib3dsc::cpu_has_avx2())
  {
    t += ScanTriplesAvx2(v, begin, end, lo, hi, bad, nlo, nhi);
  }
#endif
  for (; t + Lanes <= end; t += Lanes)
  {
    const float* x = v + t * NC;
    double squares[W];
    for (int k = 0; k < W; ++k)
    {
      bad[k] += x[k] - x[k]; // 0 for a finite value, NaN otherwise
      lo[k] = x[k] < lo[k] ? x[k] : lo[k];
      hi[k] = hi[k] < x[k] ? x[k] : hi[k];
      squares[k] = double(x[k]) * double(x[k]);
    }
    for (int j = 0; j < Lanes; ++j)
    {
      double squared = squares[j * NC];
      for (int c = 1; c < NC; ++c)
      {
        squared += squares[j * NC + c];
      }
      nlo[j] = squared < nlo[j] ? squared : nlo[j];
      nhi[j] = nhi[j] < squared ? squared : nhi[j];
    }
  }
  for (; t < end; ++t) // the last tuples into lane 0
  {
    double squared = 0;
    for (int c = 0; c < NC; ++c)
    {
      const float f = v[t * NC + c];
      bad[c] += f - f;
      lo[c] = f < lo[c] ? f : lo[c];
      hi[c] = hi[c] < f ? f : hi[c];
      squared += double(f) * double(f);
    }
    nlo[0] = squared < nlo[0] ? squared : nlo[0];
    nhi[0] = nhi[0] < squared ? squared : nhi[0];
  }
  for (int k = 0; k < W; ++k)
  {
    if (bad[k] != 0.0f)
    {
      return false;
    }
  }
  if (t == begin)
  {
    return true; // no tuples
  }
  for (int c = 0; c < NC; ++c)
  {
    float l = lo[c], h = hi[c];
    for (int j = 1; j < Lanes; ++j)
    {
      l = std::min(l, lo[j * NC + c]);
      h = std::max(h, hi[j * NC + c]);
    }
    double dl = l == 0.0f ? FirstZero<NC>(v, begin, end, c) : double(l);
    double dh = h == 0.0f ? FirstZero<NC>(v, begin, end, c) : double(h);
    // after what r held, as the sequential scan would start from it
    r.all[c][0] = r.finite[c][0] = dl < r.all[c][0] ? dl : r.all[c][0];
    r.all[c][1] = r.finite[c][1] = r.all[c][1] < dh ? dh : r.all[c][1];
  }
  double nl = nlo[0], nh = nhi[0];
  for (int j = 1; j < Lanes; ++j)
  {
    nl = std::min(nl, nlo[j]);
    nh = std::max(nh, nhi[j]);
  }
  r.norm[0] = r.finiteNorm[0] = nl < r.norm[0] ? nl : r.norm[0];
  r.norm[1] = r.finiteNorm[1] = r.norm[1] < nh ? nh : r.norm[1];
  return true;
}

// On x86-64 with GCC, the float scans are built twice, for AVX2 and for any
// CPU, and the loader picks one; triples take ScanTriplesAvx2 on AVX2.  No
// FMA, and the squared norms get Scan's operations in its order: the
// results are the same bit for bit on every CPU.
#ifdef LIB3DSC_X86_AVX2
#define VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VECTOR_CLONES
#endif

VECTOR_CLONES bool ScanFloats1(const float* v, vtkIdType begin, vtkIdType end, Ranges& r)
{
  return ScanFiniteFloat<1>(v, begin, end, r);
}

VECTOR_CLONES bool ScanFloats2(const float* v, vtkIdType begin, vtkIdType end, Ranges& r)
{
  return ScanFiniteFloat<2>(v, begin, end, r);
}

VECTOR_CLONES bool ScanFloats3(const float* v, vtkIdType begin, vtkIdType end, Ranges& r)
{
  return ScanFiniteFloat<3>(v, begin, end, r);
}

template <int NC, typename T>
bool ScanFiniteAny(const T* v, vtkIdType begin, vtkIdType end, Ranges& r)
{
  if constexpr (std::is_same<T, float>::value)
  {
    return NC == 1 ? ScanFloats1(v, begin, end, r)
                   : NC == 2 ? ScanFloats2(v, begin, end, r) : ScanFloats3(v, begin, end, r);
  }
  else
  {
    return ScanFinite<NC>(v, begin, end, r);
  }
}

// Float and integer tuples of 1-3 components in one pass when they can;
// double (whose squares ScanFinite's float check cannot vouch for) and wider
// tuples by Scan.
template <typename T>
void ScanBlock(const T* v, vtkIdType begin, vtkIdType end, int nc, Ranges& r)
{
  const bool fast = std::is_integral<T>::value || std::is_same<T, float>::value;
  const bool done = fast &&
    ((nc == 3 && ScanFiniteAny<3>(v, begin, end, r)) || (nc == 2 && ScanFiniteAny<2>(v, begin, end, r)) ||
      (nc == 1 && ScanFiniteAny<1>(v, begin, end, r)));
  if (!done)
  {
    Scan(v, begin, end, nc, r);
  }
}

template <typename T>
Ranges Compute(const T* v, vtkIdType tuples, int nc, bool parallel)
{
  // Blocks of about 64 K values: big enough to amortise a task, small
  // enough to spread an array over every core.
  const vtkIdType block = std::max<vtkIdType>(1, (vtkIdType(1) << 16) / nc);
  const vtkIdType blocks = (tuples + block - 1) / block;
  std::vector<Ranges> part(static_cast<size_t>(blocks));
  auto scan = [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType b = first; b < last; ++b)
    {
      ScanBlock(v, b * block, std::min(tuples, (b + 1) * block), nc, part[static_cast<size_t>(b)]);
    }
  };
  if (parallel)
  {
    vtkSMPTools::For(0, blocks, 1, scan);
  }
  else
  {
    scan(0, blocks);
  }
  // the same blocks merged in the same order: serial and parallel agree bit for bit
  Ranges total;
  for (const Ranges& p : part)
  {
    total.Merge(p, nc);
  }
  return total;
}

void Store(vtkInformation* info, vtkInformationInformationVectorKey* key, const double (*r)[2], int nc)
{
  vtkNew<vtkInformationVector> perComponent;
  perComponent->SetNumberOfInformationObjects(nc);
  for (int c = 0; c < nc; ++c)
  {
    perComponent->GetInformationObject(c)->Set(vtkDataArray::COMPONENT_RANGE(), r[c], 2);
  }
  info->Set(key, perComponent);
}

template <typename T>
bool FillAs(vtkDataArray* a, bool parallel)
{
  auto* typed = vtkAOSDataArrayTemplate<T>::FastDownCast(a);
  if (!typed)
  {
    return false;
  }
  const int nc = a->GetNumberOfComponents();
  const vtkIdType tuples = a->GetNumberOfTuples();
  Ranges r = Compute(typed->GetPointer(0), tuples, nc, parallel);
  for (double* n : { r.norm, r.finiteNorm })
  {
    if (n[0] <= n[1] || tuples > 0) // the cache holds norms, the scan squared ones
    {
      n[0] = std::sqrt(n[0]); // as VTK: sqrt of its sentinels where no norm counts
      n[1] = std::sqrt(n[1]);
    }
  }
  for (int c = 0; c < nc && tuples > 0; ++c)
  {
    for (double* range : { r.all[c], r.finite[c] })
    {
      if (range[0] > range[1]) // nothing counted (NaN only): VTK's sentinels are the type's
      {
        range[0] = double(vtkTypeTraits<T>::Max());
        range[1] = double(vtkTypeTraits<T>::Min());
      }
    }
  }
  vtkInformation* info = a->GetInformation();
  Store(info, vtkAbstractArray::PER_COMPONENT(), r.all, nc);
  Store(info, vtkAbstractArray::PER_FINITE_COMPONENT(), r.finite, nc);
  info->Set(vtkDataArray::L2_NORM_RANGE(), r.norm, 2);
  info->Set(vtkDataArray::L2_NORM_FINITE_RANGE(), r.finiteNorm, 2);
  return true;
}

// The arrays of an output whose caches are not current, each once (field
// arrays such as the material table are shared by many partitions).
struct Pending
{
  std::vector<vtkDataArray*> arrays;
  std::unordered_set<vtkDataArray*> seen;
  void Add(vtkDataArray* a) // NULL for string arrays
  {
    if (a && !vtk3ds::RangeCachesCurrent(a) && seen.insert(a).second)
    {
      arrays.push_back(a);
    }
  }
  void AddFields(vtkFieldData* fd)
  {
    for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i)
    {
      this->Add(fd->GetArray(i));
    }
  }
  void AddDataSet(vtkDataSet* ds)
  {
    if (auto* ps = vtkPointSet::SafeDownCast(ds))
    {
      this->Add(ps->GetPoints() ? ps->GetPoints()->GetData() : nullptr);
    }
    this->AddFields(ds->GetPointData());
    this->AddFields(ds->GetCellData());
    this->AddFields(ds->GetFieldData());
  }
};

}

namespace vtk3ds
{
void FillRangeCaches(vtkDataArray* a, bool parallel)
{
  if (!a || a->GetNumberOfComponents() > MaxComponents || RangeCachesCurrent(a))
  {
    return;
  }
  // the types the reader makes; any other array is left to VTK
  const bool p = parallel;
  FillAs<float>(a, p) || FillAs<double>(a, p) || FillAs<int>(a, p) || FillAs<unsigned int>(a, p) ||
    FillAs<unsigned short>(a, p) || FillAs<short>(a, p) || FillAs<unsigned char>(a, p) ||
    FillAs<long long>(a, p) || FillAs<long>(a, p) || FillAs<unsigned long long>(a, p) ||
    FillAs<unsigned long>(a, p);
}

bool RangeCachesCurrent(vtkDataArray* a)
{
  vtkInformation* info = a->HasInformation() ? a->GetInformation() : nullptr;
  return info && info->Has(vtkDataArray::L2_NORM_FINITE_RANGE()) && a->GetMTime() <= info->GetMTime();
}

void FillRangeCaches(vtkDataObject* output, bool parallel)
{
  Pending pending;
  if (auto* ds = vtkDataSet::SafeDownCast(output))
  {
    pending.AddDataSet(ds);
  }
  else if (auto* cds = vtkCompositeDataSet::SafeDownCast(output))
  {
    pending.AddFields(cds->GetFieldData());
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        pending.AddDataSet(leaf);
      }
    }
  }
  const std::vector<vtkDataArray*>& arrays = pending.arrays;
  ForEachBySize(
    arrays.size(), parallel, [&](size_t i) { return arrays[i]->GetNumberOfValues(); },
    [&](size_t i) { FillRangeCaches(arrays[i], true); }, [&](size_t i) { FillRangeCaches(arrays[i], false); });
}
}
