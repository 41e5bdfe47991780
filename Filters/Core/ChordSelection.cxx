// SPDX-License-Identifier: GPL-3.0-or-later
#include "ChordSelection.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>

#include <stdexcept>
#include <string>

namespace ags
{

std::vector<bool> LargestDisjointChords(std::size_t horizontalCount, std::size_t verticalCount,
  const std::vector<std::pair<std::size_t, std::size_t>>& meetings)
{
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  const std::size_t count = horizontalCount + verticalCount;
  Graph graph(count);
  for (const auto& meeting : meetings)
  {
    if (meeting.first >= horizontalCount || meeting.second >= verticalCount)
    {
      throw std::out_of_range("chord meeting (" + std::to_string(meeting.first) + ", " +
        std::to_string(meeting.second) + ") names a chord that does not exist");
    }
    boost::add_edge(meeting.first, horizontalCount + meeting.second, graph);
  }
  std::vector<Vertex> mate(count);
  boost::edmonds_maximum_cardinality_matching(graph, mate.data());
  const Vertex unmatched = boost::graph_traits<Graph>::null_vertex();

  // König: the vertices reachable from unmatched horizontal chords by alternating paths
  // (any edge out of a horizontal chord, the matching edge out of a vertical one) give the
  // minimum vertex cover (horizontal unreached, vertical reached); its complement is the
  // largest independent set.
  std::vector<bool> reached(count, false);
  std::vector<std::size_t> stack;
  for (std::size_t h = 0; h < horizontalCount; ++h)
  {
    if (mate[h] == unmatched)
    {
      reached[h] = true;
      stack.push_back(h);
    }
  }
  while (!stack.empty())
  {
    const std::size_t h = stack.back();
    stack.pop_back();
    for (const auto edge : boost::make_iterator_range(boost::out_edges(h, graph)))
    {
      const std::size_t v = boost::target(edge, graph);
      if (reached[v])
      {
        continue;
      }
      reached[v] = true;
      const Vertex partner = mate[v];
      if (partner != unmatched && !reached[partner])
      {
        reached[partner] = true;
        stack.push_back(partner);
      }
    }
  }
  std::vector<bool> chosen(count);
  for (std::size_t c = 0; c < count; ++c)
  {
    chosen[c] = c < horizontalCount ? reached[c] : !reached[c];
  }
  return chosen;
}

} // namespace ags
