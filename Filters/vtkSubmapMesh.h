// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSubmapMesh
 * @brief   Art Gallery submap meshing in one step: planar faces in, a conforming quad
 *          mesh out, with the virtual faces that explain it on a second port.
 *
 * Runs the four stages on a shallow copy of the input: vtkConcavityMarker,
 * vtkNotchDiagramBuilder, vtkVirtualFacePartitioner and vtkSubmapTFIMesher, with their
 * defaults but for the parameters below, which go to the stage that owns them. Output port
 * 0 is the mesher's output and port 1 the partitioner's (the virtual faces), both exactly as
 * the four stages chained by hand give them.
 *
 * An error in a stage is reported once, by this filter, naming the stage, and leaves both
 * outputs empty; the later stages do not run. Progress runs from 0 to 1 over the four stages,
 * each weighted by its usual share of the time, and an abort (SetAbortExecute, or ParaView's
 * Cancel) stops the running stage at its next progress report: empty outputs, no error.
 *
 * Asked for its rank's piece in a parallel run (pvbatch --symmetric, pvserver), it meshes
 * each face whole on one rank however a reader split the input: where a cell of one rank
 * meets a cell of another (their bounding boxes, all-gathered), every rank gathers every
 * rank's loops, groups them into faces as one process would (stage 1 on each rank) and
 * meshes its share of the faces; otherwise each rank meshes its own. The ranks' outputs
 * together are the serial output. A rank with no face gives empty outputs without an
 * error.
 *
 * @sa vtkConcavityMarker vtkNotchDiagramBuilder vtkVirtualFacePartitioner vtkSubmapTFIMesher
 */
#ifndef vtkSubmapMesh_h
#define vtkSubmapMesh_h

#include "ArtGallerySubmapFiltersModule.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkPolyDataAlgorithm.h"

class ARTGALLERYSUBMAPFILTERS_EXPORT vtkSubmapMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkSubmapMesh* New();
  vtkTypeMacro(vtkSubmapMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The target element size in model units (default 1; stage 1 and, through its field
   * data, stage 4). Must be positive: a value <= 0 is reported as an error when the filter
   * runs.
   */
  vtkSetMacro(ElementSize, double);
  vtkGetMacro(ElementSize, double);
  ///@}

  ///@{
  /**
   * Stage 1's angular tolerance θ in degrees (default 60): a node is reflex when its
   * interior angle exceeds 270° − θ.
   */
  vtkSetClampMacro(AngleTolerance, double, 0.0, 89.0);
  vtkGetMacro(AngleTolerance, double);
  ///@}

  ///@{
  /**
   * Stage 2's split-line weights of eqn (5): W_a of each |cos α_i| (default 0.25) and W_l
   * of the relative length (default 2).
   */
  vtkSetClampMacro(AngleWeight, double, 0.0, 10.0);
  vtkGetMacro(AngleWeight, double);
  vtkSetClampMacro(LengthWeight, double, 0.0, 100.0);
  vtkGetMacro(LengthWeight, double);
  ///@}

  ///@{
  /**
   * Stage 2's diagram: vtkNotchDiagramBuilder::NOTCH (default), DENT or MINIMUM_RECTANGLES.
   */
  vtkSetClampMacro(
    DiagramType, int, vtkNotchDiagramBuilder::NOTCH, vtkNotchDiagramBuilder::MINIMUM_RECTANGLES);
  vtkGetMacro(DiagramType, int);
  ///@}

  ///@{
  /**
   * Stage 2's virtual reflex vertices on each smooth hole (default 4; 0 leaves them).
   */
  vtkSetClampMacro(SmoothHoleSplits, int, 0, 16);
  vtkGetMacro(SmoothHoleSplits, int);
  ///@}

  ///@{
  /**
   * Stage 4's smoother: a patch whose smallest scaled Jacobian is below SmoothingThreshold
   * (0–1, default 0.5) is smoothed, by at most SmoothingIterations sweeps (0–10000,
   * default 100).
   */
  vtkSetClampMacro(SmoothingThreshold, double, 0.0, 1.0);
  vtkGetMacro(SmoothingThreshold, double);
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Threads for the faces of the input in stages 1 to 4, or for a single face's search
   * from its reflex vertices in stage 2 (0–256, default 0: one per core). The output does
   * not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Compute stage 4's quality summary in the field data (default on).
   */
  vtkSetMacro(ComputeQuality, bool);
  vtkGetMacro(ComputeQuality, bool);
  vtkBooleanMacro(ComputeQuality, bool);
  ///@}

  ///@{
  /**
   * Also output the mesh's boundary edges as line cells carrying the input's own cell
   * arrays (stage 4's OutputBoundaryEdges, default off).
   */
  vtkSetMacro(OutputBoundaryEdges, bool);
  vtkGetMacro(OutputBoundaryEdges, bool);
  vtkBooleanMacro(OutputBoundaryEdges, bool);
  ///@}

protected:
  vtkSubmapMesh();
  ~vtkSubmapMesh() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ElementSize = 1.0;
  double AngleTolerance = 60.0;
  double AngleWeight = 0.25;
  double LengthWeight = 2.0;
  int DiagramType = vtkNotchDiagramBuilder::NOTCH;
  int SmoothHoleSplits = 4;
  double SmoothingThreshold = 0.5;
  int SmoothingIterations = 100;
  int NumberOfThreads = 0;
  bool ComputeQuality = true;
  bool OutputBoundaryEdges = false;

private:
  vtkSubmapMesh(const vtkSubmapMesh&) = delete;
  void operator=(const vtkSubmapMesh&) = delete;
};

#endif
