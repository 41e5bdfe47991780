// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target over the VTK-free core: the fuzz bytes become loops (an outer loop, maybe
// holes), chords and parameters, run through stages 1 and 2 (BuildFaces, MarkConcavity,
// BuildNotchDiagram of each type) and, on a face without holes, stages 3 and 4 with the
// chords as virtual edges (BuildVirtualFaces, MeshSubmap). An input error is a clean
// refusal; a crash, a sanitizer report or a broken invariant aborts:
// - every split line starts at a reflex vertex and ends at a finite point;
// - the virtual faces tile the face (CheckPartition, CGAL's exact predicates);
// - the mesh's nodes are finite and its quads' signed areas sum to the face's area.
//
// Bytes: [element size][diagram type][loop count], then per loop [point count] and that many
// (x, y) byte pairs on a 256 x 256 grid, then (i, j) byte pairs, chords between vertices
// i and j of the outer loop (Testing/Fuzz/make_seeds.py writes Data/'s faces so).
#include "Concavity.h"
#include "Faces.h"
#include "InputError.h"
#include "NotchDiagram.h"
#include "PartitionCheck.h"
#include "SubmapMesher.h"
#include "VirtualEdgeCheck.h"
#include "VirtualTopology.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

[[noreturn]] void Broken(const char* invariant)
{
  std::fprintf(stderr, "invariant broken: %s\n", invariant);
  std::abort();
}

bool Finite(ags::Point2 p)
{
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void CheckDiagram(const ags::MarkedFace& face, const ags::NotchDiagramOptions& options)
{
  const ags::NotchDiagram diagram = ags::BuildNotchDiagram(face, options);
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
}

/// Stages 3 and 4 on the outer loop of a face without holes, with the chords among its
/// vertices that stay inside it as virtual edges.
void CheckPartitionAndMesh(const ags::Face& face, const std::vector<std::pair<unsigned, unsigned>>& chords,
  double elementSize)
{
  const std::vector<ags::Point2>& points = face.loops[0].points;
  const std::size_t n = points.size();
  std::vector<std::vector<std::size_t>> loops(1);
  for (std::size_t i = 0; i < n; ++i)
  {
    loops[0].push_back(i);
  }
  std::vector<std::vector<std::size_t>> virtualEdges;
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
      ags::CheckVirtualEdgesInside(points, loops, { { a, b } }, {});
      virtualEdges.push_back({ a, b });
    }
    catch (const ags::InputError&)
    {
      // a chord that leaves the face is no virtual edge
    }
  }
  const ags::VirtualTopologyResult topology = ags::BuildVirtualFaces(points, loops, virtualEdges, 30.0, 5.0);
  std::vector<std::vector<std::size_t>> parts;
  for (const ags::VirtualFace& part : topology.faces)
  {
    parts.push_back(part.vertices);
  }
  if (!ags::CheckPartition(topology.points, loops, parts).empty())
  {
    Broken("the virtual faces do not tile the face");
  }
  ags::SubmapOptions options;
  options.elementSize = elementSize;
  options.maximumNodeCount = 100000;
  const ags::SubmapMesh mesh = ags::MeshSubmap(topology.points,
    std::vector<bool>(topology.points.size(), true), parts, options);
  double twiceArea = 0.0;
  for (const ags::Quad& quad : mesh.quads)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      const ags::Point2 p = mesh.nodes[quad[k]];
      const ags::Point2 q = mesh.nodes[quad[(k + 1) % 4]];
      if (!Finite(p))
      {
        Broken("a mesh node is not finite");
      }
      twiceArea += p.x * q.y - p.y * q.x;
    }
  }
  const double faceArea = ags::TwiceSignedArea(points);
  if (!(std::fabs(twiceArea - faceArea) <= 1e-6 * std::fabs(faceArea)))
  {
    Broken("the quads' areas do not sum to the face's");
  }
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
        CheckDiagram(face, diagram);
      }
      catch (const ags::InputError&)
      {
        // no admissible split line, or not rectilinear (minimum rectangles): refused cleanly
      }
    }
    if (faces[0].loops.size() == 1)
    {
      CheckPartitionAndMesh(faces[0], chords, elementSize);
    }
  }
  catch (const ags::InputError&)
  {
    // bad loops, or a partition the mesher refuses: refused cleanly
  }
  return 0;
}
