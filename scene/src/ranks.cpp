// SPDX-License-Identifier: BSD-3-Clause
// Objects to ranks by size: a pure function of the index.
#include "lib3dsc/index.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace lib3dsc {

std::vector<uint32_t> RankPlan::objects_of(unsigned r) const
{
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < object_rank.size(); ++i)
        if (object_rank[i] == r)
            out.push_back(i);
    return out;
}

double RankPlan::balance() const
{
    uint64_t total = 0, largest = 0;
    for (uint64_t l : load) {
        total += l;
        largest = std::max(largest, l);
    }
    if (total == 0 || load.empty())
        return 1.0;
    return double(largest) * double(load.size()) / double(total);
}

RankPlan assign_ranks(const FileIndex &index, unsigned ranks)
{
    if (ranks == 0)
        throw std::invalid_argument("assign_ranks: no ranks");
    // groups of one name, in the order of their first object
    struct Group {
        uint64_t size = 0;
        uint32_t first = 0;
        std::vector<uint32_t> objects;
    };
    std::vector<Group> groups;
    std::map<std::string, size_t> by_name;
    for (uint32_t i = 0; i < index.objects.size(); ++i) {
        auto found = by_name.emplace(index.objects[i].name, groups.size());
        if (found.second) {
            groups.emplace_back();
            groups.back().first = i;
        }
        Group &g = groups[found.first->second];
        g.size += index.objects[i].size();
        g.objects.push_back(i);
    }
    std::vector<size_t> order(groups.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return groups[a].size != groups[b].size ? groups[a].size > groups[b].size : groups[a].first < groups[b].first;
    });
    RankPlan plan;
    plan.ranks = ranks;
    plan.load.assign(ranks, 0);
    plan.object_rank.assign(index.objects.size(), 0);
    for (size_t g : order) {
        const unsigned r = unsigned(std::min_element(plan.load.begin(), plan.load.end()) - plan.load.begin());
        plan.load[r] += groups[g].size;
        for (uint32_t o : groups[g].objects)
            plan.object_rank[o] = r;
    }
    plan.node_rank.assign(index.nodes.size(), -1);
    for (uint32_t o = 0; o < index.objects.size(); ++o)
        for (uint32_t n : index.objects[o].nodes)
            plan.node_rank[n] = int32_t(plan.object_rank[o]);
    return plan;
}

}  // namespace lib3dsc
