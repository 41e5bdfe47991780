// SPDX-License-Identifier: GPL-3.0-or-later
#include "FaceBoundary.h"

#include "Faces.h"

#include <algorithm>

namespace ags
{

FaceBoundary::FaceBoundary(const MarkedFace& face, const std::vector<bool>& frozenLoops,
  const std::vector<FrozenEdge>& frozenEdges, const Checkpoint& checkpoint)
  : Face(face)
{
  // Each step takes up to 0.1 s at 10^6 nodes.
  const auto check = [&checkpoint](double done) {
    if (checkpoint)
    {
      checkpoint(done);
    }
  };
  std::size_t nodeCount = 0;
  for (const MarkedLoop& loop : face.loops)
  {
    nodeCount += loop.nodes.size();
  }
  // Sized once: growing would copy, and fresh pages are costly (page faults).
  this->Loop.reserve(nodeCount);
  this->Edge.reserve(nodeCount);
  this->Along.reserve(nodeCount);
  this->SegmentLength.reserve(nodeCount);
  this->Angle.reserve(nodeCount);
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    const std::vector<BoundaryNode>& nodes = face.loops[l].nodes;
    this->LoopStart.push_back(this->Loop.size());
    // Edges run between vertex nodes; a loop without any is one closed edge.
    const auto firstVertex = std::find_if(nodes.begin(), nodes.end(),
      [](const BoundaryNode& n) { return IsVertexKind(n.kind); });
    const std::size_t start =
      firstVertex == nodes.end() ? 0 : static_cast<std::size_t>(firstVertex - nodes.begin());
    std::vector<std::size_t> edgeOf(nodes.size());
    std::vector<double> along(nodes.size());
    std::size_t edge = 0;
    double arclength = 0.0;
    const std::size_t edgeBase = this->EdgeLength.size();
    std::vector<std::size_t> edgeStartNode; // local index of each edge's first node
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      const std::size_t i = (start + k) % nodes.size();
      if (k > 0 && IsVertexKind(nodes[i].kind))
      {
        this->EdgeLength.push_back(arclength);
        ++edge;
        arclength = 0.0;
      }
      if (k == 0 || IsVertexKind(nodes[i].kind))
      {
        edgeStartNode.push_back(i);
      }
      edgeOf[i] = edgeBase + edge;
      along[i] = arclength;
      arclength += Length(nodes[(i + 1) % nodes.size()].position - nodes[i].position);
    }
    this->EdgeLength.push_back(arclength);
    for (std::size_t e = edgeBase; e < this->EdgeLength.size(); ++e)
    {
      const std::size_t next = e + 1 < this->EdgeLength.size() ? e + 1 : edgeBase;
      this->EdgeFirst.push_back(this->Loop.size() + edgeStartNode[e - edgeBase]);
      this->EdgeLast.push_back(this->Loop.size() + edgeStartNode[next - edgeBase]);
    }
    this->EdgeHasEnds.resize(this->EdgeLength.size(), firstVertex != nodes.end());
    this->EdgeFrozen.resize(this->EdgeLength.size(), l < frozenLoops.size() && frozenLoops[l]);
    for (const FrozenEdge& frozen : frozenEdges)
    {
      if (frozen.loop == l && edgeBase + frozen.edge < this->EdgeLength.size())
      {
        this->EdgeFrozen[edgeBase + frozen.edge] = true;
      }
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      this->Loop.push_back(l);
      this->Edge.push_back(edgeOf[i]);
      this->Along.push_back(along[i]);
    }
  }
  this->LoopStart.push_back(this->Loop.size());
  check(0.3);
  std::vector<Point2> outer;
  outer.reserve(face.loops.front().nodes.size());
  for (const BoundaryNode& node : face.loops.front().nodes)
  {
    outer.push_back(node.position);
  }
  this->CharacteristicLength = ags::CharacteristicLengthOfLoop(outer);
  check(0.6);

  this->SegmentList.reserve(this->Loop.size());
  for (std::size_t g = 0; g < this->Loop.size(); ++g)
  {
    this->SegmentList.push_back({ this->Position(g), this->Position(this->Next(g)) });
    this->SegmentLength.push_back(Length(this->SegmentList.back().b - this->SegmentList.back().a));
    const auto edges = this->EdgesAt(g);
    this->Angle.push_back(CounterClockwiseAngle(edges.second, edges.first));
  }
}

std::pair<std::size_t, double> FaceBoundary::Locate(std::size_t s, double along) const
{
  const std::size_t edge = this->Edge[s];
  for (std::size_t guard = 0; guard < this->NodeCount(); ++guard)
  {
    const double length = this->SegmentLength[s];
    if (along < this->Along[s] || along > this->Along[s] + length)
    {
      s = along < this->Along[s] ? this->Previous(s) : this->Next(s);
      if (this->Edge[s] != edge)
      {
        break;
      }
      continue;
    }
    return { s, length > 0.0 ? (along - this->Along[s]) / length : 0.0 };
  }
  return { NoSegment, 0.0 };
}

} // namespace ags
