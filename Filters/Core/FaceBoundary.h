// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file FaceBoundary.h
 * @brief A stage-1 face's boundary as flat arrays for stages 2 and 3: node g is one node of
 * one loop, segment g runs from node g to the next node of its loop; geometric edges (the
 * pieces between vertex nodes), their lengths and constraints; a SegmentGrid over the
 * segments, built when first asked for; l_c.
 */
#ifndef ags_FaceBoundary_h
#define ags_FaceBoundary_h

#include "Concavity.h"
#include "NotchDiagram.h"
#include "Progress.h"
#include "SegmentGrid.h"

#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace ags
{

/// Corners, reflex and virtual reflex vertices and bridge ends: the nodes edges end at.
inline bool IsVertexKind(VertexKind kind)
{
  return kind == VertexKind::Corner || kind == VertexKind::Reflex ||
    kind == VertexKind::VirtualReflex || kind == VertexKind::Bridge;
}

inline bool IsReflexKind(VertexKind kind)
{
  return kind == VertexKind::Reflex || kind == VertexKind::VirtualReflex;
}

/// The face's boundary as flat arrays: node g is node `node` of loop `loop`, and segment
/// g runs from node g to the next node of its loop.
class FaceBoundary
{
public:
  /// `frozenLoops[l]` freezes every edge of loop l; `frozenEdges` freezes single edges;
  /// `checkpoint` (optional) is called between the steps of the build, which runs on up to
  /// `threads` threads (0: one per core).
  FaceBoundary(const MarkedFace& face, const std::vector<bool>& frozenLoops,
    const std::vector<FrozenEdge>& frozenEdges, const Checkpoint& checkpoint = {}, unsigned threads = 1);

  std::size_t NodeCount() const { return this->Loop.size(); }
  /// The nodes of loop l are [first, second).
  std::pair<std::size_t, std::size_t> LoopRange(std::size_t l) const
  {
    return { this->LoopStart[l], this->LoopStart[l + 1] };
  }
  std::size_t LoopOf(std::size_t g) const { return this->Loop[g]; }
  std::size_t LocalIndex(std::size_t g) const { return g - this->LoopStart[this->Loop[g]]; }
  const BoundaryNode& Node(std::size_t g) const
  {
    return this->Face.loops[this->Loop[g]].nodes[this->LocalIndex(g)];
  }
  Point2 Position(std::size_t g) const { return this->Node(g).position; }
  std::size_t Next(std::size_t g) const
  {
    return g + 1 < this->LoopStart[this->Loop[g] + 1] ? g + 1 : this->LoopStart[this->Loop[g]];
  }
  std::size_t Previous(std::size_t g) const
  {
    return g > this->LoopStart[this->Loop[g]] ? g - 1 : this->LoopStart[this->Loop[g] + 1] - 1;
  }
  /// The directions of the two boundary edges leaving node g: to its previous and next node.
  std::pair<Point2, Point2> EdgesAt(std::size_t g) const
  {
    return { this->Position(this->Previous(g)) - this->Position(g),
      this->Position(this->Next(g)) - this->Position(g) };
  }
  /// Interior angle at node g from its neighbours, counter-clockwise from next to previous.
  double AngleAt(std::size_t g) const { return this->Angle[g]; }
  /// How far along its geometric edge, and that edge's length and state.
  double AlongEdge(std::size_t g, double t) const
  {
    return this->Along[g] + t * this->SegmentLength[g];
  }
  double EdgeLengthOf(std::size_t g) const { return this->EdgeLength[this->Edge[g]]; }
  bool EdgeHasEndsAt(std::size_t g) const { return this->EdgeHasEnds[this->Edge[g]]; }
  /// The vertex nodes at the two ends of node g's edge.
  std::size_t EdgeFirstNode(std::size_t g) const { return this->EdgeFirst[this->Edge[g]]; }
  std::size_t EdgeLastNode(std::size_t g) const { return this->EdgeLast[this->Edge[g]]; }
  bool EdgeFrozenAt(std::size_t g) const { return this->EdgeFrozen[this->Edge[g]]; }
  LoopPlace Place(std::size_t g, double t) const { return { this->Loop[g], this->LocalIndex(g), t }; }
  Point2 PositionAt(std::size_t g, double t) const
  {
    return this->Position(g) + t * (this->Position(this->Next(g)) - this->Position(g));
  }
  /// The segment and fraction at arclength `along` of segment s's edge, walking from s;
  /// NoSegment when that is off the edge.
  std::pair<std::size_t, double> Locate(std::size_t s, double along) const;
  static constexpr std::size_t NoSegment = std::numeric_limits<std::size_t>::max();

  /// Segment s, from node s to the next node of its loop; all of them, by index.
  const Segment2& Segment(std::size_t s) const { return this->SegmentList[s]; }
  const std::vector<Segment2>& AllSegments() const { return this->SegmentList; }
  /// A grid over the segments, built on the first call (from any thread): the notch
  /// diagram's search walks a SegmentTree instead, and on a staircase of 16,000 steps the
  /// grid was a tenth of stage 2.
  const SegmentGrid& Segments() const
  {
    std::call_once(this->GridBuilt, [this] { this->Grid = std::make_unique<SegmentGrid>(this->SegmentList); });
    return *this->Grid;
  }
  double CharacteristicLength = 0.0;
  std::size_t LoopCount() const { return this->Face.loops.size(); }
  std::size_t Global(const LoopPlace& place) const { return this->LoopStart[place.loop] + place.node; }

private:
  const MarkedFace& Face;
  std::vector<std::size_t> LoopStart;
  std::vector<std::size_t> Loop;
  std::vector<std::size_t> Edge;
  std::vector<double> Along;
  std::vector<double> SegmentLength;
  std::vector<double> Angle; ///< interior angle at each node
  std::vector<double> EdgeLength;
  std::vector<std::size_t> EdgeFirst;
  std::vector<std::size_t> EdgeLast;
  std::vector<bool> EdgeHasEnds;
  std::vector<bool> EdgeFrozen;
  std::vector<Segment2> SegmentList;
  mutable std::once_flag GridBuilt;
  mutable std::unique_ptr<SegmentGrid> Grid;
};

} // namespace ags

#endif
