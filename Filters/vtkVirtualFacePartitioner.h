// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkVirtualFacePartitioner
 * @brief   Stage 3 of Art Gallery submap meshing: the virtual faces the notch diagram cuts a
 *          face into, by the edge walk of the paper's Algorithm II.
 *
 * The input is the output of vtkNotchDiagramBuilder. The light virtual topology has the
 * boundary nodes and pair vertices as vertices, the boundary pieces between them as
 * sub-edges (used once, from the face side), the split lines and bridges as virtual edges
 * (used once from each side), and an interior vertex (VertexKind 5) wherever two virtual
 * edges cross. Walking it counter-clockwise, leaving each vertex by the edge that turns
 * least to the right (the edges around each vertex ordered by exact predicates), traces
 * every virtual face once. Convex neighbours whose union is convex are merged (maximality).
 *
 * A diagram fed by hand is checked: a split line or bridge that dangles, or that leaves
 * the face (touches the boundary but at its ends, or leaves a boundary point outside the
 * face's angle there), is an error naming its input cell. (With VerifyPartition, the
 * partition check would fail on such a line, so the line check runs only then, to name the
 * cause; without it, before the walk.)
 *
 * Output: the input's points and point data, the interior vertices added (VertexKind 5),
 * and one polygon cell per virtual face, sharing points along virtual edges (conforming),
 * with cell data `VirtualFaceId`, `LogicalSides` (the corners where the face's
 * boundary turns by more than the input's FeatureAngle), `IsConvex` (no interior angle above
 * 180° + the input's SplitAngleTolerance), `Area` and `FaceId`; with ShowVirtualEdges, the
 * virtual edges as line cells too; the input's own cell arrays on each virtual face, from
 * its face's outer loop. Field data: `VirtualFaceCount`, `ReflexCount`,
 * `LowerBound` (r/2 + 1) and `UpperBound` (r + 1) of eqn (2).
 *
 * With VerifyPartition (on by default), every face's virtual faces are checked by exact
 * predicates before they are output: each simple and counter-clockwise, every boundary
 * sub-edge in one of them and every virtual edge in two, their areas summing to the face's,
 * no two overlapping. A partition that fails is an error, never output. No two simple
 * parts can overlap once the other checks pass (the parts' boundaries sum to the face's, so
 * do their winding numbers), so the exact pairwise overlap test runs only for parts that
 * walk a bridge both ways, or, with VerifyEveryPair, for every pair whose boxes meet.
 *
 * The faces of the input run on NumberOfThreads threads; the output and the error
 * reported (the first face's) are the same for any number.
 *
 * @sa vtkNotchDiagramBuilder vtkConcavityMarker
 */
#ifndef vtkVirtualFacePartitioner_h
#define vtkVirtualFacePartitioner_h

#include "ArtGallerySubmapFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class ARTGALLERYSUBMAPFILTERS_EXPORT vtkVirtualFacePartitioner : public vtkPolyDataAlgorithm
{
public:
  static vtkVirtualFacePartitioner* New();
  vtkTypeMacro(vtkVirtualFacePartitioner, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Also output the virtual edges (the input's split lines and bridges) as line cells
   * (default off).
   */
  vtkSetMacro(ShowVirtualEdges, bool);
  vtkGetMacro(ShowVirtualEdges, bool);
  vtkBooleanMacro(ShowVirtualEdges, bool);
  ///@}

  ///@{
  /**
   * Check the partition of every face by exact predicates before it is output (default
   * on); a partition that fails gives an error naming the face and the virtual faces.
   */
  vtkSetMacro(VerifyPartition, bool);
  vtkGetMacro(VerifyPartition, bool);
  vtkBooleanMacro(VerifyPartition, bool);
  ///@}

  ///@{
  /**
   * With VerifyPartition, also run the exact overlap test on every pair of virtual faces
   * whose bounding boxes meet (default off): the direct evidence of what the other checks
   * prove, at about a third of the filter's time.
   */
  vtkSetMacro(VerifyEveryPair, bool);
  vtkGetMacro(VerifyEveryPair, bool);
  vtkBooleanMacro(VerifyEveryPair, bool);
  ///@}

  ///@{
  /**
   * Threads for the faces of the input, each face walked and checked whole on one
   * (default 0: one per core, never more threads than faces). The output does not depend
   * on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkVirtualFacePartitioner() = default;
  ~vtkVirtualFacePartitioner() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work on a non-empty input; throws for every error, which RequestData
  /// reports with an empty output.
  void Partition(vtkPolyData* input, vtkPolyData* output);

  bool ShowVirtualEdges = false;
  bool VerifyPartition = true;
  bool VerifyEveryPair = false;
  int NumberOfThreads = 0;

private:
  vtkVirtualFacePartitioner(const vtkVirtualFacePartitioner&) = delete;
  void operator=(const vtkVirtualFacePartitioner&) = delete;
};

#endif
