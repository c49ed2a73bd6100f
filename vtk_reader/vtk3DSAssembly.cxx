// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSAssembly.h"

#include "lib3dsc/text.hpp"

#include <map>

namespace vtk3ds
{

void BuildAssembly(vtkDataAssembly* assembly, const lib3dsc::Scene& scene,
  const std::vector<std::string>& labels, const std::vector<std::vector<unsigned>>& byNode)
{
  assembly->Initialize();
  assembly->SetRootNodeName("Scene");
  const int root = vtkDataAssembly::GetRootNode();
  std::vector<bool> placed(labels.size(), false);

  const auto& nodes = scene.nodes;
  std::map<int32_t, size_t> byId;
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    if (nodes[i].id >= 0)
    {
      byId.emplace(nodes[i].id, i);
    }
  }
  // Parents first; a node whose parent is missing (or a cycle) goes under the root.
  std::vector<int> made(nodes.size(), -1);
  std::vector<bool> visiting(nodes.size(), false);
  auto make = [&](size_t i, auto& self) -> int {
    if (made[i] >= 0)
    {
      return made[i];
    }
    int parent = root;
    visiting[i] = true;
    auto it = byId.find(nodes[i].parent);
    if (nodes[i].parent >= 0 && it != byId.end() && !visiting[it->second])
    {
      parent = self(it->second, self);
    }
    visiting[i] = false;
    const lib3dsc::Node& n = nodes[i];
    std::string label = lib3dsc::to_utf8(n.name == "$$$DUMMY" && !n.instance.empty() ? n.instance : n.name);
    if (label.empty())
    {
      label = "node";
    }
    const int id = assembly->AddNode(vtkDataAssembly::MakeValidNodeName(label.c_str()).c_str(), parent);
    assembly->SetAttribute(id, "label", label.c_str());
    assembly->SetAttribute(id, "node_id", n.id);
    assembly->SetAttribute(id, "chunk", int(n.chunk_id));
    if (!n.instance.empty())
    {
      assembly->SetAttribute(id, "instance", n.instance.c_str());
    }
    if (i < byNode.size())
    {
      for (unsigned p : byNode[i])
      {
        assembly->AddDataSetIndex(id, p);
        placed[p] = true;
      }
    }
    made[i] = id;
    return id;
  };
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    make(i, make);
  }
  for (size_t i = 0; i < labels.size(); ++i)
  {
    if (!placed[i])
    {
      const std::string& label = labels[i].empty() ? std::string("mesh") : labels[i];
      const int id =
        assembly->AddNode(vtkDataAssembly::MakeValidNodeName(label.c_str()).c_str(), root);
      assembly->SetAttribute(id, "label", label.c_str());
      assembly->AddDataSetIndex(id, unsigned(i));
    }
  }
}

std::vector<std::vector<unsigned>> MeshesByNode(
  const lib3dsc::Scene& scene, const std::vector<std::string>& meshNames)
{
  std::multimap<std::string, unsigned> meshesByName;
  for (size_t i = 0; i < meshNames.size(); ++i)
  {
    meshesByName.emplace(meshNames[i], unsigned(i));
  }
  std::vector<std::vector<unsigned>> byNode(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i)
  {
    if (scene.nodes[i].chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG)
    {
      auto range = meshesByName.equal_range(scene.nodes[i].name);
      for (auto m = range.first; m != range.second; ++m)
      {
        byNode[i].push_back(m->second);
      }
    }
  }
  return byNode;
}

} // namespace vtk3ds
