// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsUserArrays.h
 * @brief The input's own point and cell arrays (a user's Temperature, BoundaryTag,
 * MaterialId) carried through the stages (not wrapped): stage 1 records their values on
 * the input boundary in field data, beside the input boundary itself; every stage puts
 * them on its points and cells (docs/DATA_CONTRACT.md, "The input's own arrays").
 */
#ifndef AgsUserArrays_h
#define AgsUserArrays_h

#include "vtkType.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCellData;
class vtkDataArray;
class vtkFieldData;
class vtkPointData;
class vtkPolyData;

namespace agsvtk
{

/// Stage 1: records the input's own arrays in `fields`, as `InputPoint<name>` (a point
/// array's values at the InputLoopPoints, whose input point ids are `loopPointIds`) and
/// `InputSegment<name>` (a cell array's value per input segment, from the input cells
/// `segmentCells`). Left out, with one warning of `self` naming them: arrays that are not
/// numbers, unnamed ones, and those named as one of the pipeline's own arrays (the input's
/// FaceId, Frozen, TargetSize and FrozenCount cell arrays, which stage 1 reads, quietly).
/// Throws InputError for an array with another number of values than points or cells.
void RecordUserArrays(vtkAlgorithm* self, vtkPolyData* input, const std::vector<vtkIdType>& loopPointIds,
  const std::vector<vtkIdType>& segmentCells, vtkFieldData* fields);

/// An output point on the input boundary, at arclength `s` along loop `loop` (its LoopId
/// and BoundaryParameter).
struct PlacedPoint
{
  vtkIdType id;
  vtkIdType loop;
  double s;
};

/// Where a run of output cells takes the input's cell arrays from.
struct CellSource
{
  enum class From
  {
    Loop,     ///< the value all the input cells of loop `id` agree on (none when they differ)
    Segment,  ///< the value of the input cell of loop `id`'s segment at arclength `s`
    InputCell ///< the value of the filter's input cell `id`
  };
  vtkIdType first;
  vtkIdType count;
  From from;
  vtkIdType id;
  double s = 0.0;
};

/// Stage 1's record of the input's own arrays, read back from a stage's field data.
class UserArrays
{
public:
  /// The record in `fields` (none: no arrays). Throws InputError, naming `producer`, when
  /// its arrays do not fit InputLoopPoints.
  UserArrays(vtkFieldData* fields, const char* producer);

  bool Empty() const { return this->Points.empty() && this->Cells.empty(); }
  bool HasPointArrays() const { return !this->Points.empty(); }

  /// Adds every recorded point array to `pointData`, `count` values: at each `placed`
  /// point its value interpolated linearly by arclength along the input segment there
  /// (exact at input points), at the other points NaN, or 0 for integer types.
  void AddPointArrays(vtkPointData* pointData, vtkIdType count, const std::vector<PlacedPoint>& placed) const;

  /// Adds every recorded cell array to `cellData`, `count` values: the runs of `sources`
  /// take theirs (InputCell from `input`, which must have the array), other cells NaN, or 0
  /// for integer types.
  void AddCellArrays(vtkCellData* cellData, vtkIdType count, const std::vector<CellSource>& sources,
    vtkCellData* input = nullptr) const;

  /// The value of a carried array where it has none: NaN, or 0 for integer types.
  static double NoValue(vtkDataArray* array);

private:
  struct Recorded
  {
    std::string name;  ///< the input array's
    vtkDataArray* values;
  };
  /// The segment (its index in the record) at arclength s along loop `loop`, and the
  /// fraction t along it; `hint`, the loop's segment tried first (PlaceAtArclength), becomes
  /// the one found.
  vtkIdType SegmentAt(vtkIdType loop, double s, double& t, std::size_t& hint) const;
  /// The first segment of loop `loop` when all its segments have the same value, else -1.
  vtkIdType AgreedSegment(vtkDataArray* values, vtkIdType loop) const;

  std::vector<Recorded> Points;
  std::vector<Recorded> Cells;
  std::vector<vtkIdType> Offsets;              ///< InputLoopOffsets
  std::vector<std::vector<double>> Arclengths; ///< per loop, as stage 1's BoundaryParameter
};

} // namespace agsvtk

#endif
