// SPDX-License-Identifier: GPL-3.0-or-later
#include "FaceBoundary.h"

#include "Faces.h"
#include "Threads.h"

#include <algorithm>

namespace ags
{
namespace
{
/// Nodes each thread takes at least, so that a small face is measured on one.
constexpr std::size_t NodesPerThread = 1 << 14;
} // namespace

FaceBoundary::FaceBoundary(const MarkedFace& face, const std::vector<bool>& frozenLoops,
  const std::vector<FrozenEdge>& frozenEdges, const Checkpoint& checkpoint, unsigned threads)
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
  this->Loop.resize(nodeCount);
  this->Edge.resize(nodeCount);
  this->Along.resize(nodeCount);
  this->SegmentList.resize(nodeCount);
  this->SegmentLength.resize(nodeCount);
  this->Angle.resize(nodeCount);
  std::size_t first = 0; // the loop's first node
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    const std::vector<BoundaryNode>& nodes = face.loops[l].nodes;
    this->LoopStart.push_back(first);
    // Edges run between vertex nodes; a loop without any is one closed edge.
    const auto firstVertex = std::find_if(nodes.begin(), nodes.end(),
      [](const BoundaryNode& n) { return IsVertexKind(n.kind); });
    const std::size_t start =
      firstVertex == nodes.end() ? 0 : static_cast<std::size_t>(firstVertex - nodes.begin());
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
      this->Loop[first + i] = l;
      this->Edge[first + i] = edgeBase + edge;
      this->Along[first + i] = arclength;
      arclength += Length(nodes[(i + 1) % nodes.size()].position - nodes[i].position);
    }
    this->EdgeLength.push_back(arclength);
    for (std::size_t e = edgeBase; e < this->EdgeLength.size(); ++e)
    {
      const std::size_t next = e + 1 < this->EdgeLength.size() ? e + 1 : edgeBase;
      this->EdgeFirst.push_back(first + edgeStartNode[e - edgeBase]);
      this->EdgeLast.push_back(first + edgeStartNode[next - edgeBase]);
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
    first += nodes.size();
  }
  this->LoopStart.push_back(first);
  check(0.3);
  std::vector<Point2> outer;
  outer.reserve(face.loops.front().nodes.size());
  for (const BoundaryNode& node : face.loops.front().nodes)
  {
    outer.push_back(node.position);
  }
  this->CharacteristicLength = ags::CharacteristicLengthOfLoop(outer);
  check(0.6);

  // Each segment on its own, on the threads (an atan2 per node).
  ForEachChunk(nodeCount, ThreadCount(threads, nodeCount, NodesPerThread),
    [this](std::size_t, std::size_t from, std::size_t to) {
      for (std::size_t g = from; g < to; ++g)
      {
        this->SegmentList[g] = { this->Position(g), this->Position(this->Next(g)) };
        this->SegmentLength[g] = Length(this->SegmentList[g].b - this->SegmentList[g].a);
        const auto edges = this->EdgesAt(g);
        this->Angle[g] = CounterClockwiseAngle(edges.second, edges.first);
      }
    });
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
