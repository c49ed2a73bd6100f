// SPDX-License-Identifier: BSD-3-Clause
// 3dsc-convert: read a .3ds/.prj/.mli with vtk3DSReader and write it with
// VTK's own writers, chosen by the output's extension.  `3dsc convert` runs it.
// Exit status: 0 written, 1 an input the reader refuses, 2 usage or an
// output that cannot be written.
#include "vtk3DSReader.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkConvertToMultiBlockDataSet.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkOutputWindow.h"
#include "vtkPLYWriter.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPartitionedDataSetCollectionWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{

const char usage_text[] =
  "usage: 3dsc convert [--no-normals] [--strict] [--frame F | --as-stored] IN OUT\n"
  "  writes IN (.3ds, .prj, .mli) as OUT, by OUT's extension:\n"
  "    .vtpc .vtm          the whole collection (one block per drawn mesh)\n"
  "    .vtp .vtk .ply .stl .obj   all drawn meshes merged into one\n"
  "  placed by the keyframer (instances included) at the segment start, or:\n"
  "  --frame F     at frame F (fractional frames interpolate)\n"
  "  --as-stored   the file's vertices, one block per mesh\n"
  "  --no-normals  no smoothing-group normals (and no vertex split)\n"
  "  --strict      fail on anything lenient reading would survive\n";

// Keeps the first VTK error or warning text, instead of VTK's log output.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string& slot = event == vtkCommand::ErrorEvent ? this->Error : this->Warning;
    if (slot.empty() && data)
    {
      // "ERROR: In FILE, line N\nclass (0x...): text": keep the text.
      slot = static_cast<const char*>(data);
      const size_t line = slot.find('\n');
      const size_t text = slot.find("): ", line == std::string::npos ? 0 : line);
      if (text != std::string::npos)
        slot.erase(0, text + 3);
      while (!slot.empty() && (slot.back() == '\n' || slot.back() == ' '))
        slot.pop_back();
    }
  }
  void Watch(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  std::string Error, Warning;
};

std::string Extension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Every partition in one polydata; "ObjectIndex" says which mesh a cell came
// from.  Point arrays missing from some meshes (TCoords) are dropped by the append.
vtkSmartPointer<vtkPolyData> Merge(vtkPartitionedDataSetCollection* c)
{
  vtkNew<vtkAppendPolyData> append;
  for (unsigned i = 0; i < c->GetNumberOfPartitionedDataSets(); ++i)
  {
    vtkPartitionedDataSet* p = c->GetPartitionedDataSet(i);
    vtkPolyData* pd = p && p->GetNumberOfPartitions() ? vtkPolyData::SafeDownCast(p->GetPartition(0)) : nullptr;
    if (!pd)
      continue;
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(pd);
    vtkNew<vtkIntArray> object;
    object->SetName("ObjectIndex");
    object->SetNumberOfTuples(pd->GetNumberOfCells());
    object->FillValue(int(i));
    copy->GetCellData()->AddArray(object);
    append->AddInputData(copy);
  }
  auto merged = vtkSmartPointer<vtkPolyData>::New();
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    merged->ShallowCopy(append->GetOutput());
  }
  merged->SetFieldData(c->GetFieldData());
  return merged;
}

// Sets the writer's input and file name, writes; false with a message on failure.
template <class Writer>
bool Write(Writer* w, vtkDataObject* data, const std::string& path, MessageCatcher* messages)
{
  messages->Watch(w);
  w->SetFileName(path.c_str());
  w->SetInputDataObject(data);
  const int ok = w->Write();
  return ok == 1 && w->GetErrorCode() == 0 && messages->Error.empty();
}

// A whole argument as a finite number, or false.
bool ParseFrame(const std::string& text, double& frame)
{
  char* end = nullptr;
  frame = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(frame);
}

} // namespace

int main(int argc, char** argv)
{
  bool normals = true, strict = false, asStored = false, atFrame = false;
  double frame = 0;
  std::string in, out;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--no-normals")
      normals = false;
    else if (a == "--strict")
      strict = true;
    else if (a == "--as-stored")
      asStored = true;
    else if (a == "--frame" || a.rfind("--frame=", 0) == 0)
    {
      const bool joined = a.size() > 7;
      if ((!joined && i + 1 >= argc) || !ParseFrame(joined ? a.substr(8) : std::string(argv[++i]), frame))
      {
        std::fputs("3dsc convert: --frame needs a number\n", stderr);
        std::fputs(usage_text, stderr);
        return 2;
      }
      atFrame = true;
    }
    else if (a == "-h" || a == "--help")
    {
      std::fputs(usage_text, stdout);
      return 0;
    }
    else if (!a.empty() && a[0] == '-')
    {
      std::fputs(usage_text, stderr);
      return 2;
    }
    else if (in.empty())
      in = a;
    else if (out.empty())
      out = a;
    else
    {
      std::fputs(usage_text, stderr);
      return 2;
    }
  }
  if (asStored && atFrame)
  {
    std::fputs("3dsc convert: --frame places by the keyframer, --as-stored does not: give one\n", stderr);
    std::fputs(usage_text, stderr);
    return 2;
  }
  const std::string ext = Extension(out);
  static const char* const known[] = { "vtpc", "vtm", "vtp", "vtk", "ply", "stl", "obj" };
  if (in.empty() || out.empty() || std::none_of(std::begin(known), std::end(known),
                                     [&](const char* k) { return ext == k; }))
  {
    if (!out.empty())
      std::fprintf(stderr, "3dsc convert: %s: unknown output extension '%s'\n", out.c_str(), ext.c_str());
    std::fputs(usage_text, stderr);
    return 2;
  }

  // Messages go through MessageCatcher; the pipeline's own follow-up lines are noise here.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<MessageCatcher> messages;
  vtkNew<vtk3DSReader> reader;
  messages->Watch(reader);
  reader->SetFileName(in.c_str());
  reader->SetComputeNormals(normals);
  reader->SetStrict(strict);
  if (asStored)
    reader->SetPlacementToAsStored();
  if (atFrame)
    reader->UpdateTimeStep(frame); // a file that does not animate is the same at every frame
  else
    reader->Update();
  if (reader->GetErrorCode() != 0 || !messages->Error.empty())
  {
    std::fprintf(stderr, "3dsc convert: %s\n", messages->Error.c_str());
    return 1;
  }
  if (!messages->Warning.empty())
    std::fprintf(stderr, "3dsc convert: warning: %s\n", messages->Warning.c_str());
  messages->Warning.clear();

  vtkPartitionedDataSetCollection* collection = reader->GetOutput();
  bool ok = false;
  if (ext == "vtpc")
  {
    vtkNew<vtkXMLPartitionedDataSetCollectionWriter> w;
    ok = Write(w.Get(), collection, out, messages.Get());
  }
  else if (ext == "vtm")
  {
    vtkNew<vtkConvertToMultiBlockDataSet> convert;
    convert->SetInputData(collection);
    convert->Update();
    vtkNew<vtkXMLMultiBlockDataWriter> w;
    ok = Write(w.Get(), convert->GetOutput(), out, messages.Get());
  }
  else
  {
    vtkSmartPointer<vtkPolyData> merged = Merge(collection);
    if (ext == "vtp")
    {
      vtkNew<vtkXMLPolyDataWriter> w;
      ok = Write(w.Get(), merged, out, messages.Get());
    }
    else if (ext == "vtk")
    {
      vtkNew<vtkPolyDataWriter> w;
      w->SetFileTypeToBinary();
      ok = Write(w.Get(), merged, out, messages.Get());
    }
    else if (ext == "ply")
    {
      vtkNew<vtkPLYWriter> w;
      w->SetFileTypeToBinary();
      ok = Write(w.Get(), merged, out, messages.Get());
    }
    else if (ext == "stl")
    {
      vtkNew<vtkSTLWriter> w;
      w->SetFileTypeToBinary();
      ok = Write(w.Get(), merged, out, messages.Get());
    }
    else
    {
      // VTK 9.1's vtkOBJWriter dereferences a "MaterialIds" cell array whenever
      // "MaterialNames" is in the field data; OBJ holds no material table anyway.
      vtkNew<vtkFieldData> fd;
      fd->ShallowCopy(merged->GetFieldData());
      fd->RemoveArray("MaterialNames");
      merged->SetFieldData(fd);
      vtkNew<vtkOBJWriter> w;
      ok = Write(w.Get(), merged, out, messages.Get());
    }
  }
  if (!ok)
  {
    std::fprintf(stderr, "3dsc convert: cannot write %s%s%s\n", out.c_str(),
      messages->Error.empty() ? "" : ": ", messages->Error.c_str());
    return 2; // I/O, as the CLI's other commands: 1 is for a bad input

  }
  return 0;
}
