// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsVtkHelpers.h
 * @brief Small vtkPolyData helpers shared by the filters' adapters (not wrapped).
 */
#ifndef AgsVtkHelpers_h
#define AgsVtkHelpers_h

#include "Core/Faces.h"
#include "Core/Geometry.h"
#include "Core/InputError.h"
#include "Core/Progress.h"
#include "Core/Threads.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <map>
#include <mutex>
#include <new>
#include <sstream>
#include <string>
#include <vector>

namespace agsvtk
{

/// A number as a message shows it: shortest form, unlike std::to_string's six decimals.
inline std::string Number(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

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

/// Progress steps smaller than this send no event: on a model of many small faces the
/// cores report thousands of times, and each ProgressEvent costs its observers (ParaView's
/// progress bar) far more than the work between.
constexpr double SmallestProgressStep = 1e-3;

/// Whether the filter is asked for this rank's piece of as many pieces as there are ranks,
/// as ParaView asks every rank of pvbatch or pvserver at once: only then may it run a
/// collective step (a filter run on one rank alone, for a serial result, is asked for one
/// piece).
inline bool IsRankPieceOfParallelRun(vtkInformationVector* outputVector, vtkMultiProcessController* controller)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  return controller && controller->GetNumberOfProcesses() > 1 && info &&
    info->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()) && info->Has(Pipeline::UPDATE_PIECE_NUMBER()) &&
    info->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()) == controller->GetNumberOfProcesses() &&
    info->Get(Pipeline::UPDATE_PIECE_NUMBER()) == controller->GetLocalProcessId();
}

/// The core's progress callback for item `item` of `count` (a face, a step): moves the
/// algorithm's progress from item / count to (item + 1) / count, and asks the core to stop
/// once the algorithm is to abort (CheckAbort, at every call: its own flag, or its
/// container's).
inline ags::ProgressCallback ItemProgress(vtkAlgorithm* algorithm, std::size_t item, std::size_t count)
{
  return [algorithm, item, count](double fraction) {
    const double progress = (static_cast<double>(item) + fraction) / static_cast<double>(count);
    // GetProgress is shifted and scaled for a container (Submap Mesh runs the stages so).
    const double scale = algorithm->GetProgressScale();
    if (std::fabs(algorithm->GetProgressShift() + scale * progress - algorithm->GetProgress()) >=
      SmallestProgressStep * scale)
    {
      algorithm->UpdateProgress(progress);
    }
    return !algorithm->CheckAbort();
  };
}

/// How often the calling thread, out of items while others finish theirs, reports progress.
constexpr std::chrono::milliseconds ReportWhileWaiting{ 50 };

/// Calls work(thread, item, progress) for the `count` items (the faces of the input) on
/// `threads` threads, whichever is free taking the next (ags::ForEachItem, whose error
/// rule holds), then finish(thread) on each. VTK's progress events and abort flag are not
/// thread-safe: only the calling thread reports, as the share of items done, and once the
/// algorithm is to abort every thread's `progress` says stop. Once the calling thread has
/// no item left it goes on reporting every ReportWhileWaiting until the others finish
/// theirs: ParaView's Cancel is seen during a progress event, so a long face on another
/// thread would otherwise run to its end unstoppable (and the GUI wait without events).
/// With one thread this is the plain loop with ItemProgress(algorithm, item, count).
template <typename Work, typename Finish>
void ForEachItemReporting(vtkAlgorithm* algorithm, std::size_t count, std::size_t threads,
  const Work& work, const Finish& finish)
{
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> stop{ false };
  std::mutex mutex;
  std::condition_variable itemDone;
  ags::ForEachItem(count, threads, [&](std::size_t thread, std::size_t item) {
    // Counted however the item ends (an abort throws), for the calling thread's wait.
    struct Counted
    {
      std::atomic<std::size_t>& done;
      std::mutex& mutex;
      std::condition_variable& itemDone;
      ~Counted()
      {
        {
          const std::lock_guard<std::mutex> lock(this->mutex);
          ++this->done;
        }
        this->itemDone.notify_one();
      }
    } counted{ done, mutex, itemDone };
    const ags::ProgressCallback reported = ItemProgress(algorithm, done.load(), count);
    const ags::ProgressCallback progress = [&, thread](double fraction) {
      if (thread == 0 && !reported(fraction))
      {
        stop = true;
      }
      return !stop.load();
    };
    work(thread, item, progress);
  }, [&](std::size_t thread) {
    if (thread == 0)
    {
      std::unique_lock<std::mutex> lock(mutex);
      while (!itemDone.wait_for(lock, ReportWhileWaiting, [&] { return done.load() == count || stop.load(); }))
      {
        // An event each time, though the share done may not have moved (ItemProgress would
        // send none): the GUI sees Cancel in its event loop. Unlocked, for that loop.
        lock.unlock();
        algorithm->UpdateProgress(static_cast<double>(done.load()) / static_cast<double>(count));
        if (algorithm->CheckAbort())
        {
          stop = true;
        }
        lock.lock();
      }
    }
    finish(thread);
  });
}

/// Which of a data set's attributes an array belongs to.
enum class Association
{
  Points,
  Cells
};

/// The numeric array `name` of the data set's point or cell data, checked to hold one value
/// per point or cell; null when there is none. Throws InputError naming it when it is not
/// numeric or has another number of values: the stages read such arrays by point or cell id.
inline vtkDataArray* SizedArray(vtkDataSet* data, Association where, const char* name)
{
  const bool points = where == Association::Points;
  vtkDataSetAttributes* attributes =
    points ? static_cast<vtkDataSetAttributes*>(data->GetPointData()) : data->GetCellData();
  vtkAbstractArray* array = attributes->GetAbstractArray(name);
  if (!array)
  {
    return nullptr;
  }
  const std::string what = std::string("the ") + name + (points ? " point array" : " cell array");
  vtkDataArray* numbers = vtkDataArray::SafeDownCast(array);
  if (!numbers)
  {
    throw ags::InputError(what + " is a " + array->GetClassName() + ", not numbers");
  }
  const vtkIdType count = points ? data->GetNumberOfPoints() : data->GetNumberOfCells();
  if (numbers->GetNumberOfTuples() != count)
  {
    throw ags::InputError(what + " has " + std::to_string(numbers->GetNumberOfTuples()) +
      " values for " + std::to_string(count) + (points ? " points" : " cells"));
  }
  return numbers;
}

/// As SizedArray, for an array the stage before (`producer`, its ParaView label) writes:
/// throws InputError when there is none.
inline vtkDataArray* RequiredSizedArray(
  vtkDataSet* data, Association where, const char* name, const char* producer)
{
  if (vtkDataArray* array = SizedArray(data, where, name))
  {
    return array;
  }
  throw ags::InputError(std::string("the input has no ") + name +
    (where == Association::Points ? " point array" : " cell array") + ": give the output of the " +
    producer);
}

/// Value `id` of an array of ids or kinds (FaceId, LoopId, EdgeKind, ...) of `what`
/// ("point" or "input cell"), checked to be a whole number: a cast of NaN or of 1e300 to an
/// integer is undefined. Read by GetComponent, which threads may call at once (GetTuple1
/// writes to a buffer of the array's own).
inline long long WholeValue(vtkDataArray* array, vtkIdType id, const char* what)
{
  const double value = array->GetComponent(id, 0);
  if (!(value == std::floor(value) && std::fabs(value) <= 1e15))
  {
    throw ags::InputError(std::string(what) + " " + std::to_string(id) + " has " +
      array->GetName() + " " + Number(value) + ", not a whole number");
  }
  return static_cast<long long>(value);
}

/// `count` points of double coordinates (as stages 1 to 3 output them), sized once;
/// `coordinates` gets their 3 count values, to be filled in place.
inline vtkSmartPointer<vtkPoints> DoublePoints(vtkIdType count, double*& coordinates)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  coordinates = vtkDoubleArray::FastDownCast(points->GetData())->GetPointer(0);
  return points;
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

/// The one value of the field array `name`, which the stage before (`producer`, its
/// ParaView label) writes: a parameter passed on through field data must not fall back to a
/// default unseen. Throws InputError naming the array when it is missing, not numeric, not
/// one value, or not finite.
inline double RequiredFieldValue(vtkFieldData* fieldData, const char* name, const char* producer)
{
  const std::string give = std::string(": give the output of the ") + producer;
  vtkAbstractArray* array = fieldData ? fieldData->GetAbstractArray(name) : nullptr;
  if (!array)
  {
    throw ags::InputError(std::string("the input has no ") + name + " field value" + give);
  }
  vtkDataArray* numbers = vtkDataArray::SafeDownCast(array);
  if (!numbers)
  {
    throw ags::InputError(std::string("the ") + name + " field array is a " +
      array->GetClassName() + ", not a number" + give);
  }
  if (numbers->GetNumberOfTuples() != 1 || numbers->GetNumberOfComponents() != 1)
  {
    throw ags::InputError(std::string("the ") + name + " field array has " +
      std::to_string(numbers->GetNumberOfValues()) + " values, not one" + give);
  }
  const double value = numbers->GetTuple1(0);
  if (!std::isfinite(value))
  {
    throw ags::InputError(std::string("the ") + name + " field value is " + Number(value) +
      ", not a finite number" + give);
  }
  return value;
}

/// Stage 1's record of its faces' frames, which the later stages read their points with
/// (ags::PlaneReader) instead of finding each face's frame again: the field arrays
/// `FaceFrameFaceId` (vtkIdType, one FaceId per face) and `FaceFrame` (double, 12
/// components per face: origin, u, v, normal).
class FaceFrames
{
public:
  static constexpr const char* IdsName = "FaceFrameFaceId";
  static constexpr const char* FramesName = "FaceFrame";
  /// Names the record in messages.
  static constexpr const char* RecordName = "the FaceFrame field data (the Concavity Marker's record)";

  /// Writes the frames of faces `faceIds` (in that order) into `fields`.
  static void Write(vtkFieldData* fields, const std::vector<vtkIdType>& faceIds,
    const std::vector<ags::PlaneFrame>& frames)
  {
    std::vector<double> values;
    values.reserve(12 * frames.size());
    for (const ags::PlaneFrame& frame : frames)
    {
      for (const ags::Vec3& v : { frame.origin, frame.u, frame.v, frame.normal })
      {
        values.insert(values.end(), { v.x, v.y, v.z });
      }
    }
    fields->AddArray(ArrayOf<vtkIdTypeArray>(IdsName, faceIds));
    fields->AddArray(ArrayOf<vtkDoubleArray>(FramesName, values, 12));
  }

  /// The record in `fields`, empty when it has none (a stage-1 output made by hand: each
  /// stage then finds the frames itself). Throws InputError naming the arrays when one is
  /// there without the other, they do not agree, a face id repeats, or a frame is not a
  /// right-handed orthonormal one.
  explicit FaceFrames(vtkFieldData* fields)
  {
    vtkAbstractArray* ids = fields ? fields->GetAbstractArray(IdsName) : nullptr;
    vtkAbstractArray* frames = fields ? fields->GetAbstractArray(FramesName) : nullptr;
    if (!ids && !frames)
    {
      return;
    }
    auto refuse = [](const std::string& what) {
      throw ags::InputError(std::string("the field arrays ") + IdsName + " and " + FramesName +
        " (the Concavity Marker's record of the face frames) " + what);
    };
    auto idNumbers = vtkDataArray::SafeDownCast(ids);
    auto frameNumbers = vtkDataArray::SafeDownCast(frames);
    if (!idNumbers || !frameNumbers)
    {
      refuse("must both be there, as numbers");
    }
    if (idNumbers->GetNumberOfComponents() != 1 || frameNumbers->GetNumberOfComponents() != 12 ||
      idNumbers->GetNumberOfTuples() != frameNumbers->GetNumberOfTuples())
    {
      refuse("must hold one id and 12 frame components per face, got " +
        std::to_string(idNumbers->GetNumberOfValues()) + " ids and " +
        std::to_string(frameNumbers->GetNumberOfValues()) + " frame values");
    }
    this->Recorded = true;
    for (vtkIdType f = 0; f < idNumbers->GetNumberOfTuples(); ++f)
    {
      const double id = idNumbers->GetComponent(f, 0);
      double c[12];
      frameNumbers->GetTuple(f, c);
      const ags::PlaneFrame frame{ { c[0], c[1], c[2] }, { c[3], c[4], c[5] }, { c[6], c[7], c[8] },
        { c[9], c[10], c[11] } };
      const double tolerance = 1e-9;
      auto unit = [&](const ags::Vec3& a) { return std::fabs(ags::Length(a) - 1.0) <= tolerance; };
      const bool finite = std::all_of(c, c + 12, [](double x) { return std::isfinite(x); });
      if (!finite || !unit(frame.u) || !unit(frame.v) || !unit(frame.normal) ||
        !(ags::Length(ags::Cross(frame.u, frame.v) - frame.normal) <= tolerance))
      {
        refuse("give for face " + Number(id) + " a frame that is not a right-handed orthonormal one");
      }
      if (!(id == std::floor(id) && std::fabs(id) <= 1e15))
      {
        refuse("give face id " + Number(id) + ", not a whole number");
      }
      if (!this->Frames.emplace(static_cast<long long>(id), frame).second)
      {
        refuse("give face " + Number(id) + " twice");
      }
    }
  }

  /// The frame recorded for face `faceId`, or null when there is no record. Throws
  /// InputError when the record has none for that face.
  const ags::PlaneFrame* Find(long long faceId) const
  {
    if (!this->Recorded)
    {
      return nullptr;
    }
    const auto found = this->Frames.find(faceId);
    if (found == this->Frames.end())
    {
      throw ags::InputError(std::string(RecordName) + " has no frame for face " +
        std::to_string(faceId) + ": give the faces the Concavity Marker wrote, with their FaceId");
    }
    return &found->second;
  }

private:
  std::map<long long, ags::PlaneFrame> Frames;
  bool Recorded = false;
};

/// Runs a filter's work, turning every exception it lets out into one error message of
/// `self` and an empty output: no stale arrays the next stage would misread, which then
/// reports only that its input is empty. An abort (ags::Aborted) empties the output without a
/// message. Returns 1, as RequestData does on errors (docs/DATA_CONTRACT.md, "Errors"):
/// 0 would make the executive add a second error, a dump of the request.
template <typename Work>
int RunReportingErrors(vtkAlgorithm* self, vtkDataObject* output, Work&& work)
{
  std::string message;
  try
  {
    work();
    return 1;
  }
  catch (const ags::InputError& error)
  {
    message = std::string(error.what()) + ".";
  }
  catch (const ags::Aborted&)
  {
  }
  catch (const std::bad_alloc&)
  {
    message = "out of memory: this input needs more memory than is available (a larger "
              "ElementSize needs less).";
  }
  catch (const std::exception& error)
  {
    message = std::string("internal error (") + error.what() + "): please report this input.";
  }
  catch (...)
  {
    message = "internal error of an unknown kind: please report this input.";
  }
  output->Initialize();
  if (!message.empty())
  {
    vtkErrorWithObjectMacro(self, << message);
  }
  return 1;
}

/// What a stage needs of its input to have anything to work on.
enum class Needs
{
  Points, ///< the output of an earlier stage
  Cells,  ///< faces, for stage 1
};

/// A stage's RequestData: an input without what it `needs` is the error "The input is
/// empty: give <give>." with an empty output (quietly on a rank of a parallel run that got
/// an empty piece); otherwise work(input, output) under RunReportingErrors.
template <typename Work>
int RunStage(vtkAlgorithm* self, vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  Needs needs, const char* give, Work&& work)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !input->GetPoints() ||
    (needs == Needs::Cells ? input->GetNumberOfCells() : input->GetNumberOfPoints()) == 0)
  {
    if (!IsPieceOfParallelRun(outputVector))
    {
      vtkErrorWithObjectMacro(self, "The input is empty: give " << give << ".");
    }
    return 1;
  }
  return RunReportingErrors(self, output, [&] { work(input, output); });
}

/// The prefixes of the field arrays in which stage 1 records the input boundary for the
/// later stages: its loops (InputLoopPoints, InputLoopOffsets, InputLoopLength), the values
/// per input segment (InputSegmentTargetSize, InputSegmentEdgeId, InputSegmentFrozenCount,
/// and the input's own cell arrays) and per input point (the input's own point arrays).
constexpr const char* InputBoundaryPrefixes[] = { "InputLoop", "InputSegment", "InputPoint" };

/// Passes stage 1's input-boundary field data from `input` to `output` unchanged (the
/// arrays are shared, not copied). VTK's executive already passes an input's field data on
/// before RequestData; stages 2 and 3 say so here, for the contract not to hang on that
/// default and on their writing no array of these names.
inline void PassInputBoundary(vtkFieldData* input, vtkFieldData* output)
{
  for (int a = 0; input && a < input->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = input->GetAbstractArray(a);
    const std::string name = array && array->GetName() ? array->GetName() : "";
    for (const char* prefix : InputBoundaryPrefixes)
    {
      if (name.compare(0, std::char_traits<char>::length(prefix), prefix) == 0)
      {
        output->AddArray(array);
      }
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
