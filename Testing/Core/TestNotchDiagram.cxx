// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2 (paper 4.2, 5.3, 5.4): the split-line factor of eqn (5), orthogonal projections,
// one line for two reflex vertices (eqn 6), the constraints on pair vertices
// (MinEdgeEndDistance, frozen loops and edges), the candidates kept for display and the dent
// diagram.
#include "CoreTestShapes.h"
#include "NotchDiagram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace
{
using namespace agstest;
using ags::BoundaryNode;
using ags::LoopPlace;
using ags::MarkedFace;
using ags::MarkedLoop;
using ags::Point2;
using ags::SplitLine;
using ags::Vec3;
using ags::VertexKind;

constexpr double PositionTolerance = 1e-9;
constexpr double FactorTolerance = 1e-12;
constexpr double ElementSize = 5.0;

/// An L whose reflex vertex (20,20) projects orthogonally to (20,0), only 2 from the end
/// (22,0) of the bottom edge, the closest edge (as in paper Fig. 13); the other orthogonal
/// projection, (-10,20) on the left edge, is 30 away.
Outline LWithProjectionNearAnEdgeEnd()
{
  return { { -10, 0 }, { 22, 0 }, { 22, 20 }, { 20, 20 }, { 20, 50 }, { -10, 50 } };
}
constexpr Vec3 NearEdgeEndProjection{ 20, 0, 0 };
constexpr double NearEdgeEndDistance = 2.0;

ags::NotchDiagramOptions Options(double elementSize = ElementSize)
{
  ags::NotchDiagramOptions options;
  options.elementSize = elementSize;
  return options;
}

/// A stage-1 face (in the xy-plane) with its diagram; the diagram refers to the face.
struct Diagrammed
{
  ags::ConcavityResult stageOne;
  ags::NotchDiagram diagram;

  const MarkedFace& Face() const { return this->stageOne.faces.at(0); }
  Vec3 Start(const SplitLine& line) const { return this->Face().frame.ToSpace(line.start); }
  Vec3 End(const SplitLine& line) const { return this->Face().frame.ToSpace(line.end); }
};

Diagrammed BuildDiagram(const std::vector<Outline>& outlines,
  const ags::NotchDiagramOptions& options = Options(),
  const std::vector<bool>& frozenLoops = {},
  const std::vector<ags::FrozenEdge>& frozenEdges = {})
{
  Diagrammed result{ Mark(Loops(outlines), options.elementSize), {} };
  result.diagram = ags::BuildNotchDiagram(result.Face(), options, frozenLoops, frozenEdges);
  return result;
}

/// A node that starts and ends geometric edges, as stage 2 counts them.
bool IsVertex(VertexKind kind)
{
  return kind == VertexKind::Corner || kind == VertexKind::Reflex ||
    kind == VertexKind::VirtualReflex || kind == VertexKind::Bridge;
}

const BoundaryNode& NodeAt(const MarkedFace& face, const LoopPlace& place)
{
  return face.loops.at(place.loop).nodes.at(place.node);
}

/// Whether a far end lies inside a geometric edge, not on one of its end vertices.
bool InsideAnEdge(const MarkedFace& face, const LoopPlace& place)
{
  return place.t > 0.0 || !IsVertex(NodeAt(face, place).kind);
}

/// The geometric edge holding node `node`: edges are counted from the loop's first vertex
/// node in loop order, a vertex node starting the edge that follows it.
std::size_t EdgeOf(const MarkedLoop& loop, std::size_t node)
{
  const std::size_t count = loop.nodes.size();
  const auto first = std::find_if(
    loop.nodes.begin(), loop.nodes.end(), [](const BoundaryNode& n) { return IsVertex(n.kind); });
  const std::size_t start =
    first == loop.nodes.end() ? 0 : static_cast<std::size_t>(first - loop.nodes.begin());
  std::size_t edge = 0;
  for (std::size_t k = 1; k <= (node + count - start) % count; ++k)
  {
    edge += IsVertex(loop.nodes[(start + k) % count].kind) ? 1 : 0;
  }
  return edge;
}

/// How far a place inside an edge is, along the boundary, from the edge's two end vertices.
std::pair<double, double> DistancesToEdgeEnds(const MarkedFace& face, const LoopPlace& place)
{
  const std::vector<BoundaryNode>& nodes = face.loops.at(place.loop).nodes;
  const std::size_t count = nodes.size();
  auto segment = [&](std::size_t i)
  { return ags::Length(nodes[(i + 1) % count].position - nodes[i].position); };
  double before = place.t * segment(place.node);
  for (std::size_t i = place.node; !IsVertex(nodes[i].kind);)
  {
    i = (i + count - 1) % count;
    before += segment(i);
  }
  double after = (1.0 - place.t) * segment(place.node);
  for (std::size_t i = (place.node + 1) % count; !IsVertex(nodes[i].kind); i = (i + 1) % count)
  {
    after += segment(i);
  }
  return { before, after };
}

bool SamePlace(Vec3 a, Vec3 b)
{
  return Distance(a, b) < PositionTolerance;
}

/// The split lines as pairs of end points in space, for comparing two diagrams of a face.
std::vector<std::pair<Vec3, Vec3>> EndPoints(const Diagrammed& d)
{
  std::vector<std::pair<Vec3, Vec3>> ends;
  for (const SplitLine& line : d.diagram.splitLines)
  {
    ends.emplace_back(d.Start(line), d.End(line));
  }
  return ends;
}

void ExpectSameLines(const Diagrammed& a, const Diagrammed& b)
{
  const auto first = EndPoints(a);
  const auto second = EndPoints(b);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i)
  {
    EXPECT_TRUE(
      SamePlace(first[i].first, second[i].first) && SamePlace(first[i].second, second[i].second))
      << "split line " << i << " differs";
  }
}

// ---- Eqn (5) -----------------------------------------------------------------------------

TEST(SplitLineFactor, IsTheAngleAndLengthSumOfEquation5)
{
  // The L's vertical line from its reflex corner (20,20) down to (20,0): |cos| is 0 with the
  // edge to (60,20), 1 with the edge to (20,50), 0 with both directions of the bottom edge.
  const double lc = std::hypot(60.0, 50.0);
  EXPECT_NEAR(
    ags::SplitLineFactor(
      { 20, 20 }, { 20, 0 }, { { 40, 0 }, { 0, 30 } }, { { -1, 0 }, { 1, 0 } }, 0.25, 2.0, lc),
    0.25 * 1.0 + 2.0 * 20.0 / lc,
    FactorTolerance);
  // A 3-4-5 line between two right-angled corners: |cos| = 3/5 and 4/5 at each end.
  EXPECT_NEAR(
    ags::SplitLineFactor(
      { 0, 0 }, { 3, 4 }, { { 1, 0 }, { 0, 1 } }, { { -1, 0 }, { 0, -1 } }, 0.5, 1.0, 10.0),
    0.5 * (3.0 / 5 + 4.0 / 5 + 3.0 / 5 + 4.0 / 5) + 1.0 * 5.0 / 10.0,
    FactorTolerance);
  // A 45-degree line ending inside an edge it meets at right angles.
  EXPECT_NEAR(
    ags::SplitLineFactor(
      { 0, 0 }, { 10, 10 }, { { 1, 0 }, { 0, 1 } }, { { 1, -1 }, { -1, 1 } }, 0.25, 2.0, 20.0),
    0.25 * std::sqrt(2.0) + 2.0 * std::hypot(10.0, 10.0) / 20.0,
    FactorTolerance);
}

TEST(SplitLineFactor, UsesEdgeDirectionsNotLengthsAndEachWeightAlone)
{
  const Point2 start{ 20, 20 };
  const Point2 end{ 20, 0 };
  const std::pair<Point2, Point2> startEdges{ { 40, 0 }, { 0, 30 } };
  const std::pair<Point2, Point2> longerStartEdges{ { 400, 0 }, { 0, 0.3 } };
  const std::pair<Point2, Point2> endEdges{ { -1, 0 }, { 1, 0 } };
  const double lc = 78.0;
  EXPECT_NEAR(ags::SplitLineFactor(start, end, longerStartEdges, endEdges, 0.25, 2.0, lc),
    ags::SplitLineFactor(start, end, startEdges, endEdges, 0.25, 2.0, lc),
    FactorTolerance);
  EXPECT_NEAR(ags::SplitLineFactor(start, end, startEdges, endEdges, 0.0, 2.0, lc),
    2.0 * 20.0 / lc,
    FactorTolerance);
  EXPECT_NEAR(
    ags::SplitLineFactor(start, end, startEdges, endEdges, 0.9, 0.0, lc), 0.9, FactorTolerance);
}

TEST(SplitLineFactor, DoesNotChangeWhenTheFaceIsScaled)
{
  const std::pair<Point2, Point2> startEdges{ { 1, 0 }, { 0, 1 } };
  const std::pair<Point2, Point2> endEdges{ { -1, 0 }, { 0, -1 } };
  const double unit =
    ags::SplitLineFactor({ 1, 2 }, { 4, 6 }, startEdges, endEdges, 0.25, 2.0, 10.0);
  const double scaled =
    ags::SplitLineFactor({ 1e3, 2e3 }, { 4e3, 6e3 }, startEdges, endEdges, 0.25, 2.0, 1e4);
  EXPECT_NEAR(scaled, unit, FactorTolerance);
}

// ---- Notch diagrams of simple shapes -----------------------------------------------------

TEST(LShapeNotchDiagram, HasOneAxisAlignedSplitLineToAnOrthogonalProjection)
{
  const Diagrammed d = BuildDiagram({ LShape() });
  EXPECT_EQ(d.diagram.reflexCount, 1u);
  EXPECT_EQ(d.diagram.partCount, 2u);
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  const SplitLine& line = d.diagram.splitLines[0];
  const Vec3 start = d.Start(line);
  const Vec3 end = d.End(line);
  EXPECT_TRUE(SamePlace(start, { 20, 20, 0 }));
  EXPECT_EQ(NodeAt(d.Face(), line.from).kind, VertexKind::Reflex);
  // Both orthogonal projections, (20,0) and (0,20), are 20 away and score the same.
  EXPECT_TRUE(std::fabs(end.x - start.x) < PositionTolerance ||
    std::fabs(end.y - start.y) < PositionTolerance)
    << "the line to (" << end.x << ", " << end.y << ") is not axis-aligned";
  EXPECT_NEAR(Distance(start, end), 20.0, PositionTolerance);
  EXPECT_TRUE(SamePlace(end, { 20, 0, 0 }) || SamePlace(end, { 0, 20, 0 }));
  // The far end is the foot of the perpendicular: the line meets its edge at right angles.
  const std::vector<BoundaryNode>& nodes = d.Face().loops[line.to.loop].nodes;
  const Point2 edge =
    nodes[(line.to.node + 1) % nodes.size()].position - nodes[line.to.node].position;
  EXPECT_NEAR(ags::Dot(line.end - line.start, edge), 0.0, PositionTolerance * ags::Length(edge));
  EXPECT_TRUE(InsideAnEdge(d.Face(), line.to));
  EXPECT_FALSE(line.resolvesBoth);
  EXPECT_NEAR(line.factor, 0.25 + 2.0 * 20.0 / std::hypot(60.0, 50.0), FactorTolerance);
}

TEST(SawtoothNotchDiagram, EveryValleyFindsItsLineStraightDownOnALongBase)
{
  // A strip 400,000 long with 20,000 teeth 20 wide on top: stage 1 spaces the base's nodes
  // 6.99996 apart, so that the feet below the valleys at x = 140 and 399,860 lie 0.00035
  // from a node, within the visibility test's 1e-9 l_c (0.0004). The projections were
  // refused there, and the lines ran along their sectors' middles (a fallback, warned of).
  // Now each valley's line is its projection, or ends at the node beside it.
  constexpr std::size_t Teeth = 20000;
  constexpr double Width = 20.0;
  Outline sawtooth{ { 0, 0 }, { Teeth * Width, 0 } };
  for (std::size_t i = 0; i < Teeth; ++i)
  {
    const double x = static_cast<double>(Teeth - i) * Width;
    sawtooth.push_back({ x, Width });
    sawtooth.push_back({ x - 0.5 * Width, 1.5 * Width });
  }
  sawtooth.push_back({ 0, Width });
  const Diagrammed d = BuildDiagram({ sawtooth }, Options(10.0));
  ASSERT_EQ(d.diagram.splitLines.size(), Teeth - 1);
  for (const SplitLine& line : d.diagram.splitLines)
  {
    ASSERT_EQ(line.fallback, ags::SplitLineFallback::None) << "the valley at x = " << line.start.x;
    ASSERT_NEAR(line.end.x, line.start.x, 0.001) << "the valley at x = " << line.start.x;
  }
}

TEST(TShapeNotchDiagram, OneSplitLineResolvesBothReflexVertices)
{
  const Diagrammed d = BuildDiagram({ TShape() });
  EXPECT_EQ(d.diagram.reflexCount, 2u);
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  const SplitLine& line = d.diagram.splitLines[0];
  EXPECT_TRUE(line.resolvesBoth);
  EXPECT_EQ(NodeAt(d.Face(), line.from).kind, VertexKind::Reflex);
  EXPECT_EQ(NodeAt(d.Face(), line.to).kind, VertexKind::Reflex);
  const Vec3 start = d.Start(line);
  const Vec3 end = d.End(line);
  EXPECT_TRUE((SamePlace(start, { 20, 40, 0 }) && SamePlace(end, { 40, 40, 0 })) ||
    (SamePlace(start, { 40, 40, 0 }) && SamePlace(end, { 20, 40, 0 })));
  EXPECT_EQ(d.diagram.partCount, 2u);
}

/// A Z: reflex vertices (60,40) and (40,60) 20 apart across each other's lines; their
/// diagonal (W 1.11) is cheaper than their two orthogonal lines (0.85 each).
Outline ZShape()
{
  return { { 0, 0 }, { 60, 0 }, { 60, 40 }, { 100, 40 }, { 100, 100 }, { 40, 100 }, { 40, 60 }, { 0, 60 } };
}

TEST(ZShapeNotchDiagram, ReflexVerticesFarFromEachOthersLinesKeepTheirOrthogonalLines)
{
  // 20 off each other's lines at ElementSize 5: no sliver between their lines, so no pair
  // (paper Fig. 7): two orthogonal lines, and the Z is cut into rectangles.
  const Diagrammed d = BuildDiagram({ ZShape() });
  ASSERT_EQ(d.diagram.splitLines.size(), 2u);
  for (const SplitLine& line : d.diagram.splitLines)
  {
    EXPECT_FALSE(line.resolvesBoth);
    const Vec3 start = d.Start(line);
    const Vec3 end = d.End(line);
    EXPECT_TRUE(std::fabs(start.x - end.x) < PositionTolerance || std::fabs(start.y - end.y) < PositionTolerance)
      << "a slanted line from (" << start.x << ", " << start.y << ") to (" << end.x << ", " << end.y << ")";
  }
}

TEST(ZShapeNotchDiagram, ReflexVerticesWithinAnElementOfEachOthersLinesShareOne)
{
  // At ElementSize 25 the 20 between them is a sliver: the diagonal resolves both.
  const Diagrammed d = BuildDiagram({ ZShape() }, Options(25.0));
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  EXPECT_TRUE(d.diagram.splitLines[0].resolvesBoth);
}

// ---- MinEdgeEndDistance ------------------------------------------------------------------

TEST(MinEdgeEndDistance, ByDefaultTheElementSizeMakesTheReflexVertexTakeAnotherChoice)
{
  ags::NotchDiagramOptions options = Options();
  ASSERT_LT(options.minEdgeEndDistance, 0.0) << "the default means ElementSize";
  const Diagrammed d = BuildDiagram({ LWithProjectionNearAnEdgeEnd() }, options);
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  const SplitLine& line = d.diagram.splitLines[0];
  EXPECT_TRUE(SamePlace(d.Start(line), { 20, 20, 0 }));
  EXPECT_FALSE(SamePlace(d.End(line), NearEdgeEndProjection));
  if (InsideAnEdge(d.Face(), line.to))
  {
    const auto distances = DistancesToEdgeEnds(d.Face(), line.to);
    EXPECT_GE(distances.first, ElementSize - PositionTolerance);
    EXPECT_GE(distances.second, ElementSize - PositionTolerance);
  }
}

TEST(MinEdgeEndDistance, ZeroLetsTheReflexVertexTakeTheCloseProjection)
{
  ags::NotchDiagramOptions options = Options();
  options.minEdgeEndDistance = 0.0;
  const Diagrammed d = BuildDiagram({ LWithProjectionNearAnEdgeEnd() }, options);
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  EXPECT_TRUE(SamePlace(d.End(d.diagram.splitLines[0]), NearEdgeEndProjection));
}

TEST(MinEdgeEndDistance, IsALengthInModelUnitsIndependentOfTheElementSize)
{
  for (const double distance : { NearEdgeEndDistance - 0.5, NearEdgeEndDistance + 0.5 })
  {
    SCOPED_TRACE(distance);
    ags::NotchDiagramOptions options = Options();
    options.minEdgeEndDistance = distance;
    const Diagrammed d = BuildDiagram({ LWithProjectionNearAnEdgeEnd() }, options);
    ASSERT_EQ(d.diagram.splitLines.size(), 1u);
    EXPECT_EQ(SamePlace(d.End(d.diagram.splitLines[0]), NearEdgeEndProjection),
      distance < NearEdgeEndDistance);
  }
}

// ---- Frozen loops and edges --------------------------------------------------------------

TEST(FrozenConstraints, AFrozenLoopReceivesNoPairVertexInsideIt)
{
  const Diagrammed l = BuildDiagram({ LShape() }, Options(), { true });
  ASSERT_EQ(l.diagram.splitLines.size(), 1u);
  EXPECT_FALSE(InsideAnEdge(l.Face(), l.diagram.splitLines[0].to))
    << "the line ends inside an edge of the frozen outer loop";

  // The plate's first slot frozen: lines may start at its reflex corners, not end inside it.
  const Diagrammed plate = BuildDiagram(PlateWithSlots(), Options(), { false, true, false });
  ASSERT_FALSE(plate.diagram.splitLines.empty());
  for (const SplitLine& line : plate.diagram.splitLines)
  {
    EXPECT_FALSE(line.to.loop == 1 && InsideAnEdge(plate.Face(), line.to))
      << "a line ends inside an edge of the frozen slot at (" << plate.End(line).x << ", "
      << plate.End(line).y << ")";
  }
}

TEST(FrozenConstraints, AFrozenEdgeReceivesNoPairVertexInsideIt)
{
  const Diagrammed free = BuildDiagram({ LShape() });
  ASSERT_EQ(free.diagram.splitLines.size(), 1u);
  const LoopPlace chosen = free.diagram.splitLines[0].to;
  ASSERT_TRUE(InsideAnEdge(free.Face(), chosen));
  const ags::FrozenEdge frozen{ chosen.loop, EdgeOf(free.Face().loops[chosen.loop], chosen.node) };

  const Diagrammed d = BuildDiagram({ LShape() }, Options(), {}, { frozen });
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  const SplitLine& line = d.diagram.splitLines[0];
  EXPECT_TRUE(SamePlace(d.Start(line), { 20, 20, 0 }));
  EXPECT_FALSE(line.to.loop == frozen.loop && InsideAnEdge(d.Face(), line.to) &&
    EdgeOf(d.Face().loops[line.to.loop], line.to.node) == frozen.edge)
    << "the line ends inside the frozen edge " << frozen.edge;
  EXPECT_FALSE(SamePlace(d.End(line), free.End(free.diagram.splitLines[0])));
}

// ---- Candidates --------------------------------------------------------------------------

/// The smallest W of a single-line candidate (not one to another reflex vertex) leaving the
/// reflex vertex `from`, or infinity when there is none.
double BestSingleCandidate(const ags::NotchDiagram& diagram, const LoopPlace& from)
{
  double best = std::numeric_limits<double>::infinity();
  for (const SplitLine& candidate : diagram.candidates)
  {
    if (candidate.from == from && !candidate.resolvesBoth)
    {
      best = std::min(best, candidate.factor);
    }
  }
  return best;
}

bool ResolvedByAPairLine(const ags::NotchDiagram& diagram, const LoopPlace& reflex)
{
  return std::any_of(diagram.splitLines.begin(),
    diagram.splitLines.end(),
    [&](const SplitLine& line)
    { return line.resolvesBoth && (line.from == reflex || line.to == reflex); });
}

TEST(KeptCandidates, HaveWNotBelowTheChosenSplitLine)
{
  const std::vector<std::pair<const char*, std::vector<Outline>>> shapes{ { "L", { LShape() } },
    { "T", { TShape() } },
    { "L with a projection near an edge end", { LWithProjectionNearAnEdgeEnd() } },
    { "plate with slots", PlateWithSlots() } };
  for (const auto& shape : shapes)
  {
    SCOPED_TRACE(shape.first);
    ags::NotchDiagramOptions options = Options();
    options.keepCandidates = true;
    const Diagrammed kept = BuildDiagram(shape.second, options);
    ExpectSameLines(kept, BuildDiagram(shape.second));
    EXPECT_FALSE(kept.diagram.candidates.empty());
    for (const SplitLine& line : kept.diagram.splitLines)
    {
      if (line.resolvesBoth)
      {
        // Eqn (6): the one line is cheaper than the two it replaces.
        EXPECT_LT(line.factor,
          BestSingleCandidate(kept.diagram, line.from) +
            BestSingleCandidate(kept.diagram, line.to));
        continue;
      }
      if (ResolvedByAPairLine(kept.diagram, line.from))
      {
        continue;
      }
      for (const SplitLine& candidate : kept.diagram.candidates)
      {
        if (candidate.from == line.from)
        {
          EXPECT_GE(candidate.factor, line.factor * (1.0 - FactorTolerance))
            << "a candidate to (" << kept.End(candidate).x << ", " << kept.End(candidate).y
            << ") has a smaller W than the chosen line to (" << kept.End(line).x << ", "
            << kept.End(line).y << ")";
        }
      }
    }
  }
}

// ---- Fallbacks and option checks ------------------------------------------------------------

TEST(NotchFallbacks, ARegularLineIsNoFallback)
{
  const Diagrammed d = BuildDiagram({ LShape() });
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  EXPECT_EQ(d.diagram.splitLines[0].fallback, ags::SplitLineFallback::None);
}

TEST(NotchFallbacks, AnEndDistanceNoLineKeepsIsDroppedAndSaidSo)
{
  // The L with its outer corner cut off: the reflex vertex (20, 20) sees only the chamfer in
  // its resolving directions, whose ends no line reaches.
  const Outline chamferedL{ { 35, 0 }, { 60, 0 }, { 60, 20 }, { 20, 20 }, { 20, 50 }, { 0, 50 }, { 0, 35 } };
  ags::NotchDiagramOptions options = Options();
  options.minEdgeEndDistance = 1e6;
  const Diagrammed d = BuildDiagram({ chamferedL }, options);
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  EXPECT_EQ(d.diagram.splitLines[0].fallback, ags::SplitLineFallback::NoEndDistance);
  EXPECT_TRUE(SamePlace(d.Start(d.diagram.splitLines[0]), { 20, 20, 0 }));
}

TEST(NotchFallbacks, ASharpTipWithNothingInItsSectorTakesTheSectorMiddle)
{
  // A 354-degree tip at (20, 15) over a slanted bottom edge.
  const Outline notched{ { 0, 0 }, { 40, 10 }, { 40, 40 }, { 20.5, 40 }, { 20, 15 }, { 19.5, 40 }, { 0, 40 } };
  const Diagrammed d = BuildDiagram({ notched });
  ASSERT_EQ(d.diagram.splitLines.size(), 1u);
  EXPECT_EQ(d.diagram.splitLines[0].fallback, ags::SplitLineFallback::SectorMiddle);
}

TEST(NotchOptions, NaNParametersAreErrorsNamingThem)
{
  const ags::ConcavityResult marked = Mark(Loops({ LShape() }), ElementSize);
  const double nan = std::nan("");
  const std::vector<std::pair<const char*, void (*)(ags::NotchDiagramOptions&, double)>> parameters{
    { "SplitAngleTolerance", [](ags::NotchDiagramOptions& o, double v) { o.splitAngleTolerance = v; } },
    { "AngleWeight", [](ags::NotchDiagramOptions& o, double v) { o.angleWeight = v; } },
    { "LengthWeight", [](ags::NotchDiagramOptions& o, double v) { o.lengthWeight = v; } },
    { "MinEdgeEndDistance", [](ags::NotchDiagramOptions& o, double v) { o.minEdgeEndDistance = v; } },
  };
  for (const auto& [name, set] : parameters)
  {
    ags::NotchDiagramOptions options = Options();
    set(options, nan);
    try
    {
      ags::BuildNotchDiagram(marked.faces.at(0), options);
      ADD_FAILURE() << name << " NaN gives no error";
    }
    catch (const ags::InputError& error)
    {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  }
}

// ---- Dent diagram ------------------------------------------------------------------------

TEST(DentDiagram, OnAnLExtendsBothEdgesAtTheReflexVertex)
{
  ags::NotchDiagramOptions options = Options();
  options.type = ags::DiagramType::Dent;
  const Diagrammed d = BuildDiagram({ LShape() }, options);
  ASSERT_EQ(d.diagram.splitLines.size(), 2u);
  std::vector<Vec3> ends;
  for (const SplitLine& line : d.diagram.splitLines)
  {
    EXPECT_TRUE(SamePlace(d.Start(line), { 20, 20, 0 }));
    ends.push_back(d.End(line));
  }
  // The edge from (60,20) extended to the left edge, the edge from (20,50) down to the bottom.
  EXPECT_TRUE((SamePlace(ends[0], { 0, 20, 0 }) && SamePlace(ends[1], { 20, 0, 0 })) ||
    (SamePlace(ends[0], { 20, 0, 0 }) && SamePlace(ends[1], { 0, 20, 0 })));
  EXPECT_EQ(d.diagram.partCount, 3u);
}

TEST(DentDiagram, LinesThatReachOneBoundaryPointShareItsPairVertex)
{
  // From the fuzzer: the edge down from the reflex vertex (100,100) and the hole's slanted
  // edge extended from (60,40) both reach (100,0), 1.4e-14 apart after the face's rotation
  // into its plane; two pair vertices there gave stage 3 a segment it refused as duplicate
  // points, and the fuzzer's graph a sliver.
  ags::NotchDiagramOptions options = Options(10.0);
  options.type = ags::DiagramType::Dent;
  const Diagrammed d = BuildDiagram(
    { { { 0, 0 }, { 200, 0 }, { 200, 100 }, { 100, 100 }, { 100, 200 }, { 0, 40 } },
      { { 40, 60 }, { 60, 60 }, { 60, 40 } } },
    options);
  std::vector<const SplitLine*> atTheCorner;
  for (const SplitLine& line : d.diagram.splitLines)
  {
    if (line.endsOnLine == SplitLine::NoLine && SamePlace(d.End(line), { 100, 0, 0 }))
    {
      atTheCorner.push_back(&line);
    }
  }
  ASSERT_EQ(atTheCorner.size(), 2u);
  EXPECT_TRUE(atTheCorner[0]->to == atTheCorner[1]->to);
  EXPECT_EQ(atTheCorner[0]->end.x, atTheCorner[1]->end.x);
  EXPECT_EQ(atTheCorner[0]->end.y, atTheCorner[1]->end.y);
}

// ---- Scale and placement -----------------------------------------------------------------

/// A plus sign of arm width 20 around (30, 30): four reflex corners, the corners of the
/// middle square, whose sides are chords that meet at them.
Outline Plus()
{
  return { { 20, 0 }, { 40, 0 }, { 40, 20 }, { 60, 20 }, { 60, 40 }, { 40, 40 }, { 40, 60 },
    { 20, 60 }, { 20, 40 }, { 0, 40 }, { 0, 20 }, { 20, 20 } };
}

class PlacedDiagrams : public ::testing::TestWithParam<PlacementCase>
{
};

TEST_P(PlacedDiagrams, CountTheSameLinesAndPartsAsAtScaleOne)
{
  // Crossings are decided by exact predicates and the tolerances are the face's: neither
  // the unit of length nor the distance from the origin changes the diagrams.
  const Placement& placement = GetParam().placement;
  for (const ags::DiagramType type :
    { ags::DiagramType::Notch, ags::DiagramType::Dent, ags::DiagramType::MinimumRectangles })
  {
    SCOPED_TRACE("diagram type " + std::to_string(static_cast<int>(type)));
    ags::NotchDiagramOptions options = Options();
    options.type = type;
    const Diagrammed reference = BuildDiagram({ Plus() }, options);
    options.elementSize *= placement.scale;
    Diagrammed placed{ Mark(Loops({ Plus() }, placement), options.elementSize), {} };
    placed.diagram = ags::BuildNotchDiagram(placed.Face(), options);
    EXPECT_EQ(placed.diagram.splitLines.size(), reference.diagram.splitLines.size());
    EXPECT_EQ(placed.diagram.partCount, reference.diagram.partCount);
  }
}

INSTANTIATE_TEST_SUITE_P(Placements, PlacedDiagrams,
  ::testing::Values(PlacementCase{ "ScaledBy1em6", Scaled(InXyPlane(), 1e-6) },
    PlacementCase{ "ScaledBy1e6", Scaled(InXyPlane(), 1e6) },
    PlacementCase{ "Size1em3FarFromTheOrigin",
      Scaled(Rotated({ 0, 0, 1 }, 0.0, { 1e9, -2e9, 0 }), 1e-3) },
    PlacementCase{ "TurnedFarFromTheOrigin", Rotated({ 0, 0, 1 }, 30.0, { 1e5, -2e5, 0 }) },
    // 0.6 wide and 1e6 from the origin: rounding moves its points by 1e-10, 1e-8 of a
    // segment, and extensions missed the reflex vertices across (8 dent lines, 13 parts).
    PlacementCase{ "SmallTurnedFarFromTheOrigin", Scaled(Rotated({ 0, 0, 1 }, 30.0, { 1e8, -1e8, 0 }), 0.01) }),
  [](const ::testing::TestParamInfo<PlacementCase>& test) { return test.param.name; });

TEST(PlacedDiagrams, ThePlusSignHasItsPartsAtScaleOne)
{
  // Guards the placement tests against comparing two equally wrong counts: two parallel
  // notch lines resolve the four reflex vertices, the dent lines stop at each other in a
  // pinwheel round the middle square, and of the chords that meet two parallel ones are
  // chosen.
  ags::NotchDiagramOptions options = Options();
  EXPECT_EQ(BuildDiagram({ Plus() }, options).diagram.partCount, 3u);
  options.type = ags::DiagramType::Dent;
  EXPECT_EQ(BuildDiagram({ Plus() }, options).diagram.partCount, 5u);
  options.type = ags::DiagramType::MinimumRectangles;
  EXPECT_EQ(BuildDiagram({ Plus() }, options).diagram.partCount, 3u);
}

TEST(NotchVisibility, NoLinePassesThroughABoundaryNode)
{
  // A cluster of unit cells scaled by 1.3198006987453332 (from Python.PropertyFaces): the
  // reflex vertices at x = 3 (cells) line up, and the projection up from (3, 9) meets a
  // detection node of the top edge whose x is off 3 by rounding. The line to it, tilted by
  // 1e-15, passed beside the vertex (3, 10), ran along the edge to (3, 11), and stage 3
  // could not walk the faces.
  const double cells[][2] = { { 1, 9 }, { 3, 9 }, { 3, 8 }, { 4, 8 }, { 4, 7 }, { 5, 7 }, { 5, 5 },
    { 3, 5 }, { 3, 4 }, { 5, 4 }, { 5, 1 }, { 4, 1 }, { 4, 0 }, { 6, 0 }, { 6, 9 }, { 7, 9 },
    { 7, 10 }, { 12, 10 }, { 12, 11 }, { 6, 11 }, { 6, 10 }, { 4, 10 }, { 4, 12 }, { 2, 12 },
    { 2, 11 }, { 3, 11 }, { 3, 10 }, { 1, 10 } };
  const double scale = 1.3198006987453332;
  Outline outline;
  for (const auto& cell : cells)
  {
    outline.push_back({ scale * cell[0], scale * cell[1] });
  }
  const Diagrammed d = BuildDiagram({ outline }, Options(0.5));
  const double lc = ags::CharacteristicLength(outline);
  for (const SplitLine& line : d.diagram.splitLines)
  {
    const Point2 along = line.end - line.start;
    for (const BoundaryNode& node : d.Face().loops[0].nodes)
    {
      const double t = std::clamp(ags::Dot(node.position - line.start, along) / ags::Dot(along, along), 0.0, 1.0);
      const bool atAnEnd = ags::Length(node.position - line.start) <= 1e-9 * lc ||
        ags::Length(node.position - line.end) <= 1e-9 * lc;
      EXPECT_TRUE(atAnEnd || ags::Length(node.position - (line.start + t * along)) > 1e-9 * lc)
        << "the line from (" << line.start.x << ", " << line.start.y << ") to (" << line.end.x << ", "
        << line.end.y << ") passes (" << node.position.x << ", " << node.position.y << ")";
    }
  }
}

} // namespace
