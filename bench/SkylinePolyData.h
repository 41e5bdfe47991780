// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SkylinePolyData.h
 * @brief Loops as the filters' input, one closed polyline each: a skyline outline
 * (Skyline.h), or an outer loop and its holes.
 */
#ifndef ags_bench_SkylinePolyData_h
#define ags_bench_SkylinePolyData_h

#include "Geometry.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <vector>

namespace ags
{
namespace bench
{

inline vtkSmartPointer<vtkPolyData> LoopsPolyData(const std::vector<std::vector<Point2>>& loops)
{
  auto input = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (const std::vector<Point2>& loop : loops)
  {
    ids.clear();
    for (const Point2& p : loop)
    {
      ids.push_back(points->InsertNextPoint(p.x, p.y, 0.0));
    }
    ids.push_back(ids.front());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  input->SetPoints(points);
  input->SetLines(lines);
  return input;
}

inline vtkSmartPointer<vtkPolyData> SkylinePolyData(const std::vector<Point2>& outline)
{
  return LoopsPolyData({ outline });
}

} // namespace bench
} // namespace ags

#endif
