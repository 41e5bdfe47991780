// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSubmapTFIMesher
 * @brief   Stage 4 of Art Gallery submap meshing: a conforming all-quad mesh of the
 *          virtual faces, each map-meshed by transfinite interpolation.
 *
 * The input is the output of vtkVirtualFacePartitioner. Each face's virtual faces become
 * a light topology of vertices (the stage 1–3 vertices), edges (boundary sub-edges, split
 * lines, bridges) and faces. Each virtual face's logical corners are picked by the cell
 * angles they lead to: four corners make a map; a triangle, or a face with five corners
 * that a map would fold, becomes a polygon primitive (a centre node, one spoke to the
 * middle of each side, one map per corner). One integer interval assignment over all
 * edges of a face — opposite sides of every map equal, each primitive side the sum of its
 * two spokes, every count at least 1 — is solved exactly (chains of maps as minimum-cost
 * flows, the rest by GLPK's MILP), keeping each count close to its edge's length over the
 * element size. Nodes go along each edge at the element
 * size, with the grid lines of each chain of maps lined up with the vertices they meet, so
 * that rectilinear blocks get straight lines and right angles. Maps and the primitives'
 * corner patches are filled by transfinite interpolation; a patch whose smallest scaled
 * Jacobian falls below SmoothingThreshold has its interior nodes smoothed.
 *
 * Output: quads sharing points across virtual faces, with cell data `VirtualFaceId`,
 * `FaceId` and `Smoothed`, point data `OnBoundary` and `VertexKind` (the stage 1–3 kind
 * where a node is such a vertex, 0 elsewhere), and field data: `ElementSize`, the counts
 * per edge (`IntervalEdgeEnds`: output point ids of its two end vertices, `IntervalCount`,
 * `IntervalTarget`, `IntervalEdgeLength`), `IntervalComponentCount`, and the quality
 * summary: `MinScaledJacobian` (Verdict's quad scaled Jacobian, measured against the face's
 * normal: vtkMeshQuality's takes each quad's own normal and reads a quad turned over as
 * positive), `OrthogonalQuadPercent`
 * (quads whose angles are all within 5° of 90°), `IrregularNodeCount` and
 * `IrregularNodePercent` (interior nodes with other than four edges), `QuadCount`,
 * `SmoothedCellCount`, `InvertedQuadCount` (quads the smoother left flat or inverted: a
 * warning names their virtual faces), `MapFaceCount`, `PrimitiveFaceCount`. The input's
 * own arrays, as stage 1 recorded them, go on: point arrays at the boundary nodes
 * (interpolated along the input edges), cell arrays on the quads (their face's) and, with
 * OutputBoundaryEdges, on boundary edges output as line cells (the input edge's).
 *
 * @sa vtkVirtualFacePartitioner vtkNotchDiagramBuilder vtkConcavityMarker
 */
#ifndef vtkSubmapTFIMesher_h
#define vtkSubmapTFIMesher_h

#include "ArtGallerySubmapFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class ARTGALLERYSUBMAPFILTERS_EXPORT vtkSubmapTFIMesher : public vtkPolyDataAlgorithm
{
public:
  static vtkSubmapTFIMesher* New();
  vtkTypeMacro(vtkSubmapTFIMesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The target element size s_g; 0 or less (the default, -1) uses the input's
   * `ElementSize` field value, the size stage 1 was run with; NaN is an error.
   */
  vtkSetMacro(ElementSize, double);
  vtkGetMacro(ElementSize, double);
  ///@}

  ///@{
  /**
   * A patch (a map, or a corner patch of a primitive) whose smallest scaled Jacobian is
   * below this after transfinite interpolation has its interior nodes smoothed (0–1,
   * default 0.5; 0 never smooths but inverted cells).
   */
  vtkSetClampMacro(SmoothingThreshold, double, 0.0, 1.0);
  vtkGetMacro(SmoothingThreshold, double);
  ///@}

  ///@{
  /**
   * The most sweeps of the smoother over a patch (0–10000, default 100).
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * The most mesh nodes the filter creates (default 50,000,000; at most VTK_INT_MAX, as
   * segment counts are int). An element size so small that the mesh would need more is
   * reported as an error before any node is allocated, instead of exhausting memory.
   */
  vtkSetClampMacro(MaximumNodeCount, vtkIdType, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNodeCount, vtkIdType);
  ///@}

  ///@{
  /**
   * Threads for the faces of the input, each face meshed whole on one (default 0: one per
   * core; no more threads than faces). The output does not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Compute the quality summary of the field data (default on): the scaled Jacobian of
   * every quad, against its face's normal.
   */
  vtkSetMacro(ComputeQuality, bool);
  vtkGetMacro(ComputeQuality, bool);
  vtkBooleanMacro(ComputeQuality, bool);
  ///@}

  ///@{
  /**
   * Also output the mesh's boundary edges as line cells, before the quads (default off):
   * one per edge, walk by walk along each loop, carrying the input's own cell arrays (a
   * boundary tag per input edge) for a solver's boundary conditions.
   */
  vtkSetMacro(OutputBoundaryEdges, bool);
  vtkGetMacro(OutputBoundaryEdges, bool);
  vtkBooleanMacro(OutputBoundaryEdges, bool);
  ///@}

  ///@{
  /**
   * Check each face's virtual faces by exact predicates before meshing them (default on):
   * a partition given or edited by hand may not conform (a T-junction), overlap, or not be
   * simple, which is then an error naming the virtual faces; with stage 1's record of the
   * input boundary, their areas must add up to the area the face's loops enclose (a virtual
   * face left out is an error too). Turn it off only for the output of a
   * vtkVirtualFacePartitioner that checked it (its VerifyPartition): Submap Mesh does so.
   */
  vtkSetMacro(VerifyPartition, bool);
  vtkGetMacro(VerifyPartition, bool);
  vtkBooleanMacro(VerifyPartition, bool);
  ///@}

protected:
  vtkSubmapTFIMesher() = default;
  ~vtkSubmapTFIMesher() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work on a non-empty input; throws for every error, which RequestData
  /// reports with an empty output.
  void MeshPartition(vtkPolyData* input, vtkPolyData* output);

  double ElementSize = -1.0;
  double SmoothingThreshold = 0.5;
  int SmoothingIterations = 100;
  vtkIdType MaximumNodeCount = 50000000;
  int NumberOfThreads = 0;
  bool ComputeQuality = true;
  bool OutputBoundaryEdges = false;
  bool VerifyPartition = true;

private:
  vtkSubmapTFIMesher(const vtkSubmapTFIMesher&) = delete;
  void operator=(const vtkSubmapTFIMesher&) = delete;
};

#endif
