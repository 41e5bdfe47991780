// SPDX-License-Identifier: GPL-3.0-or-later
#include "SubmapVertices.h"

#include "InputError.h"

namespace ags
{

SubmapMesh MeshSubmapWithSharpTurns(const std::vector<Point2>& points, const std::vector<bool>& stageVertices,
  const std::vector<bool>& sharpTurns, const std::vector<std::vector<std::size_t>>& cycles,
  const SubmapOptions& options, const EdgeDescriber& describe, const ItemNamer& faceName,
  const ItemNamer& pointName, const PlaceNamer& placeName, const ProgressCallback& progress)
{
  std::vector<bool> vertices = stageVertices;
  for (std::size_t p = 0; p < vertices.size() && p < sharpTurns.size(); ++p)
  {
    vertices[p] = vertices[p] || sharpTurns[p];
  }
  try
  {
    return MeshSubmap(points, vertices, cycles, options, describe, faceName, pointName, placeName, progress);
  }
  catch (const InputError&)
  {
    if (vertices == stageVertices)
    {
      throw;
    }
    return MeshSubmap(points, stageVertices, cycles, options, describe, faceName, pointName, placeName, progress);
  }
}

} // namespace ags
