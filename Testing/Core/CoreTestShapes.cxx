// SPDX-License-Identifier: GPL-3.0-or-later
#include "CoreTestShapes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace agstest
{
using ags::Point2;
using ags::Vec3;

namespace
{
double Radians(double degrees)
{
  return degrees * ags::Pi / 180.0;
}

/// Rodrigues' rotation of `p` about the unit vector `k`.
Vec3 Rotate(Vec3 p, Vec3 k, double radians)
{
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  return c * p + s * ags::Cross(k, p) + ((1.0 - c) * ags::Dot(k, p)) * k;
}
} // namespace

Outline Rectangle(double x0, double y0, double x1, double y1)
{
  return { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
}

Outline Reversed(Outline outline)
{
  std::reverse(outline.begin() + 1, outline.end());
  return outline;
}

Outline Circle(Point2 centre, double radius, int samples)
{
  Outline outline;
  for (int i = 0; i < samples; ++i)
  {
    const double angle = 2.0 * ags::Pi * i / samples;
    outline.push_back({ centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle) });
  }
  return outline;
}

Outline Arc(Point2 centre, double radius, double startDegrees, double endDegrees,
  double stepDegrees)
{
  const double sweep = std::fabs(endDegrees - startDegrees);
  const int steps = static_cast<int>(std::lround(sweep / stepDegrees));
  Outline outline;
  for (int i = 0; i <= steps; ++i)
  {
    const double angle = Radians(startDegrees + (endDegrees - startDegrees) * i / steps);
    outline.push_back({ centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle) });
  }
  return outline;
}

Outline Join(const std::vector<Outline>& pieces)
{
  Outline outline;
  for (const Outline& piece : pieces)
  {
    outline.insert(outline.end(), piece.begin(), piece.end());
  }
  return outline;
}

Outline LShape()
{
  return { { 0, 0 }, { 60, 0 }, { 60, 20 }, { 20, 20 }, { 20, 50 }, { 0, 50 } };
}

Outline TShape()
{
  return { { 20, 0 }, { 40, 0 }, { 40, 40 }, { 60, 40 }, { 60, 60 }, { 0, 60 }, { 0, 40 },
    { 20, 40 } };
}

Outline LWithFillet()
{
  // The arc starts at (30,20) (angle 270 about the centre) and ends at (20,30) (angle 180).
  return Join({ { { 0, 0 }, { 60, 0 }, { 60, 20 } },
    Arc(LFilletCentre, LFilletRadius, 270.0, 180.0, 10.0), { { 20, 60 }, { 0, 60 } } });
}

std::vector<Outline> PlateWithSlots()
{
  return { Rectangle(0, 0, 120, 60), Rectangle(20, 15, 50, 45), Rectangle(70, 20, 100, 40) };
}

Vec3 Placement::Apply(Point2 p) const
{
  return origin + scale * (p.x * u + p.y * v);
}

Placement InXyPlane()
{
  return {};
}

Placement InPlaneX(double x)
{
  return { { x, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, 1.0 };
}

Placement Rotated(Vec3 axis, double degrees, Vec3 translation)
{
  const Vec3 k = (1.0 / ags::Length(axis)) * axis;
  return { translation, Rotate({ 1, 0, 0 }, k, Radians(degrees)),
    Rotate({ 0, 1, 0 }, k, Radians(degrees)), 1.0 };
}

Placement Scaled(Placement placement, double factor)
{
  placement.origin = factor * placement.origin;
  placement.scale *= factor;
  return placement;
}

void PrintTo(const PlacementCase& testCase, std::ostream* os)
{
  *os << testCase.name;
}

ags::InputLoop Loop(const Outline& outline, const Placement& placement, long long faceId)
{
  ags::InputLoop loop;
  for (const Point2& p : outline)
  {
    loop.points.push_back(placement.Apply(p));
  }
  loop.faceId = faceId;
  return loop;
}

std::vector<ags::InputLoop> Loops(const std::vector<Outline>& outlines, const Placement& placement)
{
  std::vector<ags::InputLoop> loops;
  for (const Outline& outline : outlines)
  {
    loops.push_back(Loop(outline, placement));
  }
  return loops;
}

ags::ConcavityOptions WithElementSize(double elementSize)
{
  ags::ConcavityOptions options;
  options.elementSize = elementSize;
  return options;
}

ags::ConcavityResult Mark(const std::vector<ags::InputLoop>& loops, double elementSize)
{
  return ags::MarkConcavity(ags::BuildFaces(loops, false), WithElementSize(elementSize));
}

std::vector<ags::Quad> GridQuads(std::size_t n, bool hole)
{
  std::vector<ags::Quad> quads;
  const auto row = static_cast<std::uint32_t>(n + 1);
  for (std::size_t j = 0; j < n; ++j)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (hole && i == n / 2 && j == n / 2)
      {
        continue;
      }
      const auto a = static_cast<std::uint32_t>(j * (n + 1) + i);
      quads.push_back({ a, a + 1, a + row + 1, a + row });
    }
  }
  return quads;
}

std::size_t CountKind(const ags::MarkedLoop& loop, ags::VertexKind kind)
{
  return static_cast<std::size_t>(std::count_if(loop.nodes.begin(), loop.nodes.end(),
    [kind](const ags::BoundaryNode& node) { return node.kind == kind; }));
}

std::size_t CountKind(const ags::ConcavityResult& result, ags::VertexKind kind)
{
  std::size_t count = 0;
  for (const ags::MarkedFace& face : result.faces)
  {
    for (const ags::MarkedLoop& loop : face.loops)
    {
      count += CountKind(loop, kind);
    }
  }
  return count;
}

std::vector<ags::VertexKind> Kinds(const ags::MarkedLoop& loop)
{
  std::vector<ags::VertexKind> kinds;
  for (const ags::BoundaryNode& node : loop.nodes)
  {
    kinds.push_back(node.kind);
  }
  return kinds;
}

std::vector<ags::BoundaryNode> NodesOfKind(const ags::MarkedFace& face, ags::VertexKind kind)
{
  std::vector<ags::BoundaryNode> nodes;
  for (const ags::MarkedLoop& loop : face.loops)
  {
    for (const ags::BoundaryNode& node : loop.nodes)
    {
      if (node.kind == kind)
      {
        nodes.push_back(node);
      }
    }
  }
  return nodes;
}

Vec3 InSpace(const ags::MarkedFace& face, const ags::BoundaryNode& node)
{
  return face.frame.ToSpace(node.position);
}

double Distance(Vec3 a, Vec3 b)
{
  return ags::Length(a - b);
}

std::string KindName(ags::VertexKind kind)
{
  switch (kind)
  {
    case ags::VertexKind::Boundary:
      return "Boundary";
    case ags::VertexKind::Corner:
      return "Corner";
    case ags::VertexKind::Reflex:
      return "Reflex";
    case ags::VertexKind::VirtualReflex:
      return "VirtualReflex";
    case ags::VertexKind::Pair:
      return "Pair";
    case ags::VertexKind::Interior:
      return "Interior";
    case ags::VertexKind::Bridge:
      return "Bridge";
  }
  return "unknown";
}

} // namespace agstest

void ags::PrintTo(VertexKind kind, std::ostream* os)
{
  *os << agstest::KindName(kind);
}
