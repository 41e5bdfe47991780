// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file NotchDiagram.h
 * @brief Stage 2 of the method (paper 4.2, 5.3, 5.4): links every reflex vertex to the far
 * end of its split line, by orthogonal projection to the closest admissible edge refined by
 * the split-line factor of eqn (5), with one line serving two reflex vertices where that is
 * cheaper (eqn 6). The dent diagram of Reckhow and Culberson is built for comparison.
 *
 * NotchDiagram.cxx holds the notch diagram, DentDiagram.h and RectangleDiagram.h the two
 * reference diagrams, DiagramBuilder.h the search they share.
 */
#ifndef ags_NotchDiagram_h
#define ags_NotchDiagram_h

#include "Concavity.h"
#include "Progress.h"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace ags
{

enum class DiagramType
{
  Notch = 0, ///< orthogonal projections from each notch, refined by eqn (5) (default)
  Dent = 1,  ///< both edges at each reflex vertex extended until they meet the boundary or
             ///< an earlier extension
  /// The minimum partition of a rectilinear face into rectangles: a largest set of chords
  /// between aligned reflex vertices that do not meet, then one cut from each reflex vertex
  /// left. A reference for the notch diagram; other faces are refused.
  MinimumRectangles = 2
};

struct NotchDiagramOptions
{
  double elementSize = 1.0;
  /// A split line resolves a reflex vertex when both angles it leaves there are at most
  /// 180° + this (degrees): parts stay convex within it.
  double splitAngleTolerance = 5.0;
  double angleWeight = 0.25;      ///< W_a of eqn (5), the same for the four angles
  double lengthWeight = 2.0;      ///< W_l of eqn (5)
  double minEdgeEndDistance = -1; ///< pair vertices keep this distance from edge ends; < 0: ElementSize
  DiagramType type = DiagramType::Notch;
  bool keepCandidates = false;    ///< also return the candidates that lost, with their W
  /// Virtual reflex vertices put on each smooth hole (paper 5.5: circular holes are split in
  /// four); 0 leaves smooth holes as they are.
  int smoothHoleSplits = 4;
  /// Threads for the search from the reflex vertices; 0: one per core. The diagram does not
  /// depend on it; faces of fewer than a few hundred reflex vertices use one.
  unsigned threads = 0;
  /// Whether the diagram's partCount is counted; without it, 0, for the caller to count
  /// (CountDiagramParts) beside work of its own.
  bool countParts = true;
};

/// A place on a loop: a node of the stage-1 loop, or a point inside its segment
/// [node, node + 1] at fraction `t`.
struct LoopPlace
{
  std::size_t loop = 0; ///< index into MarkedFace::loops
  std::size_t node = 0;
  double t = 0.0;       ///< 0 on the node itself
  bool operator==(const LoopPlace& o) const { return loop == o.loop && node == o.node && t == o.t; }
};

/// How a notch-diagram line was found where the regular search found none.
enum class SplitLineFallback
{
  None,
  /// No candidate kept MinEdgeEndDistance from the edge ends: the distance was dropped.
  NoEndDistance,
  /// No projection, node or vertex fell in the resolving sector: the line runs along the
  /// sector's middle to the boundary it meets first.
  SectorMiddle
};

/// One link of the diagram: a split line from a reflex vertex to its far end.
struct SplitLine
{
  LoopPlace from;          ///< the reflex vertex (a node)
  LoopPlace to;            ///< a pair vertex inside a segment, or another vertex node
  Point2 start;
  Point2 end;
  double factor = 0.0;     ///< W_IJ of eqn (5)
  bool resolvesBoth = false; ///< `to` is a reflex vertex this line resolves too (eqn 6)
  /// In the dent diagram, a line may end on an earlier line instead of the boundary: its
  /// index in NotchDiagram::splitLines (`to` is then meaningless), else NoLine.
  std::size_t endsOnLine = NoLine;
  static constexpr std::size_t NoLine = static_cast<std::size_t>(-1);
  SplitLineFallback fallback = SplitLineFallback::None;
};

/// A line frozen against receiving pair vertices: geometric edge `edge` of loop `loop`
/// (edges are counted from the loop's first vertex node, in loop order).
struct FrozenEdge
{
  std::size_t loop = 0;
  std::size_t edge = 0;
};

struct NotchDiagram
{
  /// The face the diagram refers to: the input face with its smooth holes split.
  MarkedFace face;
  /// Bridges joining the holes to the outer loop (notch diagram only), hole node first.
  std::vector<SplitLine> bridges;
  std::vector<SplitLine> splitLines;
  std::vector<SplitLine> candidates; ///< with keepCandidates: candidates not chosen
  std::size_t reflexCount = 0;
  /// Parts the diagram cuts the face into: 1 + lines + crossings − lines that join a hole
  /// to the rest, bridges included (a planar-graph count; stage 3 builds the parts).
  std::size_t partCount = 0;
  /// The pairs of split lines that cross or come within rounding of each other, where the
  /// search found them on the way (the dent and minimum-rectangle diagrams' lines, stopped
  /// at earlier ones), for the part count; else unset, and the part count finds them.
  std::optional<std::vector<std::pair<std::size_t, std::size_t>>> meetingLines;
};

/// Builds the diagram of one stage-1 face. `frozenLoops[i]` freezes every edge of loop i.
/// Throws InputError when a reflex vertex has no admissible split line. Reports progress
/// every few hundred reflex vertices; throws Aborted when `progress` asks to stop.
/// The face becomes the diagram's (its smooth holes split): a caller done with it moves it
/// in, and no copy is made (at 10^6 vertices a copy is 40 MiB).
NotchDiagram BuildNotchDiagram(MarkedFace face, const NotchDiagramOptions& options,
  const std::vector<bool>& frozenLoops = {}, const std::vector<FrozenEdge>& frozenEdges = {},
  const ProgressCallback& progress = {});

/// The parts the diagram's split lines and bridges cut its face into (its partCount), on
/// one thread: it runs beside work of the caller's own.
std::size_t CountDiagramParts(const NotchDiagram& diagram);

/// The split-line factor of eqn (5) for a line from `start` to `end`, given the directions
/// of the two boundary edges leaving each end (for an end inside an edge: the edge's two
/// directions). `characteristicLength` is l_c (see CharacteristicLength in Faces.h).
double SplitLineFactor(Point2 start, Point2 end, const std::pair<Point2, Point2>& startEdges,
  const std::pair<Point2, Point2>& endEdges, double angleWeight, double lengthWeight,
  double characteristicLength);

} // namespace ags

#endif
