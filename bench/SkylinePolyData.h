// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SkylinePolyData.h
 * @brief A skyline outline (Skyline.h) as the filters' input: one closed polyline.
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

inline vtkSmartPointer<vtkPolyData> SkylinePolyData(const std::vector<Point2>& outline)
{
  auto input = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (const Point2& p : outline)
  {
    ids.push_back(points->InsertNextPoint(p.x, p.y, 0.0));
  }
  ids.push_back(0);
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  input->SetPoints(points);
  input->SetLines(lines);
  return input;
}

} // namespace bench
} // namespace ags

#endif
