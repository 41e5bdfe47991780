// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsVtkHelpers.h
 * @brief Small vtkPolyData helpers shared by the filters' adapters (not wrapped).
 */
#ifndef AgsVtkHelpers_h
#define AgsVtkHelpers_h

#include "Core/Geometry.h"
#include "Core/InputError.h"
#include "Core/Progress.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace agsvtk
{

/// Reads points by id: straight from the coordinate array when it holds doubles or floats
/// (as VTK's readers and filters give), through vtkPoints::GetPoint otherwise. Large faces
/// are read point by point, and the virtual call cost more than the reading.
class PointReader
{
public:
  explicit PointReader(vtkPoints* points)
    : Points(points)
  {
    vtkDataArray* data = points->GetData();
    if (auto* doubles = vtkDoubleArray::FastDownCast(data))
    {
      this->Doubles = doubles->GetPointer(0);
    }
    else if (auto* floats = vtkFloatArray::FastDownCast(data))
    {
      this->Floats = floats->GetPointer(0);
    }
  }
  ags::Vec3 operator()(vtkIdType id) const
  {
    if (this->Doubles)
    {
      const double* p = this->Doubles + 3 * id;
      return { p[0], p[1], p[2] };
    }
    if (this->Floats)
    {
      const float* p = this->Floats + 3 * id;
      return { p[0], p[1], p[2] };
    }
    double p[3];
    this->Points->GetPoint(id, p);
    return { p[0], p[1], p[2] };
  }

private:
  vtkPoints* Points;
  const double* Doubles = nullptr;
  const float* Floats = nullptr;
};

/// Throws InputError unless every point id of input cell `cellId` names one of the input's
/// `pointCount` points: cell arrays are not checked by VTK, and a bad id would be read.
inline void CheckPointIds(vtkIdType cellId, vtkIdType size, const vtkIdType* ids, vtkIdType pointCount)
{
  for (vtkIdType k = 0; k < size; ++k)
  {
    if (ids[k] < 0 || ids[k] >= pointCount)
    {
      throw ags::InputError("input cell " + std::to_string(cellId) + " refers to point " +
        std::to_string(ids[k]) + ", but the input has " + std::to_string(pointCount) + " points");
    }
  }
}

/// Whether the filter runs on one piece of a parallel run: more than one MPI process, or a
/// request for one of several pieces. An empty input is then a rank with nothing to do (a
/// reader gives the whole face to one rank), not a mistake to report.
inline bool IsPieceOfParallelRun(vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    return true;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  return info && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) &&
    info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
}

/// The core's progress callback for item `item` of `count` (a face, a step): moves the
/// algorithm's progress from item / count to (item + 1) / count, and asks the core to stop
/// once the algorithm is to abort (CheckAbort: its own flag, or its container's).
inline ags::ProgressCallback ItemProgress(vtkAlgorithm* algorithm, std::size_t item, std::size_t count)
{
  return [algorithm, item, count](double fraction) {
    algorithm->UpdateProgress((static_cast<double>(item) + fraction) / static_cast<double>(count));
    return !algorithm->CheckAbort();
  };
}

/// A named array of `size` values, to be filled with SetValue.
template <typename ArrayType>
vtkNew<ArrayType> NamedArray(const char* name, vtkIdType size)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfValues(size);
  return array;
}

/// A named array holding a copy of `values`, `components` per tuple (name may be null).
template <typename ArrayType, typename Value>
vtkSmartPointer<ArrayType> ArrayOf(const char* name, const std::vector<Value>& values, int components = 1)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / static_cast<std::size_t>(components)));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

/// A one-value field data array.
inline void AddFieldValue(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

/// The first value of a field data array, or `fallback` when there is none.
inline double FieldValue(vtkFieldData* fieldData, const char* name, double fallback)
{
  vtkDataArray* array = fieldData ? fieldData->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : fallback;
}

/// The field data in which stage 1 records the input boundary for stage 4 (points, loop
/// offsets and lengths, per-segment controls; docs/DATA_CONTRACT.md).
constexpr const char* InputBoundaryArrayNames[] = { "InputLoopPoints", "InputLoopOffsets",
  "InputLoopLength", "InputSegmentTargetSize", "InputSegmentEdgeId", "InputSegmentFrozenCount" };

/// Passes stage 1's input-boundary field data from `input` to `output` unchanged (the
/// arrays are shared, not copied). VTK's executive already passes an input's field data on
/// before RequestData; stages 2 and 3 say so here, for the contract not to hang on that
/// default and on their writing no array of these names.
inline void PassInputBoundary(vtkFieldData* input, vtkFieldData* output)
{
  for (const char* name : InputBoundaryArrayNames)
  {
    if (vtkAbstractArray* array = input ? input->GetAbstractArray(name) : nullptr)
    {
      output->AddArray(array);
    }
  }
}

/// The arclength at each point of a closed polyline from its first point, and its length
/// back at the first (points.size() + 1 values): what BoundaryParameter measures. Stages 1
/// and 2 both compute it here, so that their values agree to the last bit.
inline std::vector<double> ClosedArclengths(const std::vector<ags::Vec3>& points)
{
  std::vector<double> arclength(points.size() + 1, 0.0);
  for (std::size_t k = 1; k <= points.size(); ++k)
  {
    arclength[k] = arclength[k - 1] + ags::Length(points[k % points.size()] - points[k - 1]);
  }
  return arclength;
}

} // namespace agsvtk

#endif
