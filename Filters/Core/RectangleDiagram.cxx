// SPDX-License-Identifier: GPL-3.0-or-later
#include "RectangleDiagram.h"

#include "ChordSelection.h"
#include "InputError.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ags
{
namespace diagram
{
namespace
{

constexpr std::size_t NoChord = std::numeric_limits<std::size_t>::max();

/// Throws InputError unless every boundary segment runs along the unit vector `axis` or
/// across it.
void CheckRectilinear(const FaceBoundary& edges, Point2 axis, const PlaceNamer& placeName)
{
  // CAD coordinates of an orthogonal face are exact to rounding: allow a millionth.
  constexpr double tolerance = 1e-6;
  for (std::size_t g = 0; g < edges.NodeCount(); ++g)
  {
    const Point2 along = Unit(edges.Position(edges.Next(g)) - edges.Position(g));
    const double off = std::min(std::fabs(Cross(along, axis)), std::fabs(Dot(along, axis)));
    if (off > tolerance)
    {
      const Point2 p = edges.Position(g);
      std::ostringstream s;
      s << "DiagramType MinimumRectangles needs a rectilinear face, but the boundary of loop "
        << edges.LoopOf(g) << " leaving node " << edges.LocalIndex(g) << " at " << placeName(p) << " runs at "
        << Degrees(std::asin(std::min(off, 1.0)))
        << " degrees to the axes of the outer loop's longest segment";
      throw InputError(s.str());
    }
  }
}

} // namespace

NotchDiagram BuildMinimumRectangles(DiagramBuilder& builder)
{
  // The axes: along and across the outer loop's longest segment, so that a slanted edge
  // is the one named when the face is not rectilinear. Of segments equally long (common on
  // grids), the first: which axis is "along" decides between equal optima below, and that
  // must not depend on rounding.
  Point2 axis{ 1.0, 0.0 };
  double longest = 0.0;
  for (std::size_t g = builder.Edges.LoopRange(0).first; g < builder.Edges.LoopRange(0).second; ++g)
  {
    const Point2 along = builder.Edges.Position(builder.Edges.Next(g)) - builder.Edges.Position(g);
    if (Length(along) > (1.0 + 1e-9) * longest)
    {
      longest = Length(along);
      axis = Unit(along);
    }
  }
  CheckRectilinear(builder.Edges, axis, builder.PlaceName);
  NotchDiagram diagram;
  diagram.reflexCount = builder.Reflex.size();
  const std::size_t reflexCount = builder.Reflex.size();
  std::vector<std::size_t> reflexIndex(builder.Edges.NodeCount(), NoChord);
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    reflexIndex[builder.Reflex[r]] = r;
  }

  // A chord: an extension from a reflex vertex that ends at another reflex vertex, where
  // it is an extension too (it resolves both).
  struct Chord
  {
    std::size_t a; ///< reflex indices, a < b
    std::size_t b;
  };
  std::vector<Chord> chords[2]; // horizontal, vertical
  std::vector<std::array<std::optional<DiagramBuilder::Extension>, 2>> extensions(reflexCount);
  std::vector<std::array<std::size_t, 2>> chordAt(reflexCount, { NoChord, NoChord });
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    const std::size_t g = builder.Reflex[r];
    for (const Point2& direction : builder.EdgeExtensions(g))
    {
      const int orientation = std::fabs(Dot(direction, axis)) > 0.5 ? 0 : 1;
      auto& extension = extensions[r][orientation];
      extension = builder.Extend(g, direction);
      if (!extension || !extension->end.IsNode())
      {
        continue;
      }
      const std::size_t q = reflexIndex[extension->end.segment];
      if (q != NoChord && q > r && builder.Resolves(extension->end.segment, -1.0 * direction))
      {
        chordAt[r][orientation] = chordAt[q][orientation] = chords[orientation].size();
        chords[orientation].push_back({ r, q });
      }
    }
  }

  // Chords meet where they share a reflex vertex or cross.
  std::vector<std::pair<std::size_t, std::size_t>> meetings;
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    if (chordAt[r][0] != NoChord && chordAt[r][1] != NoChord)
    {
      meetings.emplace_back(chordAt[r][0], chordAt[r][1]);
    }
  }
  auto segment = [&](const Chord& chord) {
    return Segment2{ builder.Edges.Position(builder.Reflex[chord.a]),
      builder.Edges.Position(builder.Reflex[chord.b]) };
  };
  std::vector<Segment2> horizontal;
  for (const Chord& chord : chords[0])
  {
    horizontal.push_back(segment(chord));
  }
  const SegmentGrid horizontalGrid(horizontal);
  for (std::size_t v = 0; v < chords[1].size(); ++v)
  {
    const Segment2 s = segment(chords[1][v]);
    const Segment2 box = BoxOf(s);
    horizontalGrid.VisitBox(box.a, box.b, [&](std::size_t h) {
      // A chord's ends are boundary vertices, which lie on no other chord: meeting
      // elsewhere is crossing.
      if (SegmentsCross(s, horizontal[h]))
      {
        meetings.emplace_back(h, v);
      }
    });
  }
  const std::vector<bool> chosen = LargestDisjointChords(chords[0].size(), chords[1].size(), meetings);

  std::vector<bool> resolved(reflexCount, false);
  for (int orientation : { 0, 1 })
  {
    const std::size_t offset = orientation == 0 ? 0 : chords[0].size();
    for (std::size_t c = 0; c < chords[orientation].size(); ++c)
    {
      if (!chosen[offset + c])
      {
        continue;
      }
      const Chord& chord = chords[orientation][c];
      resolved[chord.a] = resolved[chord.b] = true;
      const FarEnd end{ builder.Reflex[chord.b], 0.0 };
      diagram.splitLines.push_back(
        builder.MakeLine(builder.Reflex[chord.a], end, builder.Factor(builder.Reflex[chord.a], end), true));
    }
  }
  // One cut from each reflex vertex left, along its shorter extension that may end where
  // it does, stopped at the first line it meets. Of extensions equally long (common on
  // grids), the first, whatever rounding makes of them.
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    if (resolved[r])
    {
      continue;
    }
    const std::size_t g = builder.Reflex[r];
    const DiagramBuilder::Extension* shorter = nullptr;
    for (const auto& extension : extensions[r])
    {
      if (extension && !(extension->end.t > 0.0 && builder.Edges.EdgeFrozenAt(extension->end.segment)) &&
        (!shorter || extension->length < (1.0 - 1e-9) * shorter->length))
      {
        shorter = &*extension;
      }
    }
    if (!shorter)
    {
      const Point2 p = builder.Edges.Position(g);
      std::ostringstream s;
      s << "reflex vertex " << builder.Edges.LocalIndex(g) << " of loop " << builder.Edges.LoopOf(g)
        << " at " << builder.PlaceName(p)
        << " has no cut into rectangles: both extensions of its edges "
           "end inside frozen edges";
      throw InputError(s.str());
    }
    diagram.splitLines.push_back(builder.MakeLine(g, shorter->end, builder.Factor(g, shorter->end), false));
  }
  // Every part is a rectangle now, so every hole is joined: no bridge is needed.
  builder.EndExtensions(diagram);
  return diagram;
}

} // namespace diagram
} // namespace ags
