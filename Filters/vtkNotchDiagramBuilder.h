// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkNotchDiagramBuilder
 * @brief   Stage 2 of Art Gallery submap meshing: links every reflex vertex to the far end
 *          of a split line (the notch diagram), or builds the dent diagram for comparison.
 *
 * The input is the output of vtkConcavityMarker. For every reflex vertex, real or
 * virtual, the filter looks for split lines that stay inside the face, cross no boundary
 * and resolve the notch (neither angle left at the reflex vertex is above
 * 180° + SplitAngleTolerance): orthogonal projections to boundary edges, lines to edge end
 * vertices and to boundary nodes an element size or two beside a projection, and lines to
 * other reflex vertices. Each candidate is scored by the split-line factor of eqn (5),
 * W = AngleWeight · Σ|cos α_i| + LengthWeight · l / l_c, with l_c the diagonal of the
 * face's smallest enclosing rectangle (its bounding box in its own axes); for orthogonal
 * projections from an orthogonal notch this is the length, so the closest admissible edge
 * wins. A pair vertex never falls closer than
 * MinEdgeEndDistance to an end of its edge, nor on a frozen edge (cell data `Frozen` on
 * the loops, FrozenEdges, or an edge along an input cell with a FrozenCount, from stage 1's
 * field data). A line between two reflex vertices that resolves both
 * replaces their two lines when its W is below the sum of theirs (eqn 6).
 *
 * With DiagramType Dent, both edges at each reflex vertex are extended into the face until
 * they meet the boundary or an earlier extension (paper 4.2), where they end in an interior
 * vertex (VertexKind 5), so that the two diagrams can be compared.
 *
 * With DiagramType MinimumRectangles, a rectilinear face (every boundary segment along or
 * across its principal direction) is cut into the fewest rectangles there are: a largest
 * set of chords between aligned reflex vertices that neither cross nor share a vertex
 * (from a maximum matching of the bipartite graph of meeting chords), then one cut from
 * each reflex vertex left, along its shorter edge extension, stopped at the first line it
 * meets. It shows how far the notch diagram is from the optimum; other faces are refused.
 *
 * Faces with holes are reduced to one joined loop (paper 5.5): each smooth hole gets
 * SmoothHoleSplits virtual reflex vertices along the face's principal directions; a split
 * line between two loops joins them, and straight bridges, chosen by eqn (5), join the
 * holes no split line reaches, crossing no split line. (The paper bridges first; bridging
 * only where no split line joins keeps the diagram free of virtual edges it does not need.)
 * With ShowJoinedLoop, each face's joined loop is output too: the outer loop with a detour
 * into every hole along a joining line, walked there and back.
 *
 * The faces of the input run on NumberOfThreads threads (all cores by default), one face
 * each; a single face's search from its reflex vertices runs on them instead (a face of
 * fewer than a few hundred reflex vertices uses one): the output is the same for any
 * number.
 *
 * Output: the stage-1 loops with the pair vertices inserted (VertexKind 4) and the bridge
 * ends marked (VertexKind 6), one line cell per split line and per bridge, and with
 * ShowCandidates the candidates that lost; cell data `EdgeKind` (0 boundary, 1 split line,
 * 2 bridge, 3 candidate, 4 joined loop) and `SplitLineFactor`; field data `ReflexCount`, `SplitLineCount`,
 * `BridgeCount`, `PartCount` (the parts the lines cut the faces into) and the parameters
 * used. Points on the loops keep or get their `BoundaryParameter` (pair vertices and
 * smooth-hole splits interpolated along their stage-1 chord), other points −1; stage 1's
 * input-boundary field data goes on unchanged, and the input's own arrays it records are
 * put on the points on the loops and on the loops.
 *
 * @sa vtkConcavityMarker vtkVirtualFacePartitioner
 */
#ifndef vtkNotchDiagramBuilder_h
#define vtkNotchDiagramBuilder_h

#include "ArtGallerySubmapFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <utility>
#include <vector>

class ARTGALLERYSUBMAPFILTERS_EXPORT vtkNotchDiagramBuilder : public vtkPolyDataAlgorithm
{
public:
  static vtkNotchDiagramBuilder* New();
  vtkTypeMacro(vtkNotchDiagramBuilder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DiagramTypes
  {
    NOTCH = 0,
    DENT = 1,
    MINIMUM_RECTANGLES = 2
  };

  ///@{
  /**
   * A split line resolves a reflex vertex when both angles it leaves there are at most
   * 180° + SplitAngleTolerance (degrees, default 5), so that the parts are convex within
   * it. (AngleTolerance, the θ of eqn 3, only decides which vertices are reflex.)
   */
  vtkSetClampMacro(SplitAngleTolerance, double, 0.0, 89.0);
  vtkGetMacro(SplitAngleTolerance, double);
  ///@}

  ///@{
  /**
   * W_a of eqn (5), the weight of each |cos α_i| (default 0.25; the paper uses 0.1-0.9).
   */
  vtkSetClampMacro(AngleWeight, double, 0.0, 10.0);
  vtkGetMacro(AngleWeight, double);
  ///@}

  ///@{
  /**
   * W_l of eqn (5), the weight of the relative length (default 2; the paper uses 1-5).
   */
  vtkSetClampMacro(LengthWeight, double, 0.0, 100.0);
  vtkGetMacro(LengthWeight, double);
  ///@}

  ///@{
  /**
   * The smallest distance of a pair vertex to an end of its edge, in model units; a
   * negative value (the default) means the input's ElementSize.
   */
  vtkSetClampMacro(MinEdgeEndDistance, double, -1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinEdgeEndDistance, double);
  ///@}

  ///@{
  /**
   * NOTCH (default), DENT or MINIMUM_RECTANGLES.
   */
  vtkSetClampMacro(DiagramType, int, NOTCH, MINIMUM_RECTANGLES);
  vtkGetMacro(DiagramType, int);
  ///@}

  ///@{
  /**
   * Also output the admissible candidates that lost (EdgeKind 3), with their W.
   */
  vtkSetMacro(ShowCandidates, bool);
  vtkGetMacro(ShowCandidates, bool);
  vtkBooleanMacro(ShowCandidates, bool);
  ///@}

  ///@{
  /**
   * Also output each face's joined loop as one closed polyline (EdgeKind 4): the outer
   * loop with a detour into every hole along a bridge or a split line that joins it,
   * walked there and back, so that the joining line's nodes appear twice.
   */
  vtkSetMacro(ShowJoinedLoop, bool);
  vtkGetMacro(ShowJoinedLoop, bool);
  vtkBooleanMacro(ShowJoinedLoop, bool);
  ///@}

  ///@{
  /**
   * How many virtual reflex vertices split each smooth (corner-free) hole, along the face's
   * principal directions (default 4, as the paper splits circular holes; 0 leaves them).
   */
  vtkSetClampMacro(SmoothHoleSplits, int, 0, 16);
  vtkGetMacro(SmoothHoleSplits, int);
  ///@}

  ///@{
  /**
   * Threads for the faces, or for a single face's search from its reflex vertices
   * (default 0: one per core). The output does not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Edges that must receive no pair vertex, as (LoopId, edge) pairs; edges are counted from
   * the loop's first vertex in the stage-1 output, in loop order.
   */
  void AddFrozenEdge(vtkIdType loopId, vtkIdType edge);
  void RemoveAllFrozenEdges();
  ///@}

protected:
  vtkNotchDiagramBuilder() = default;
  ~vtkNotchDiagramBuilder() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work on a non-empty input; throws for every error, which RequestData
  /// reports with an empty output.
  void BuildDiagram(vtkPolyData* input, vtkPolyData* output);

  double SplitAngleTolerance = 5.0;
  double AngleWeight = 0.25;
  double LengthWeight = 2.0;
  double MinEdgeEndDistance = -1.0;
  int DiagramType = NOTCH;
  bool ShowCandidates = false;
  bool ShowJoinedLoop = false;
  int SmoothHoleSplits = 4;
  int NumberOfThreads = 0;
  std::vector<std::pair<vtkIdType, vtkIdType>> FrozenEdges;

private:
  vtkNotchDiagramBuilder(const vtkNotchDiagramBuilder&) = delete;
  void operator=(const vtkNotchDiagramBuilder&) = delete;
};

#endif
