// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkConcavityMarker
 * @brief   Stage 1 of Art Gallery submap meshing: discretizes face boundaries and marks
 *          reflex vertices, real and virtual.
 *
 * The input holds one or more planar faces, each an outer loop with optional holes, given
 * as closed polylines or polygon cells in any plane. Loops are grouped into faces by
 * containment, or by a `FaceId` cell array when the input has one. Every loop is
 * discretized at DetectionSizeFactor × ElementSize, keeping every corner (an input point
 * where the boundary turns by more than FeatureAngle). At each node the interior angle φ is
 * measured on the face side; a corner is reflex when φ > 270° − AngleTolerance (paper eqn 3).
 * On smooth bends, each run of consecutive non-corner nodes that obey the rule gives one
 * virtual reflex vertex at the run's average arclength position, on the boundary.
 *
 * The output has one closed polyline per loop (outer loops counter-clockwise, holes
 * clockwise around the face normal) and one vertex cell per corner or reflex vertex, with
 * point data `VertexKind` (active scalars), `InteriorAngle`, `LoopId`, `FaceId`,
 * `BoundaryParameter` (the node's arclength along its loop's input polyline); cell data
 * `LoopId`, `FaceId`; field data `ElementSize`, `AngleTolerance`, `DetectionSizeFactor`,
 * `FeatureAngle`, `ReflexCount`, `ReflexCornerCount`, `VirtualReflexCount`, `CornerCount`,
 * `FaceCount`, and the input boundary for the mesher: `InputLoopPoints`,
 * `InputLoopOffsets`, `InputLoopLength` and, per input segment, `InputSegmentTargetSize`,
 * `InputSegmentEdgeId`, `InputSegmentFrozenCount` (from the input cell arrays `TargetSize`
 * and `FrozenCount`, when it has them). The input's own numeric point and cell arrays (a
 * Temperature, a BoundaryTag, a MaterialId) are recorded there too, as `InputPoint<name>`
 * and `InputSegment<name>`, and put on the nodes (interpolated along the input edges) and
 * on the loops (where their cells agree), for the stages after. Bad input gives one error
 * naming the problem and the loop or cell, and an empty output.
 *
 * @sa vtkNotchDiagramBuilder
 */
#ifndef vtkConcavityMarker_h
#define vtkConcavityMarker_h

#include "ArtGallerySubmapFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class ARTGALLERYSUBMAPFILTERS_EXPORT vtkConcavityMarker : public vtkPolyDataAlgorithm
{
public:
  static vtkConcavityMarker* New();
  vtkTypeMacro(vtkConcavityMarker, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The target element size of the mesh, in model units (default 1). Boundary features
   * much smaller than it are ignored. Must be positive: a value <= 0 is reported as an
   * error when the filter runs.
   */
  vtkSetMacro(ElementSize, double);
  vtkGetMacro(ElementSize, double);
  ///@}

  ///@{
  /**
   * The detection spacing as a fraction of ElementSize (default 0.7, the paper's value).
   */
  vtkSetClampMacro(DetectionSizeFactor, double, 0.05, 1.0);
  vtkGetMacro(DetectionSizeFactor, double);
  ///@}

  ///@{
  /**
   * The angular tolerance θ in degrees (default 60): a node is reflex when its interior
   * angle exceeds 270° − θ.
   */
  vtkSetClampMacro(AngleTolerance, double, 0.0, 89.0);
  vtkGetMacro(AngleTolerance, double);
  ///@}

  ///@{
  /**
   * An input point is a corner (a geometric vertex) when the boundary turns there by more
   * than this angle in degrees (default 30); points between corners sample one curve.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 179.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * The largest number of detection nodes the filter will create (default 10,000,000).
   * An ElementSize so small that the discretization would exceed it is reported as an
   * error instead of exhausting memory.
   */
  vtkSetClampMacro(MaximumNodeCount, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNodeCount, vtkIdType);
  ///@}

  ///@{
  /**
   * Threads for the faces, one face each (default 0: one per core). The output does not
   * depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkConcavityMarker() = default;
  ~vtkConcavityMarker() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work on a non-empty input; throws for every error, which RequestData
  /// reports with an empty output.
  void Mark(vtkPolyData* input, vtkPolyData* output);

  double ElementSize = 1.0;
  double DetectionSizeFactor = 0.7;
  double AngleTolerance = 60.0;
  double FeatureAngle = 30.0;
  vtkIdType MaximumNodeCount = 10000000;
  int NumberOfThreads = 0;

private:
  vtkConcavityMarker(const vtkConcavityMarker&) = delete;
  void operator=(const vtkConcavityMarker&) = delete;
};

#endif
