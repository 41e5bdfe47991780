// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input to vtkConcavityMarker: each case must give exactly one error naming the problem
// (and the loop or cell where there is one) and an empty output; none may crash or hang.
// A valid face run afterwards must give a full output again.
#include "AgsTestUtilities.h"
#include "vtkConcavityMarker.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"

#include <array>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Loop = std::vector<std::array<double, 3>>;

enum class CellKind
{
  ClosedPolyline, // last id repeats the first
  OpenPolyline,
  Polygon
};

/// A polydata with one cell per loop; FaceId cell data when face ids are given.
vtkSmartPointer<vtkPolyData> MakeInput(const std::vector<Loop>& loops, CellKind kind,
  const std::vector<int>& faceIds = {})
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const Loop& loop : loops)
  {
    std::vector<vtkIdType> ids;
    for (const auto& p : loop)
    {
      ids.push_back(points->InsertNextPoint(p.data()));
    }
    if (kind == CellKind::ClosedPolyline)
    {
      ids.push_back(ids.front());
    }
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  data->SetPoints(points);
  if (kind == CellKind::Polygon)
  {
    data->SetPolys(cells);
  }
  else
  {
    data->SetLines(cells);
  }
  if (!faceIds.empty())
  {
    vtkNew<vtkIntArray> faceId;
    faceId->SetName("FaceId");
    for (int id : faceIds)
    {
      faceId->InsertNextValue(id);
    }
    data->GetCellData()->AddArray(faceId);
  }
  return data;
}

Loop Square(double x0, double y0, double size)
{
  return { { x0, y0, 0 }, { x0 + size, y0, 0 }, { x0 + size, y0 + size, 0 },
    { x0, y0 + size, 0 } };
}

struct Case
{
  std::string name;
  vtkSmartPointer<vtkPolyData> input;
  std::vector<std::string> expected; ///< all must appear in the one error message
  double elementSize = 1.0;
};

bool Run(const Case& c)
{
  vtkNew<vtkConcavityMarker> marker;
  vtkNew<agstest::ErrorCounter> errors;
  marker->AddObserver(vtkCommand::ErrorEvent, errors);
  marker->AddObserver(vtkCommand::WarningEvent, errors);
  marker->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  marker->SetInputData(c.input);
  marker->SetElementSize(c.elementSize);
  marker->Update();

  bool ok = true;
  if (errors->Errors.size() != 1)
  {
    std::cerr << c.name << ": expected exactly one error, got " << errors->Errors.size() << "\n";
    ok = false;
  }
  for (const std::string& word : c.expected)
  {
    if (errors->Errors.empty() || errors->Errors.front().find(word) == std::string::npos)
    {
      std::cerr << c.name << ": the error does not say \"" << word << "\": "
                << (errors->Errors.empty() ? "(none)" : errors->Errors.front()) << "\n";
      ok = false;
    }
  }
  vtkPolyData* output = marker->GetOutput();
  if (output->GetNumberOfPoints() != 0 || output->GetNumberOfCells() != 0)
  {
    std::cerr << c.name << ": the output is not empty\n";
    ok = false;
  }
  // Without VTK's "ERROR: In file, line" preamble, which would fail the test in ctest's log.
  const std::string message = errors->Errors.empty() ? std::string() : errors->Errors.front();
  const std::size_t text = message.find("): ");
  std::string reported = text == std::string::npos ? message : message.substr(text + 3);
  reported.erase(reported.find_last_not_of(" \n") + 1);

  // The same filter must recover on good input.
  errors->Errors.clear();
  marker->SetInputData(MakeInput({ Square(0, 0, 10) }, CellKind::ClosedPolyline));
  marker->SetElementSize(1.0);
  marker->Update();
  if (!errors->Errors.empty() || marker->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << c.name << ": the filter did not recover on a valid square\n";
    ok = false;
  }
  std::cout << (ok ? "ok   " : "FAIL ") << c.name << ": " << reported << "\n";
  return ok;
}

bool PrintSelfListsEveryParameter()
{
  vtkNew<vtkConcavityMarker> marker;
  std::ostringstream printed;
  marker->Print(printed);
  bool ok = true;
  for (const char* parameter :
    { "ElementSize", "DetectionSizeFactor", "AngleTolerance", "FeatureAngle", "MaximumNodeCount" })
  {
    if (printed.str().find(parameter) == std::string::npos)
    {
      std::cerr << "PrintSelf does not print " << parameter << "\n";
      ok = false;
    }
  }
  // Ranged parameters are clamped by their set macros.
  marker->SetAngleTolerance(500);
  marker->SetDetectionSizeFactor(-1);
  if (marker->GetAngleTolerance() != 89.0 || marker->GetDetectionSizeFactor() != 0.05)
  {
    std::cerr << "ranged parameters are not clamped\n";
    ok = false;
  }
  return ok;
}
} // namespace

int main()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Loop withNaN = Square(0, 0, 10);
  withNaN[2][1] = nan;
  Loop withInfinity = Square(0, 0, 10);
  withInfinity[1][0] = inf;
  Loop duplicate = Square(0, 0, 10);
  duplicate.insert(duplicate.begin() + 2, duplicate[2]);
  // Lobes of different sizes, so that the loop's net area is not zero.
  const Loop bowTie{ { 0, 0, 0 }, { 10, 10, 0 }, { 10, 0, 0 }, { 0, 4, 0 } };
  const Loop collinear{ { 0, 0, 0 }, { 5, 0, 0 }, { 10, 0, 0 } };
  vtkNew<vtkPolyData> empty;
  auto strips = MakeInput({ Square(0, 0, 10) }, CellKind::ClosedPolyline);
  strips->SetStrips(strips->GetLines());

  auto badPointId = MakeInput({ Square(0, 0, 10) }, CellKind::Polygon);
  const vtkIdType outOfRange[] = { 0, 1, 2, 99 };
  badPointId->GetPolys()->ReplaceCellAtId(0, 4, outOfRange);
  auto shortFaceIds = MakeInput({ Square(0, 0, 10), Square(20, 0, 10) }, CellKind::Polygon, { 3 });
  auto fractionalFaceId = MakeInput({ Square(0, 0, 10) }, CellKind::Polygon);
  vtkNew<vtkDoubleArray> fractional;
  fractional->SetName("FaceId");
  fractional->InsertNextValue(0.5);
  fractionalFaceId->GetCellData()->AddArray(fractional);

  const std::vector<Case> cases{
    { "point id out of range", badPointId, { "refers to point 99", "cell 0" } },
    { "branching open polylines",
      MakeInput({ { { 0, 0, 0 }, { 10, 0, 0 } }, { { 10, 0, 0 }, { 10, 10, 0 } },
                  { { 10, 0, 0 }, { 20, 0, 0 } } },
        CellKind::OpenPolyline),
      { "3 open polylines", "branch" } },
    { "FaceId array too short", shortFaceIds, { "FaceId", "1 values for 2 cells" } },
    { "FaceId not an integer", fractionalFaceId, { "FaceId", "not a whole number", "cell 0" } },
    { "empty input", empty, { "empty" } },
    { "open polyline", MakeInput({ Square(0, 0, 10) }, CellKind::OpenPolyline),
      { "open polyline", "cell 0" } },
    { "self-intersecting loop", MakeInput({ bowTie }, CellKind::ClosedPolyline),
      { "intersects itself", "loop 0" } },
    { "two loops crossing",
      MakeInput({ Square(0, 0, 10), Square(5, 5, 10) }, CellKind::ClosedPolyline),
      { "cross", "loop 0", "loop 1" } },
    { "loops touching at a vertex",
      MakeInput({ Square(0, 0, 10), Square(10, 10, 10) }, CellKind::ClosedPolyline),
      { "touch", "loop" } },
    { "duplicate consecutive points", MakeInput({ duplicate }, CellKind::Polygon),
      { "duplicate consecutive points", "loop 0" } },
    { "zero-area loop", MakeInput({ collinear }, CellKind::ClosedPolyline),
      { "zero area", "loop 0" } },
    { "NaN coordinate", MakeInput({ withNaN }, CellKind::ClosedPolyline),
      { "non-finite", "loop 0", "point 2" } },
    { "infinite coordinate", MakeInput({ withInfinity }, CellKind::ClosedPolyline),
      { "non-finite", "loop 0" } },
    { "hole outside every outer loop",
      MakeInput({ Square(0, 0, 10), Square(20, 0, 2) }, CellKind::ClosedPolyline, { 7, 7 }),
      { "hole outside every outer loop", "loop 1", "face 7" } },
    { "element size zero", MakeInput({ Square(0, 0, 10) }, CellKind::ClosedPolyline),
      { "ElementSize" }, 0.0 },
    { "element size negative", MakeInput({ Square(0, 0, 10) }, CellKind::ClosedPolyline),
      { "ElementSize" }, -2.0 },
    { "element size NaN", MakeInput({ Square(0, 0, 10) }, CellKind::ClosedPolyline),
      { "ElementSize" }, nan },
    { "element size too small", MakeInput({ Square(0, 0, 10) }, CellKind::ClosedPolyline),
      { "MaximumNodeCount", "loop 0" }, 1e-9 },
    { "triangle strips", strips, { "strips" } },
  };

  bool ok = PrintSelfListsEveryParameter();
  for (const Case& c : cases)
  {
    ok = Run(c) && ok;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
