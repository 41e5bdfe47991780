// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target over the VTK-free core: the fuzz bytes become loops (an outer loop, maybe
// holes), chords and parameters, run through stages 1 and 2 (BuildFaces, MarkConcavity,
// BuildNotchDiagram of the type the bytes pick) and on to stages 3 and 4 as the filters
// chain them: the diagram's graph, as vtkNotchDiagramBuilder writes it (BuildDiagramGraph),
// becomes the virtual topology (BuildVirtualFaces), meshed as vtkSubmapTFIMesher meshes it
// (MeshSubmapWithSharpTurns). A face without holes is also cut by the chords among its
// vertices that stay inside it, and meshed. An input error is a clean refusal; a crash, a
// sanitizer report or a broken invariant aborts:
// - every split line starts at a reflex vertex and ends at a finite point;
// - the virtual faces tile the face (CheckPartition, CGAL's exact predicates);
// - the mesh: finite nodes; conforming (no edge in more than two quads, none walked the same
//   way by two, the edges of one quad walking each loop of the face exactly once with their
//   ends on it); no inverted quad (every corner's scaled Jacobian > 0; with
//   AGS_FUZZ_COUNT_INVERSIONS, each such quad counted by the mesh, never fewer); every
//   vertex of the
//   loops a node; the quads' areas summing to the face's (up to what the chords between
//   boundary nodes cut off the loops, bounded by the perimeter times the loop points' largest
//   distance from the mesh's boundary).
//
// Bytes: [element size][diagram type][loop count], then per loop [point count] and that many
// (x, y) byte pairs on a 256 x 256 grid, then (i, j) byte pairs, chords between vertices
// i and j of the outer loop (Testing/Fuzz/make_seeds.py writes Data/'s faces so).
#include "Concavity.h"
#include "DiagramGraph.h"
#include "Faces.h"
#include "InputError.h"
#include "NotchDiagram.h"
#include "PartitionCheck.h"
#include "SubmapMesher.h"
#include "SubmapVertices.h"
#include "VirtualEdgeCheck.h"
#include "VirtualTopology.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace
{

/// Reads the fuzz bytes in order; past their end, zeros.
class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  unsigned Next() { return this->At < this->Size ? this->Data[this->At++] : 0u; }
  bool Done() const { return this->At >= this->Size; }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

/// With AGS_FUZZ_COUNT_INVERSIONS set, inverted and flat quads need only be counted by the
/// mesh (its InvertedQuadCount and warning: never fewer than there are). Stage 4 still folds
/// some faces with vertices of 190-230 degrees, which no stage cuts (docs/ROBUSTNESS.md,
/// Testing/Fuzz/Known/), and CI's bounded run looks for the other failures until that is fixed.
const bool CountInversions = std::getenv("AGS_FUZZ_COUNT_INVERSIONS") != nullptr;

/// With AGS_FUZZ_PRINT_INPUT set, each input is printed as the face it decodes to, for
/// turning a crash into a core test (docs/ROBUSTNESS.md).
const bool PrintInput = std::getenv("AGS_FUZZ_PRINT_INPUT") != nullptr;

void Print(double elementSize, ags::DiagramType type, const std::vector<ags::InputLoop>& loops,
  const std::vector<std::pair<unsigned, unsigned>>& chords)
{
  static const char* const typeNames[] = { "Notch", "Dent", "MinimumRectangles" };
  std::fprintf(stderr, "ElementSize %g, DiagramType %s\n", elementSize, typeNames[static_cast<int>(type)]);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    std::fprintf(stderr, "loop %zu:", l);
    for (const ags::Vec3& p : loops[l].points)
    {
      std::fprintf(stderr, " (%g, %g)", p.x, p.y);
    }
    std::fprintf(stderr, "\n");
  }
  std::fprintf(stderr, "chords (outer loop's points, modulo its point count):");
  for (const auto& [i, j] : chords)
  {
    std::fprintf(stderr, " %u-%u", i, j);
  }
  std::fprintf(stderr, "\n");
}

[[noreturn]] void Broken(const char* invariant)
{
  std::fprintf(stderr, "invariant broken: %s\n", invariant);
  std::abort();
}

bool Finite(ags::Point2 p)
{
  return std::isfinite(p.x) && std::isfinite(p.y);
}

ags::NotchDiagram CheckDiagram(const ags::MarkedFace& face, const ags::NotchDiagramOptions& options)
{
  ags::NotchDiagram diagram = ags::BuildNotchDiagram(face, options);
  for (const ags::SplitLine& line : diagram.splitLines)
  {
    const ags::VertexKind from = diagram.face.loops.at(line.from.loop).nodes.at(line.from.node).kind;
    if (from != ags::VertexKind::Reflex && from != ags::VertexKind::VirtualReflex)
    {
      Broken("a split line starts at a node that is not a reflex vertex");
    }
    if (!Finite(line.start) || !Finite(line.end))
    {
      Broken("a split line has a non-finite end");
    }
  }
  return diagram;
}

/// The nearest point of the loops' segments to p: (loop, arclength along it, distance).
struct BoundaryPlace
{
  std::size_t loop = 0;
  double arclength = 0.0;
  double distance = 0.0;
};

BoundaryPlace NearestOnLoops(const std::vector<ags::Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops, ags::Point2 p)
{
  BoundaryPlace best{ 0, 0.0, INFINITY };
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    double arclength = 0.0;
    for (std::size_t k = 0; k < loops[l].size(); ++k)
    {
      const ags::Point2 a = points[loops[l][k]];
      const ags::Point2 d = points[loops[l][(k + 1) % loops[l].size()]] - a;
      const double length = ags::Length(d);
      const double t = length > 0.0 ? std::clamp(ags::Dot(p - a, d) / (length * length), 0.0, 1.0) : 0.0;
      const double distance = ags::Length(p - (a + t * d));
      if (distance < best.distance)
      {
        best = { l, arclength + t * length, distance };
      }
      arclength += length;
    }
  }
  return best;
}

/// Aborts unless the mesh of the face (`loops` over `points`, `vertex` per point) keeps the
/// mesh invariants (see the file's comment).
void CheckMesh(const std::vector<ags::Point2>& points, const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<bool>& vertex, const ags::SubmapMesh& mesh)
{
  // Vertices keep their coordinates exactly (the core's mesh has no input boundary to move
  // them to).
  std::set<std::pair<double, double>> nodes;
  for (const ags::Point2& node : mesh.nodes)
  {
    nodes.emplace(node.x, node.y);
  }
  for (const auto& loop : loops)
  {
    for (std::size_t id : loop)
    {
      if (vertex[id] && nodes.count({ points[id].x, points[id].y }) == 0)
      {
        Broken("a vertex of the face is no mesh node");
      }
    }
  }
  double size = 0.0;
  double faceArea = 0.0;
  std::vector<double> loopLengths;
  for (const auto& loop : loops)
  {
    std::vector<ags::Point2> polygon;
    double length = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      polygon.push_back(points[loop[k]]);
      length += ags::Length(points[loop[(k + 1) % loop.size()]] - points[loop[k]]);
      size = std::max(size, ags::Length(points[loop[k]] - points[loops[0][0]]));
    }
    faceArea += 0.5 * ags::TwiceSignedArea(polygon);
    loopLengths.push_back(length);
  }
  const double tolerance = 1e-9 * size;
  std::map<std::pair<std::size_t, std::size_t>, int> uses; // (low, high) -> +1 per use low to high, -1 high to low
  std::map<std::pair<std::size_t, std::size_t>, int> counts;
  double quadArea = 0.0;
  std::size_t inverted = 0;
  for (const ags::Quad& quad : mesh.quads)
  {
    bool flatOrInverted = false;
    for (std::size_t k = 0; k < 4; ++k)
    {
      const ags::Point2 p = mesh.nodes[quad[k]];
      const ags::Point2 next = mesh.nodes[quad[(k + 1) % 4]];
      const ags::Point2 previous = mesh.nodes[quad[(k + 3) % 4]];
      if (!Finite(p))
      {
        Broken("a mesh node is not finite");
      }
      flatOrInverted = flatOrInverted || !(ags::Cross(next - p, previous - p) > 0.0);
      quadArea += 0.5 * ags::Cross(p, next);
      const auto key = std::minmax(quad[k], quad[(k + 1) % 4]);
      uses[key] += quad[k] < quad[(k + 1) % 4] ? 1 : -1;
      ++counts[key];
    }
    inverted += flatOrInverted ? 1 : 0;
  }
  if (inverted > 0 && !CountInversions)
  {
    Broken("a quad is inverted or flat (a corner's scaled Jacobian <= 0)");
  }
  const std::size_t counted =
    std::accumulate(mesh.faceInvertedQuads.begin(), mesh.faceInvertedQuads.end(), std::size_t{ 0 });
  if (inverted > counted)
  {
    Broken("the mesh counts fewer inverted or flat quads than it has");
  }
  std::vector<double> walked(loops.size(), 0.0);
  std::vector<std::pair<ags::Point2, ags::Point2>> boundary;
  for (const auto& [edge, count] : counts)
  {
    if (count > 2 || (count == 2 && uses[edge] != 0))
    {
      Broken("an edge is in more than two quads, or walked the same way by two");
    }
    if (count == 2)
    {
      continue;
    }
    // The one quad walks it from `from` to `to`, counter-clockwise.
    const bool lowFirst = uses[edge] > 0;
    const ags::Point2 from = mesh.nodes[lowFirst ? edge.first : edge.second];
    const ags::Point2 to = mesh.nodes[lowFirst ? edge.second : edge.first];
    const BoundaryPlace a = NearestOnLoops(points, loops, from);
    const BoundaryPlace b = NearestOnLoops(points, loops, to);
    if (a.distance > tolerance || b.distance > tolerance || a.loop != b.loop)
    {
      Broken("a boundary edge of the mesh does not lie on one loop of the face");
    }
    const double length = loopLengths[a.loop];
    walked[a.loop] += std::fmod(std::fmod(b.arclength - a.arclength, length) + length, length);
    boundary.emplace_back(from, to);
  }
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    // Outer loops run counter-clockwise, holes clockwise: the quads' way round both.
    if (!(std::fabs(walked[l] - loopLengths[l]) <= 1e-9 * loopLengths[l]))
    {
      Broken("the mesh's boundary edges do not walk a loop of the face exactly once");
    }
  }
  double off = 0.0;
  for (const auto& loop : loops)
  {
    for (std::size_t id : loop)
    {
      double nearest = INFINITY;
      for (const auto& [a, b] : boundary)
      {
        const ags::Point2 d = b - a;
        const double t = std::clamp(ags::Dot(points[id] - a, d) / ags::Dot(d, d), 0.0, 1.0);
        nearest = std::min(nearest, ags::Length(points[id] - (a + t * d)));
      }
      off = std::max(off, nearest);
    }
  }
  double perimeter = 0.0;
  for (double length : loopLengths)
  {
    perimeter += length;
  }
  // Boundary nodes within `off` of the loops' points move the area by up to perimeter x off,
  // however small off is (on a sliver 1e-9 of its area is less than that).
  const double allowed = 1e-9 * std::fabs(faceArea) + perimeter * off;
  if (!(std::fabs(quadArea - faceArea) <= allowed))
  {
    Broken("the quads' areas do not sum to the face's");
  }
}

/// Stage 1's FeatureAngle, which stage 3 counts corners by and stage 4 vertices.
const double FeatureAngle = ags::ConcavityOptions{}.featureAngle;

/// Stage 3 on a graph (its virtual faces checked to tile the face exactly), then stage 4 as
/// vtkSubmapTFIMesher runs it (the points that turn sharply as vertices too), its mesh checked.
void CheckPartitionAndMesh(const ags::DiagramGraph& graph, double elementSize, double splitAngleTolerance)
{
  const ags::VirtualTopologyResult topology = ags::BuildVirtualFaces(
    graph.Positions(), graph.loops, graph.VirtualEdges(), FeatureAngle, splitAngleTolerance);
  std::vector<std::vector<std::size_t>> parts;
  for (const ags::VirtualFace& part : topology.faces)
  {
    parts.push_back(part.vertices);
  }
  if (!ags::CheckPartition(topology.points, graph.loops, parts, ags::OverlapTest::EveryPair).empty())
  {
    Broken("the virtual faces do not tile the face");
  }
  std::vector<bool> vertex = graph.Vertices();
  vertex.resize(topology.points.size(), true); // the interior vertices where lines cross
  std::vector<bool> sharpTurn(topology.points.size(), false);
  for (std::size_t p = 0; p < graph.points.size(); ++p)
  {
    const ags::DiagramPoint& point = graph.points[p];
    sharpTurn[p] = point.kind == ags::VertexKind::Boundary && ags::TurnsSharply(point.interiorAngle, FeatureAngle);
  }
  ags::SubmapOptions options;
  options.elementSize = elementSize;
  options.maximumNodeCount = 100000;
  CheckMesh(topology.points, graph.loops, vertex,
    ags::MeshSubmapWithSharpTurns(topology.points, vertex, sharpTurn, parts, options));
}

/// The outer loop of a face without holes, every point a corner, with the chords among its
/// points that stay inside it as split lines.
ags::DiagramGraph ChordGraph(const ags::Face& face, const std::vector<std::pair<unsigned, unsigned>>& chords)
{
  ags::DiagramGraph graph;
  const std::vector<ags::Point2>& points = face.loops[0].points;
  const std::size_t n = points.size();
  graph.loops.resize(1);
  for (std::size_t i = 0; i < n; ++i)
  {
    graph.points.push_back({ points[i], ags::VertexKind::Corner, 180.0, { 0, i, 0.0 } });
    graph.loops[0].push_back(i);
  }
  graph.nodePoints = graph.loops;
  for (const auto& [i, j] : chords)
  {
    const std::size_t a = i % n;
    const std::size_t b = j % n;
    if (a == b || (a + 1) % n == b || (b + 1) % n == a)
    {
      continue;
    }
    try
    {
      ags::CheckVirtualEdgesInside(points, graph.loops, { { a, b } }, {});
      graph.splitLines.push_back({ a, b });
    }
    catch (const ags::InputError&)
    {
      // a chord that leaves the face is no virtual edge
    }
  }
  return graph;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  ByteReader bytes(data, size);
  const double elementSize = 1.0 + 0.25 * (bytes.Next() % 64);
  const auto type = static_cast<ags::DiagramType>(bytes.Next() % 3);
  std::vector<ags::InputLoop> loops(1 + bytes.Next() % 3);
  for (ags::InputLoop& loop : loops)
  {
    const unsigned count = 3 + bytes.Next() % 62;
    for (unsigned k = 0; k < count && !bytes.Done(); ++k)
    {
      const double x = bytes.Next();
      loop.points.push_back({ x, static_cast<double>(bytes.Next()), 0.0 });
    }
  }
  std::vector<std::pair<unsigned, unsigned>> chords;
  while (!bytes.Done() && chords.size() < 16)
  {
    const unsigned i = bytes.Next();
    chords.emplace_back(i, bytes.Next());
  }
  if (PrintInput)
  {
    Print(elementSize, type, loops, chords);
  }
  try
  {
    const std::vector<ags::Face> faces = ags::BuildFaces(loops, false);
    ags::ConcavityOptions marking;
    marking.elementSize = elementSize;
    marking.maximumNodeCount = 20000;
    const ags::ConcavityResult marked = ags::MarkConcavity(faces, marking);
    ags::NotchDiagramOptions diagram;
    diagram.elementSize = elementSize;
    diagram.type = type;
    diagram.threads = 1;
    for (const ags::MarkedFace& face : marked.faces)
    {
      try
      {
        CheckPartitionAndMesh(ags::BuildDiagramGraph(CheckDiagram(face, diagram), elementSize), elementSize,
          diagram.splitAngleTolerance);
      }
      catch (const ags::InputError&)
      {
        // no admissible split line, not rectilinear (minimum rectangles), or a mesh the
        // mesher refuses (contradicting counts, too many nodes): refused cleanly
      }
    }
    if (faces[0].loops.size() == 1)
    {
      CheckPartitionAndMesh(ChordGraph(faces[0], chords), elementSize, 5.0);
    }
  }
  catch (const ags::InputError&)
  {
    // bad loops, or a partition the mesher refuses: refused cleanly
  }
  return 0;
}
