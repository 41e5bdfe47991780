// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsTestUtilities.h
 * @brief Helpers shared by the C++ VTK tests: reading faces, counting errors, comparing
 * outputs with baseline .vtp files.
 */
#ifndef AgsTestUtilities_h
#define AgsTestUtilities_h

#include "vtkCellArray.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkSubmapTFIMesher.h"
#include "vtkVirtualFacePartitioner.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace agstest
{

inline vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  return data;
}

/// The four stages with their defaults on a face at an element size, not yet updated: the
/// mesher, whose inputs keep the earlier stages alive.
inline vtkSmartPointer<vtkSubmapTFIMesher> MeshPipeline(vtkPolyData* face, double elementSize)
{
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(face);
  marker->SetElementSize(elementSize);
  vtkNew<vtkNotchDiagramBuilder> diagram;
  diagram->SetInputConnection(marker->GetOutputPort());
  vtkNew<vtkVirtualFacePartitioner> partition;
  partition->SetInputConnection(diagram->GetOutputPort());
  auto mesher = vtkSmartPointer<vtkSubmapTFIMesher>::New();
  mesher->SetInputConnection(partition->GetOutputPort());
  return mesher;
}

/// The stage of type Stage (vtkConcavityMarker, vtkNotchDiagramBuilder, ...) in a pipeline
/// that MeshPipeline made.
template <typename Stage>
Stage* StageOf(vtkSubmapTFIMesher* mesher)
{
  vtkAlgorithm* stage = mesher;
  while (!Stage::SafeDownCast(stage))
  {
    stage = stage->GetInputAlgorithm();
  }
  return Stage::SafeDownCast(stage);
}

/// Records every error and warning an algorithm emits, so that expected errors do not
/// reach the test log (where "ERROR:" fails the test) and can be counted.
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string message = callData ? static_cast<const char*>(callData) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(message);
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// Compares two data arrays value by value; tolerance is absolute.
inline bool SameArray(vtkDataArray* a, vtkDataArray* b, double tolerance, std::string& why)
{
  if (!a || !b)
  {
    why = std::string("array ") + (a ? a->GetName() : b->GetName()) + " is missing on one side";
    return false;
  }
  if (a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    why = std::string("array ") + a->GetName() + " has a different size";
    return false;
  }
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      const double x = a->GetComponent(t, c);
      const double y = b->GetComponent(t, c);
      if (!(std::fabs(x - y) <= tolerance))
      {
        std::ostringstream s;
        s << "array " << a->GetName() << " differs at tuple " << t << ": " << x << " vs " << y;
        why = s.str();
        return false;
      }
    }
  }
  return true;
}

/// Every array of the baseline must be in the output with the same values; arrays the
/// baseline does not have are ignored, so that adding an array needs no new baselines.
inline bool SameArrays(
  vtkFieldData* output, vtkFieldData* baseline, double tolerance, std::string& why)
{
  for (int i = 0; i < baseline->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* expected = baseline->GetArray(i);
    if (!expected)
    {
      continue;
    }
    vtkDataArray* actual = output->GetArray(expected->GetName());
    if (!actual)
    {
      why = std::string("the output has no array ") + expected->GetName();
      return false;
    }
    if (!SameArray(actual, expected, tolerance, why))
    {
      return false;
    }
  }
  return true;
}

inline bool SameCells(vtkCellArray* a, vtkCellArray* b, const char* kind, std::string& why)
{
  if (a->GetNumberOfCells() != b->GetNumberOfCells() ||
    a->GetNumberOfConnectivityIds() != b->GetNumberOfConnectivityIds())
  {
    why = std::string("different numbers of ") + kind;
    return false;
  }
  vtkNew<vtkIdList> ca;
  vtkNew<vtkIdList> cb;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellAtId(c, ca);
    b->GetCellAtId(c, cb);
    if (ca->GetNumberOfIds() != cb->GetNumberOfIds() ||
      !std::equal(ca->begin(), ca->end(), cb->begin()))
    {
      why = std::string(kind) + " cell " + std::to_string(c) + " differs";
      return false;
    }
  }
  return true;
}

/// Points (relative to the baseline's size), cells, and the baseline's point, cell and
/// field arrays.
inline bool SamePolyData(vtkPolyData* output, vtkPolyData* baseline, double relativeTolerance,
  std::string& why)
{
  if (output->GetNumberOfPoints() != baseline->GetNumberOfPoints())
  {
    why = "point counts differ: " + std::to_string(output->GetNumberOfPoints()) + " vs " +
      std::to_string(baseline->GetNumberOfPoints());
    return false;
  }
  const double tolerance = relativeTolerance * std::max(baseline->GetLength(), 1e-300);
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double p[3];
    double q[3];
    output->GetPoint(i, p);
    baseline->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      if (!(std::fabs(p[k] - q[k]) <= tolerance))
      {
        why = "point " + std::to_string(i) + " moved";
        return false;
      }
    }
  }
  return SameCells(output->GetVerts(), baseline->GetVerts(), "vertex", why) &&
    SameCells(output->GetLines(), baseline->GetLines(), "line", why) &&
    SameCells(output->GetPolys(), baseline->GetPolys(), "polygon", why) &&
    SameArrays(output->GetPointData(), baseline->GetPointData(), 1e-6, why) &&
    SameArrays(output->GetCellData(), baseline->GetCellData(), 1e-6, why) &&
    SameArrays(output->GetFieldData(), baseline->GetFieldData(), 1e-9, why);
}

} // namespace agstest

#endif
