// SPDX-License-Identifier: GPL-3.0-or-later
#include "AgsUserArrays.h"

#include "AgsVtkHelpers.h"
#include "Core/InputBoundary.h"
#include "Core/InputError.h"

#include "vtkAlgorithm.h"
#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace agsvtk
{

namespace
{

constexpr const char* InputPointPrefix = "InputPoint";
constexpr const char* InputSegmentPrefix = "InputSegment";

/// Every array name the stages write (points and cells) or read from stage 1's input,
/// and EdgeId, whose record would be the pipeline's InputSegmentEdgeId.
const std::set<std::string>& PipelineArrayNames()
{
  static const std::set<std::string> names{ "VertexKind", "InteriorAngle", "LoopId", "FaceId",
    "BoundaryParameter", "OnBoundary", "EdgeKind", "SplitLineFactor", "VirtualFaceId", "VirtualFaceColor",
    "LogicalSides", "IsConvex", "Area", "Smoothed", "Frozen", "TargetSize", "FrozenCount", "EdgeId" };
  return names;
}

/// The cell arrays stage 1 reads as its own input: not carried, and not worth a warning.
bool ReadByStageOne(const std::string& name)
{
  return name == "FaceId" || name == "Frozen" || name == "TargetSize" || name == "FrozenCount";
}

/// An array like `like` (type, components), named `name`, of `count` values, all NoValue.
vtkSmartPointer<vtkDataArray> EmptyLike(vtkDataArray* like, const std::string& name, vtkIdType count)
{
  vtkSmartPointer<vtkDataArray> array = vtk::TakeSmartPointer(like->NewInstance());
  array->SetName(name.c_str());
  array->SetNumberOfComponents(like->GetNumberOfComponents());
  array->SetNumberOfTuples(count);
  array->Fill(UserArrays::NoValue(array));
  return array;
}

/// Where a point's value comes from in a point record: its tuple `from`, or with t > 0 the
/// mix (1 - t) from + t next.
struct PointSource
{
  vtkIdType id;
  vtkIdType from;
  vtkIdType next;
  double t;
};

/// Writes each point's value into `out`, as vtkDataArray::InterpolateTuple does (integer
/// types rounded) but typed: the stages place 10^5 points and more.
struct WritePointValues
{
  template <typename Array>
  void operator()(Array* record, Array* out, const std::vector<PointSource>& sources) const
  {
    using Value = vtk::GetAPIType<Array>;
    const auto in = vtk::DataArrayTupleRange(record);
    auto to = vtk::DataArrayTupleRange(out);
    const int components = record->GetNumberOfComponents();
    for (const PointSource& source : sources)
    {
      for (int c = 0; c < components; ++c)
      {
        if (source.t == 0.0)
        {
          to[source.id][c] = in[source.from][c]; // exact, whatever the next value
          continue;
        }
        Value value;
        vtkMath::RoundDoubleToIntegralIfNecessary(
          (1.0 - source.t) * static_cast<double>(in[source.from][c]) + source.t * static_cast<double>(in[source.next][c]),
          &value);
        to[source.id][c] = value;
      }
    }
  }
};

/// Output cells [first, first + count) take tuple `tuple` of a source array.
struct TupleRun
{
  vtkIdType first;
  vtkIdType count;
  vtkIdType tuple;
};

/// Copies the runs' tuples from `from` into `out`, typed: 10^6 quads take their face's.
struct CopyTuples
{
  template <typename From, typename To>
  void operator()(From* from, To* out, const std::vector<TupleRun>& runs) const
  {
    using Value = vtk::GetAPIType<To>;
    const auto in = vtk::DataArrayTupleRange(from);
    auto to = vtk::DataArrayTupleRange(out);
    const int components = out->GetNumberOfComponents();
    for (const TupleRun& run : runs)
    {
      for (vtkIdType cell = run.first; cell < run.first + run.count; ++cell)
      {
        for (int c = 0; c < components; ++c)
        {
          to[cell][c] = static_cast<Value>(in[run.tuple][c]);
        }
      }
    }
  }
};

/// CopyTuples on arrays of the same value type (the records and the stages' arrays, made
/// one from another), or through the generic interface.
void CopyRuns(vtkDataArray* from, vtkDataArray* out, const std::vector<TupleRun>& runs)
{
  const CopyTuples copy;
  if (!vtkArrayDispatch::Dispatch2SameValueType::Execute(from, out, copy, runs))
  {
    copy(from, out, runs);
  }
}

/// Records the input's point or cell arrays that are carried, as `prefix` + name: tuple i
/// of a record is the array's tuple sourceIds[i]. Adds the others to `skipped`, as
/// "the point arrays A, B (why); C (why)".
void RecordAttributes(vtkPolyData* input, Association where, const char* prefix,
  const std::vector<vtkIdType>& sourceIds, vtkFieldData* fields, std::ostringstream& skipped)
{
  const bool points = where == Association::Points;
  vtkDataSetAttributes* attributes =
    points ? static_cast<vtkDataSetAttributes*>(input->GetPointData()) : input->GetCellData();
  std::map<std::string, std::vector<std::string>> skippedFor; // names, by why
  // A run per loop point, made for the first array recorded: most inputs have none, and a
  // 10^6-vertex face's runs took a tenth of stage 1.
  std::vector<TupleRun> runs;
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = attributes->GetAbstractArray(a);
    const std::string name = array->GetName() ? array->GetName() : "";
    if (!points && ReadByStageOne(name))
    {
      continue;
    }
    const std::string reason = name.empty() ? "no name"
      : PipelineArrayNames().count(name) > 0 ? "named as the pipeline's own"
      : !vtkDataArray::SafeDownCast(array)   ? std::string(array->GetClassName()) + ", not numbers"
                                             : "";
    if (!reason.empty())
    {
      skippedFor[reason].push_back(name.empty() ? "#" + std::to_string(a) : name);
      continue;
    }
    if (runs.empty())
    {
      runs.reserve(sourceIds.size());
      for (std::size_t i = 0; i < sourceIds.size(); ++i)
      {
        runs.push_back({ static_cast<vtkIdType>(i), 1, sourceIds[i] });
      }
    }
    vtkDataArray* values = SizedArray(input, where, name.c_str());
    vtkSmartPointer<vtkDataArray> record =
      EmptyLike(values, prefix + name, static_cast<vtkIdType>(sourceIds.size()));
    CopyRuns(values, record, runs);
    fields->AddArray(record);
  }
  if (!skippedFor.empty())
  {
    const bool one = skippedFor.size() == 1 && skippedFor.begin()->second.size() == 1;
    skipped << (skipped.tellp() > 0 ? "; " : "") << "the " << (points ? "point" : "cell") << (one ? " array " : " arrays ");
    const char* separator = "";
    for (const auto& [reason, names] : skippedFor)
    {
      skipped << separator;
      for (std::size_t k = 0; k < names.size(); ++k)
      {
        skipped << (k > 0 ? ", " : "") << names[k];
      }
      skipped << " (" << reason << ")";
      separator = ", ";
    }
  }
}

/// The name of the input array that field array `fieldName` records under `prefix`, or
/// null when it is no such record (another name, or the pipeline's own InputSegment arrays).
const char* RecordedName(const char* fieldName, const char* prefix)
{
  static const std::set<std::string> pipelineSegmentArrays{ "TargetSize", "EdgeId", "FrozenCount" };
  const std::size_t length = std::strlen(prefix);
  if (!fieldName || std::strncmp(fieldName, prefix, length) != 0 ||
    (std::strcmp(prefix, InputSegmentPrefix) == 0 && pipelineSegmentArrays.count(fieldName + length) > 0))
  {
    return nullptr;
  }
  return fieldName + length;
}

/// The names of the field arrays that record the input's own arrays.
std::vector<std::string> RecordNames(vtkFieldData* fields)
{
  std::vector<std::string> names;
  for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (RecordedName(name, InputPointPrefix) || RecordedName(name, InputSegmentPrefix))
    {
      names.emplace_back(name);
    }
  }
  return names;
}

/// The records under `prefix` in `fields`, checked to have `count` tuples.
template <typename Recorded>
std::vector<Recorded> ReadRecord(vtkFieldData* fields, const char* prefix, vtkIdType count, const char* producer)
{
  std::vector<Recorded> result;
  for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* values = fields->GetArray(a);
    const char* fieldName = values ? values->GetName() : nullptr;
    const char* recorded = RecordedName(fieldName, prefix);
    if (!recorded)
    {
      continue;
    }
    if (values->GetNumberOfTuples() != count)
    {
      throw ags::InputError(std::string("the ") + fieldName + " field array has " +
        std::to_string(values->GetNumberOfTuples()) + " values for " + std::to_string(count) +
        " InputLoopPoints: give the output of the " + producer);
    }
    result.push_back({ recorded, values });
  }
  return result;
}

} // namespace

void RecordUserArrays(vtkAlgorithm* self, vtkPolyData* input, const std::vector<vtkIdType>& loopPointIds,
  const std::vector<vtkIdType>& segmentCells, vtkFieldData* fields)
{
  // An input that is itself an output of the stages brings its records along in the field
  // data VTK passes on: they are of other loops.
  for (const std::string& stale : RecordNames(fields))
  {
    fields->RemoveArray(stale.c_str());
  }
  std::ostringstream skipped;
  RecordAttributes(input, Association::Points, InputPointPrefix, loopPointIds, fields, skipped);
  RecordAttributes(input, Association::Cells, InputSegmentPrefix, segmentCells, fields, skipped);
  if (skipped.tellp() > 0)
  {
    vtkWarningWithObjectMacro(self, "Not carried to the outputs: " << skipped.str() << ".");
  }
}

UserArrays::UserArrays(vtkFieldData* fields, const char* producer)
{
  vtkDataArray* points = fields ? fields->GetArray("InputLoopPoints") : nullptr;
  vtkDataArray* offsets = fields ? fields->GetArray("InputLoopOffsets") : nullptr;
  if (!points || !offsets)
  {
    return;
  }
  const vtkIdType count = points->GetNumberOfTuples();
  this->Points = ReadRecord<Recorded>(fields, InputPointPrefix, count, producer);
  this->Cells = ReadRecord<Recorded>(fields, InputSegmentPrefix, count, producer);
  if (this->Empty())
  {
    return;
  }
  // The arclengths as stage 1 measured them, so that a BoundaryParameter at an input point
  // falls on it exactly.
  for (vtkIdType l = 0; l < offsets->GetNumberOfTuples(); ++l)
  {
    this->Offsets.push_back(static_cast<vtkIdType>(offsets->GetTuple1(l)));
  }
  for (std::size_t l = 0; l + 1 < this->Offsets.size(); ++l)
  {
    if (!(this->Offsets[l] >= 0 && this->Offsets[l] + 2 <= this->Offsets[l + 1] && this->Offsets[l + 1] <= count))
    {
      throw ags::InputError(std::string("InputLoopOffsets gives loop ") + std::to_string(l) +
        " fewer than 2 of the InputLoopPoints: give the output of the " + producer);
    }
    std::vector<ags::Vec3> loop;
    loop.reserve(static_cast<std::size_t>(this->Offsets[l + 1] - this->Offsets[l]));
    for (vtkIdType k = this->Offsets[l]; k < this->Offsets[l + 1]; ++k)
    {
      loop.push_back({ points->GetComponent(k, 0), points->GetComponent(k, 1), points->GetComponent(k, 2) });
    }
    this->Arclengths.push_back(ClosedArclengths(loop));
  }
}

double UserArrays::NoValue(vtkDataArray* array)
{
  const int type = array->GetDataType();
  return type == VTK_FLOAT || type == VTK_DOUBLE ? std::numeric_limits<double>::quiet_NaN() : 0.0;
}

vtkIdType UserArrays::SegmentAt(vtkIdType loop, double s, double& t, std::size_t& hint) const
{
  if (loop < 0 || loop >= static_cast<vtkIdType>(this->Arclengths.size()))
  {
    throw ags::InputError("LoopId " + std::to_string(loop) + " names none of the " +
      std::to_string(this->Arclengths.size()) + " loops of InputLoopOffsets");
  }
  const ags::InputPlace place = ags::PlaceAtArclength(this->Arclengths[static_cast<std::size_t>(loop)], s, hint);
  t = place.t;
  hint = place.segment;
  return this->Offsets[static_cast<std::size_t>(loop)] + static_cast<vtkIdType>(place.segment);
}

vtkIdType UserArrays::AgreedSegment(vtkDataArray* values, vtkIdType loop) const
{
  double t = 0.0;
  std::size_t hint = 0;
  const vtkIdType first = this->SegmentAt(loop, 0.0, t, hint); // the loop's first segment
  const vtkIdType end = this->Offsets[static_cast<std::size_t>(loop) + 1];
  const int components = values->GetNumberOfComponents();
  for (vtkIdType k = first + 1; k < end; ++k)
  {
    for (int c = 0; c < components; ++c)
    {
      if (values->GetComponent(k, c) != values->GetComponent(first, c))
      {
        return -1;
      }
    }
  }
  return first;
}

void UserArrays::AddPointArrays(vtkPointData* pointData, vtkIdType count, const std::vector<PlacedPoint>& placed) const
{
  if (this->Points.empty())
  {
    return;
  }
  std::vector<PointSource> sources;
  sources.reserve(placed.size());
  std::size_t hint = 0; // the stages give their points in loop order, mostly
  for (const PlacedPoint& point : placed)
  {
    double t = 0.0;
    const vtkIdType k = this->SegmentAt(point.loop, point.s, t, hint);
    const std::size_t l = static_cast<std::size_t>(point.loop);
    sources.push_back({ point.id, k, k + 1 < this->Offsets[l + 1] ? k + 1 : this->Offsets[l], t });
  }
  for (const Recorded& recorded : this->Points)
  {
    vtkSmartPointer<vtkDataArray> array = EmptyLike(recorded.values, recorded.name, count);
    const WritePointValues write;
    if (!vtkArrayDispatch::Dispatch2SameValueType::Execute(recorded.values, array.Get(), write, sources))
    {
      write(recorded.values, array.Get(), sources);
    }
    pointData->AddArray(array);
  }
}

void UserArrays::AddCellArrays(
  vtkCellData* cellData, vtkIdType count, const std::vector<CellSource>& sources, vtkCellData* input) const
{
  for (const Recorded& recorded : this->Cells)
  {
    vtkSmartPointer<vtkDataArray> array = EmptyLike(recorded.values, recorded.name, count);
    double t = 0.0;
    std::size_t hint = 0;
    vtkDataArray* inputValues = input ? input->GetArray(recorded.name.c_str()) : nullptr;
    std::vector<TupleRun> fromRecord;
    std::vector<TupleRun> fromInput;
    for (const CellSource& source : sources)
    {
      if (source.from == CellSource::From::Loop)
      {
        const vtkIdType agreed = this->AgreedSegment(recorded.values, source.id);
        if (agreed >= 0)
        {
          fromRecord.push_back({ source.first, source.count, agreed });
        }
      }
      else if (source.from == CellSource::From::Segment)
      {
        fromRecord.push_back({ source.first, source.count, this->SegmentAt(source.id, source.s, t, hint) });
      }
      else if (!inputValues || inputValues->GetNumberOfComponents() != array->GetNumberOfComponents())
      {
        throw ags::InputError("the input's cell array " + recorded.name + " is missing or has another number of "
          "components than its InputSegment" + recorded.name + " record");
      }
      else
      {
        fromInput.push_back({ source.first, source.count, source.id });
      }
    }
    CopyRuns(recorded.values, array, fromRecord);
    if (!fromInput.empty())
    {
      CopyRuns(inputValues, array, fromInput);
    }
    cellData->AddArray(array);
  }
}

} // namespace agsvtk
