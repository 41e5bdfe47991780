// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input to vtkNotchDiagramBuilder: a stage-1 output missing an array it needs, or
// arbitrary polydata fed to it directly. Each case must give exactly one error naming the
// problem and an empty output (even after a good run), and none may crash; the same filter
// must then recover on good input. Also: ranged parameters are clamped by their set macros,
// and PrintSelf prints every parameter.
#include "AgsTestUtilities.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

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
using Outline = std::vector<std::array<double, 2>>;

/// The L (0,0),(60,0),(60,20),(20,20),(20,50),(0,50): one reflex vertex.
const Outline LShape{ { 0, 0 }, { 60, 0 }, { 60, 20 }, { 20, 20 }, { 20, 50 }, { 0, 50 } };
const Outline Square{ { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } };
/// A plate [0,60] x [0,40] with the square hole [20,40] x [10,30].
const std::vector<Outline> PlateWithHole{ { { 0, 0 }, { 60, 0 }, { 60, 40 }, { 0, 40 } },
  { { 20, 10 }, { 40, 10 }, { 40, 30 }, { 20, 30 } } };
constexpr double ElementSize = 5.0;

/// One closed polyline per outline, in the plane z = 0.
vtkSmartPointer<vtkPolyData> Polylines(const std::vector<Outline>& outlines)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const Outline& outline : outlines)
  {
    std::vector<vtkIdType> ids;
    for (const auto& p : outline)
    {
      ids.push_back(points->InsertNextPoint(p[0], p[1], 0.0));
    }
    ids.push_back(ids.front());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

/// A stage-1 output (vtkConcavityMarker's) of the outlines, to be spoiled by a case.
vtkSmartPointer<vtkPolyData> StageOne(const std::vector<Outline>& outlines)
{
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(Polylines(outlines));
  marker->SetElementSize(ElementSize);
  marker->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(marker->GetOutput());
  return data;
}

vtkSmartPointer<vtkPolyData> WithoutPointArray(const char* name)
{
  auto data = StageOne({ LShape });
  data->GetPointData()->RemoveArray(name);
  return data;
}

vtkSmartPointer<vtkPolyData> WithoutFieldArray(const char* name)
{
  auto data = StageOne({ LShape });
  data->GetFieldData()->RemoveArray(name);
  return data;
}

vtkSmartPointer<vtkPolyData> WithFieldValue(const char* name, double value)
{
  auto data = StageOne({ LShape });
  data->GetFieldData()->GetArray(name)->SetTuple1(0, value);
  return data;
}

vtkSmartPointer<vtkPolyData> WithVertexKindOf(unsigned char kind)
{
  auto data = StageOne({ LShape });
  vtkDataArray* kinds = data->GetPointData()->GetArray("VertexKind");
  kinds->SetTuple1(kinds->GetNumberOfTuples() / 2, kind);
  return data;
}

/// The plate's stage-1 output with its hole walked the other way round: counter-clockwise.
vtkSmartPointer<vtkPolyData> HoleReversed()
{
  auto data = StageOne(PlateWithHole);
  vtkDataArray* loopIds = data->GetCellData()->GetArray("LoopId");
  for (vtkIdType line = 0; line < data->GetNumberOfLines(); ++line)
  {
    if (loopIds->GetTuple1(data->GetNumberOfVerts() + line) == 1.0)
    {
      data->GetLines()->ReverseCellAtId(line);
    }
  }
  return data;
}

/// The L's stage-1 loop without its closing point.
vtkSmartPointer<vtkPolyData> LoopOpened()
{
  auto data = StageOne({ LShape });
  vtkNew<vtkIdList> ids;
  data->GetLines()->GetCellAtId(0, ids);
  vtkNew<vtkCellArray> open;
  open->InsertNextCell(ids->GetNumberOfIds() - 1, ids->GetPointer(0));
  data->SetLines(open);
  return data;
}

/// The L's stage-1 output with its loop pointing at a point past the last one.
vtkSmartPointer<vtkPolyData> LoopPastThePoints()
{
  auto data = StageOne({ LShape });
  vtkNew<vtkIdList> ids;
  data->GetLines()->GetCellAtId(0, ids);
  ids->SetId(1, data->GetNumberOfPoints() + 3);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(ids);
  data->SetLines(lines);
  return data;
}

/// The L's stage-1 output with a point array one value short.
vtkSmartPointer<vtkPolyData> ShortPointArray(const char* name)
{
  auto data = StageOne({ LShape });
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  array->SetNumberOfTuples(array->GetNumberOfTuples() - 1);
  return data;
}

vtkSmartPointer<vtkPolyData> SphereSurface()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  return sphere->GetOutput();
}

struct Case
{
  std::string name;
  vtkSmartPointer<vtkPolyData> input;
  std::vector<std::string> expected; ///< all must appear in the one error message
  int diagramType = vtkNotchDiagramBuilder::NOTCH;
};

/// Runs the builder on `input` with every error and warning recorded.
struct ObservedBuilder
{
  ObservedBuilder()
  {
    this->Builder->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Builder->AddObserver(vtkCommand::WarningEvent, this->Errors);
    this->Builder->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
  vtkPolyData* Run(vtkPolyData* input)
  {
    this->Errors->Errors.clear();
    this->Errors->Warnings.clear();
    this->Builder->SetInputData(input);
    this->Builder->Update();
    return this->Builder->GetOutput();
  }
  vtkNew<vtkNotchDiagramBuilder> Builder;
  vtkNew<agstest::ErrorCounter> Errors;
};

/// The message without VTK's "ERROR: In file, line" preamble, which would fail the test in
/// ctest's log.
std::string Reported(const std::string& message)
{
  const std::size_t text = message.find("): ");
  std::string reported = text == std::string::npos ? message : message.substr(text + 3);
  reported.erase(reported.find_last_not_of(" \n") + 1);
  return reported;
}

bool GoodRunGivesADiagram(ObservedBuilder& builder, const std::string& when)
{
  vtkPolyData* output = builder.Run(StageOne({ LShape }));
  vtkDataArray* lines = output->GetFieldData()->GetArray("SplitLineCount");
  if (!builder.Errors->Errors.empty() || !lines || lines->GetTuple1(0) != 1.0)
  {
    std::cerr << when << ": the L shape does not give its one split line without error\n";
    return false;
  }
  return true;
}

bool Run(const Case& c)
{
  ObservedBuilder builder;
  bool ok = GoodRunGivesADiagram(builder, c.name + ", before");
  builder.Builder->SetDiagramType(c.diagramType);
  vtkPolyData* output = builder.Run(c.input);
  builder.Builder->SetDiagramType(vtkNotchDiagramBuilder::NOTCH);
  const std::vector<std::string> errors = builder.Errors->Errors;
  if (errors.size() != 1)
  {
    std::cerr << c.name << ": expected exactly one error, got " << errors.size() << "\n";
    ok = false;
  }
  if (!builder.Errors->Warnings.empty())
  {
    std::cerr << c.name << ": expected no warning, got " << builder.Errors->Warnings.size() << "\n";
    ok = false;
  }
  for (const std::string& word : c.expected)
  {
    if (errors.empty() || errors.front().find(word) == std::string::npos)
    {
      std::cerr << c.name << ": the error does not say \"" << word
                << "\": " << (errors.empty() ? "(none)" : Reported(errors.front())) << "\n";
      ok = false;
    }
  }
  if (output->GetNumberOfPoints() != 0 || output->GetNumberOfCells() != 0)
  {
    std::cerr << c.name << ": the output is not empty\n";
    ok = false;
  }
  ok = GoodRunGivesADiagram(builder, c.name + ", after") && ok;
  std::cout << (ok ? "ok   " : "FAIL ") << c.name << ": "
            << (errors.empty() ? "(no error)" : Reported(errors.front())) << "\n";
  return ok;
}

/// Sets a parameter out of range and checks the value the set macro clamped it to.
bool Clamped(const std::string& name,
  const std::function<double(vtkNotchDiagramBuilder*, double)>& set,
  double value,
  double expected)
{
  vtkNew<vtkNotchDiagramBuilder> builder;
  const double got = set(builder, value);
  if (got != expected)
  {
    std::cerr << name << " set to " << value << " gives " << got << ", not " << expected << "\n";
    return false;
  }
  return true;
}

bool ParametersAreClampedToTheirRanges()
{
  const auto splitAngleTolerance = [](vtkNotchDiagramBuilder* b, double v)
  {
    b->SetSplitAngleTolerance(v);
    return b->GetSplitAngleTolerance();
  };
  const auto angleWeight = [](vtkNotchDiagramBuilder* b, double v)
  {
    b->SetAngleWeight(v);
    return b->GetAngleWeight();
  };
  const auto lengthWeight = [](vtkNotchDiagramBuilder* b, double v)
  {
    b->SetLengthWeight(v);
    return b->GetLengthWeight();
  };
  const auto minEdgeEndDistance = [](vtkNotchDiagramBuilder* b, double v)
  {
    b->SetMinEdgeEndDistance(v);
    return b->GetMinEdgeEndDistance();
  };
  const auto diagramType = [](vtkNotchDiagramBuilder* b, double v)
  {
    b->SetDiagramType(static_cast<int>(v));
    return static_cast<double>(b->GetDiagramType());
  };
  const auto numberOfThreads = [](vtkNotchDiagramBuilder* b, double v)
  {
    b->SetNumberOfThreads(static_cast<int>(v));
    return static_cast<double>(b->GetNumberOfThreads());
  };
  bool ok = Clamped("SplitAngleTolerance", splitAngleTolerance, -1.0, 0.0);
  ok = Clamped("SplitAngleTolerance", splitAngleTolerance, 120.0, 89.0) && ok;
  ok = Clamped("SplitAngleTolerance", splitAngleTolerance, 15.0, 15.0) && ok;
  ok = Clamped("AngleWeight", angleWeight, -1.0, 0.0) && ok;
  ok = Clamped("AngleWeight", angleWeight, 50.0, 10.0) && ok;
  ok = Clamped("AngleWeight", angleWeight, 0.5, 0.5) && ok;
  ok = Clamped("LengthWeight", lengthWeight, -1.0, 0.0) && ok;
  ok = Clamped("LengthWeight", lengthWeight, 500.0, 100.0) && ok;
  ok = Clamped("LengthWeight", lengthWeight, 3.0, 3.0) && ok;
  ok = Clamped("MinEdgeEndDistance", minEdgeEndDistance, -5.0, -1.0) && ok;
  ok = Clamped("MinEdgeEndDistance", minEdgeEndDistance, 2.5, 2.5) && ok;
  ok = Clamped("DiagramType", diagramType, -3, vtkNotchDiagramBuilder::NOTCH) && ok;
  ok = Clamped("DiagramType", diagramType, 7, vtkNotchDiagramBuilder::MINIMUM_RECTANGLES) && ok;
  ok = Clamped("NumberOfThreads", numberOfThreads, -2, 0) && ok;
  ok = Clamped("NumberOfThreads", numberOfThreads, 1000, 256) && ok;
  ok = Clamped("NumberOfThreads", numberOfThreads, 3, 3) && ok;
  std::cout << (ok ? "ok   " : "FAIL ") << "ranged parameters are clamped by their set macros\n";
  return ok;
}

bool PrintSelfPrintsEveryParameter()
{
  vtkNew<vtkNotchDiagramBuilder> builder;
  builder->SetSplitAngleTolerance(12.5);
  builder->SetAngleWeight(0.375);
  builder->SetLengthWeight(3.5);
  builder->SetMinEdgeEndDistance(1.25);
  builder->SetDiagramType(vtkNotchDiagramBuilder::DENT);
  builder->ShowCandidatesOn();
  builder->ShowJoinedLoopOn();
  builder->SetNumberOfThreads(3);
  builder->AddFrozenEdge(2, 3);
  std::ostringstream printed;
  builder->Print(printed);
  bool ok = true;
  for (const char* parameter : { "SplitAngleTolerance: 12.5",
         "AngleWeight: 0.375",
         "LengthWeight: 3.5",
         "MinEdgeEndDistance: 1.25",
         "DiagramType: Dent",
         "ShowCandidates: On",
         "ShowJoinedLoop: On",
         "NumberOfThreads: 3",
         "FrozenEdges: (2, 3)" })
  {
    if (printed.str().find(parameter) == std::string::npos)
    {
      std::cerr << "PrintSelf does not print \"" << parameter << "\"\n";
      ok = false;
    }
  }
  std::cout << (ok ? "ok   " : "FAIL ") << "PrintSelf prints every parameter\n";
  return ok;
}
} // namespace

int main()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string stageOne = "Concavity Marker";
  const std::vector<Case> cases{
    { "stage-1 output without VertexKind",
      WithoutPointArray("VertexKind"),
      { "VertexKind", stageOne } },
    { "stage-1 output without LoopId", WithoutPointArray("LoopId"), { "LoopId", stageOne } },
    { "stage-1 output without InteriorAngle",
      WithoutPointArray("InteriorAngle"),
      { "InteriorAngle", stageOne } },
    { "stage-1 output without FaceId", WithoutPointArray("FaceId"), { "FaceId", stageOne } },
    { "stage-1 output without ElementSize",
      WithoutFieldArray("ElementSize"),
      { "ElementSize", stageOne } },
    { "stage-1 output with ElementSize 0", WithFieldValue("ElementSize", 0.0), { "ElementSize" } },
    { "stage-1 output with ElementSize NaN",
      WithFieldValue("ElementSize", nan),
      { "ElementSize" } },
    { "stage-1 output with a VertexKind of 9", WithVertexKindOf(9), { "VertexKind", "9" } },
    { "stage-1 hole reversed", HoleReversed(), { "hole", "counter-clockwise", "loop 1" } },
    { "stage-1 loop not closed", LoopOpened(), { "not a closed loop" } },
    { "stage-1 loop past the points", LoopPastThePoints(), { "input cell", "refers to point" } },
    { "stage-1 output with a short InteriorAngle", ShortPointArray("InteriorAngle"),
      { "InteriorAngle", "values for" } },
    { "closed square polyline without arrays", Polylines({ Square }), { stageOne } },
    { "empty polydata", vtkSmartPointer<vtkPolyData>::New(), { "empty", stageOne } },
    { "vtkSphereSource output", SphereSurface(), { stageOne } },
    { "minimum rectangles of a face with a slanted edge",
      StageOne({ { { 0, 0 }, { 60, 0 }, { 60, 20 }, { 20, 20 }, { 10, 50 }, { 0, 50 } } }),
      { "MinimumRectangles", "rectilinear", "loop 0", "(20, 20, 0)" },
      vtkNotchDiagramBuilder::MINIMUM_RECTANGLES },
  };

  bool ok = ParametersAreClampedToTheirRanges();
  ok = PrintSelfPrintsEveryParameter() && ok;
  for (const Case& c : cases)
  {
    ok = Run(c) && ok;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
