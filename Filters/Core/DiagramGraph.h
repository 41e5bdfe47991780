// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file DiagramGraph.h
 * @brief The notch diagram as stage 3 takes it: points, the face's loops as point ids with
 * the pair vertices inserted, and the split lines and bridges as polylines of point ids.
 * vtkNotchDiagramBuilder writes this graph and the fuzz target partitions it, so that the
 * fuzzer tests what the plugin does.
 */
#ifndef ags_DiagramGraph_h
#define ags_DiagramGraph_h

#include "Concavity.h"
#include "NotchDiagram.h"

#include <cstddef>
#include <vector>

namespace ags
{

/// One point of a diagram's graph.
struct DiagramPoint
{
  static constexpr std::size_t NotOnLoop = static_cast<std::size_t>(-1);

  Point2 position;
  /// A node's own kind, but Bridge at a bridge's ends and Pair where a split line ends on a
  /// plain node; Pair inside a segment; Interior where a line ends on an earlier line;
  /// Boundary at a bridge's inner points.
  VertexKind kind = VertexKind::Boundary;
  double interiorAngle = 180.0;
  /// Where the point lies on the face's loops: a node, or inside the segment after it;
  /// `place.loop` is NotOnLoop for interior vertices and bridges' inner points.
  LoopPlace place;

  bool OnLoop() const { return this->place.loop != NotOnLoop; }
};

struct DiagramGraph
{
  std::vector<DiagramPoint> points;
  /// Per loop of the diagram's face, its point ids in loop order (the first not repeated).
  std::vector<std::vector<std::size_t>> loops;
  /// Per loop, per node of the diagram's face: its point id.
  std::vector<std::vector<std::size_t>> nodePoints;
  /// Per split line of the diagram: from its reflex vertex through the interior vertices
  /// where later lines end on it, in order, to its far end.
  std::vector<std::vector<std::size_t>> splitLines;
  /// Per bridge of the diagram: from its hole node through inner points at most ElementSize
  /// apart (paper 5.5) to its other end.
  std::vector<std::vector<std::size_t>> bridges;

  /// The points' positions, as BuildVirtualFaces takes them.
  std::vector<Point2> Positions() const;
  /// The split lines, then the bridges: the virtual edges of BuildVirtualFaces, in the order
  /// stage 3 reads them from stage 2's cells.
  std::vector<std::vector<std::size_t>> VirtualEdges() const;
  /// Per point, whether stage 4 takes it for a vertex of its topology: every point but the
  /// plain boundary nodes (VertexKind Boundary).
  std::vector<bool> Vertices() const;
};

/// The graph of a diagram meshed at `elementSize`. Lines that end on the same point of an
/// earlier line (within 1e-9 ElementSize along it) share its interior vertex; split lines
/// that end at the same place of a segment share its pair vertex.
DiagramGraph BuildDiagramGraph(const NotchDiagram& diagram, double elementSize);

} // namespace ags

#endif
