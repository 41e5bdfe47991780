// SPDX-License-Identifier: GPL-3.0-or-later
#include "DentDiagram.h"

#include <set>
#include <tuple>
#include <utility>

namespace ags
{
namespace diagram
{

NotchDiagram BuildDent(DiagramBuilder& builder)
{
  NotchDiagram diagram;
  diagram.reflexCount = builder.Reflex.size();
  std::set<std::pair<std::tuple<std::size_t, double>, std::tuple<std::size_t, double>>> placed;
  const LoopProgress progress(builder.Progress, builder.Reflex.size(), 0.1, 0.9, ReflexPerReport);
  for (std::size_t r = 0; r < builder.Reflex.size(); ++r)
  {
    progress(r);
    const std::size_t g = builder.Reflex[r];
    // Extend both edges at the reflex vertex into the face, to the first boundary point.
    for (const Point2& direction : builder.EdgeExtensions(g))
    {
      const auto extension = builder.Extend(g, direction);
      if (!extension)
      {
        continue;
      }
      const FarEnd hit = extension->end;
      const auto from = std::make_tuple(g, 0.0);
      const auto to = std::make_tuple(hit.segment, hit.t);
      if (placed.insert(from < to ? std::make_pair(from, to) : std::make_pair(to, from)).second)
      {
        diagram.splitLines.push_back(builder.MakeLine(g, hit, builder.Factor(g, hit), false));
      }
    }
  }
  builder.EndExtensions(diagram);
  return diagram;
}

} // namespace diagram
} // namespace ags
