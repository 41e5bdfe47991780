// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSubmapTFIMesher.h"

#include "AgsUserArrays.h"
#include "AgsVtkHelpers.h"
#include "Core/FaceColoring.h"
#include "Core/Faces.h"
#include "Core/FrameReading.h"
#include "Core/InputBoundary.h"
#include "Core/InputError.h"
#include "Core/IntervalAssignment.h"
#include "Core/MeshBoundary.h"
#include "Core/MovedBoundary.h"
#include "Core/SubmapMesher.h"
#include "Core/SubmapVertices.h"
#include "Core/Threads.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkSubmapTFIMesher);

namespace
{

/// One face of a stage-3 output: its virtual faces as point ids of the input.
struct PartitionFace
{
  long long faceId = 0;
  std::vector<std::vector<vtkIdType>> parts;
  std::vector<vtkIdType> partCells;      ///< each part's input cell, for messages
  std::vector<vtkIdType> virtualFaceIds; ///< each part's VirtualFaceId
};

/// The stage whose output this filter reads, for messages.
constexpr const char* StageThree = "Virtual Face Partitioner (vtkVirtualFacePartitioner)";

vtkDataArray* RequiredFieldArray(vtkFieldData* fields, const char* name)
{
  vtkDataArray* array = fields->GetArray(name);
  if (!array)
  {
    throw ags::InputError(std::string("the input has no ") + name +
      " field array: give the output of the " + StageThree);
  }
  return array;
}

std::vector<PartitionFace> ReadPartition(vtkPolyData* input)
{
  using agsvtk::Association;
  vtkDataArray* faceIds = agsvtk::RequiredSizedArray(input, Association::Cells, "FaceId", StageThree);
  vtkDataArray* virtualFaceIds =
    agsvtk::RequiredSizedArray(input, Association::Cells, "VirtualFaceId", StageThree);
  agsvtk::RequiredSizedArray(input, Association::Points, "VertexKind", StageThree);
  std::map<long long, std::size_t> faceIndex;
  std::vector<PartitionFace> faces;
  const vtkIdType firstPolygon =
    input->GetNumberOfVerts() + input->GetNumberOfLines();
  auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    const vtkIdType cellId = firstPolygon + it->GetCurrentCellId();
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    agsvtk::CheckPointIds(cellId, size, ids, input->GetNumberOfPoints());
    const long long faceId = agsvtk::WholeValue(faceIds, cellId, "input cell");
    const auto inserted = faceIndex.emplace(faceId, faces.size());
    if (inserted.second)
    {
      faces.emplace_back();
      faces.back().faceId = faceId;
    }
    PartitionFace& face = faces[inserted.first->second];
    face.parts.emplace_back(ids, ids + size);
    face.partCells.push_back(cellId);
    face.virtualFaceIds.push_back(agsvtk::WholeValue(virtualFaceIds, cellId, "input cell"));
  }
  if (faces.empty())
  {
    throw ags::InputError("the input has no polygons: give the output of the Virtual Face Partitioner");
  }
  return faces;
}

/// Virtual faces between abort checks while their points are read or indexed (10^5 take a
/// second).
constexpr std::size_t PartsPerCheck = 4096;

/// The frame of a face's plane: stage 1's record `recorded`, or else that of its largest
/// virtual face (counter-clockwise around the face normal, as stage 3 outputs them). Throws
/// InputError naming a virtual face that is not a simple planar polygon. Asks `progress`
/// every few thousand virtual faces whether to go on.
ags::PlaneFrame FrameOfFace(const PartitionFace& face, const ags::PlaneFrame* recorded,
  const agsvtk::PointReader& pointOf, const ags::ProgressCallback& progress)
{
  ags::PlaneFrame frame;
  double largest = -1.0;
  const ags::LoopProgress checks(progress, face.parts.size(), 0.0, 0.0, PartsPerCheck);
  for (std::size_t p = 0; p < face.parts.size(); ++p)
  {
    checks(p);
    ags::InputLoop loop;
    for (vtkIdType id : face.parts[p])
    {
      loop.points.push_back(pointOf(id));
    }
    ags::PlaneFrame partFrame;
    try
    {
      partFrame = ags::FrameOfLoop(loop);
    }
    catch (const ags::InputError& error)
    {
      throw ags::InputError("virtual face " + std::to_string(face.virtualFaceIds[p]) + " (input cell " +
        std::to_string(face.partCells[p]) + ") is not a simple polygon: " + error.what());
    }
    if (recorded)
    {
      continue;
    }
    std::vector<ags::Point2> planar;
    for (const ags::Vec3& p : loop.points)
    {
      planar.push_back(partFrame.ToPlane(p));
    }
    const double area = std::fabs(ags::TwiceSignedArea(planar));
    if (area > largest)
    {
      largest = area;
      frame = partFrame;
    }
  }
  return recorded ? *recorded : frame;
}

constexpr double MostFrozenCount = 1e8;


/// Stage 1's record of the input loops, passed on by stages 2 and 3; null when the input
/// carries none (boundary nodes then go on stage 1's chords).
std::unique_ptr<ags::InputBoundary> ReadInputBoundary(vtkFieldData* fields)
{
  vtkDataArray* points = fields->GetArray("InputLoopPoints");
  if (!points)
  {
    return nullptr;
  }
  vtkDataArray* offsets = RequiredFieldArray(fields, "InputLoopOffsets");
  vtkDataArray* sizes = RequiredFieldArray(fields, "InputSegmentTargetSize");
  vtkDataArray* edges = RequiredFieldArray(fields, "InputSegmentEdgeId");
  vtkDataArray* frozen = RequiredFieldArray(fields, "InputSegmentFrozenCount");
  const vtkIdType total = points->GetNumberOfTuples();
  if (points->GetNumberOfComponents() != 3 || offsets->GetNumberOfTuples() < 1 ||
    sizes->GetNumberOfTuples() != total || edges->GetNumberOfTuples() != total ||
    frozen->GetNumberOfTuples() != total ||
    static_cast<vtkIdType>(offsets->GetTuple1(offsets->GetNumberOfTuples() - 1)) != total)
  {
    throw ags::InputError("the InputLoop and InputSegment field arrays do not fit together: give "
                          "the output of the Virtual Face Partitioner");
  }
  std::vector<ags::InputBoundaryLoop> loops(static_cast<std::size_t>(offsets->GetNumberOfTuples() - 1));
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const auto begin = static_cast<vtkIdType>(offsets->GetTuple1(static_cast<vtkIdType>(l)));
    const auto end = static_cast<vtkIdType>(offsets->GetTuple1(static_cast<vtkIdType>(l) + 1));
    if (begin < 0 || end > total || end - begin < 2)
    {
      throw ags::InputError("InputLoopOffsets gives loop " + std::to_string(l) + " fewer than 2 points");
    }
    for (vtkIdType k = begin; k < end; ++k)
    {
      const double* p = points->GetTuple3(k);
      loops[l].points.push_back({ p[0], p[1], p[2] });
      const auto edgeId = static_cast<long long>(edges->GetTuple1(k));
      // Stage 1 refuses such sizes and counts on its input cells: these were edited since.
      const double targetSize = sizes->GetTuple1(k);
      if (!(targetSize >= 0.0) || !std::isfinite(targetSize))
      {
        throw ags::InputError("input cell " + std::to_string(edgeId) + " has a TargetSize of " +
          agsvtk::Number(targetSize) + " (InputSegmentTargetSize value " + std::to_string(k) +
          "), not a length >= 0: give the output of the Virtual Face Partitioner");
      }
      loops[l].targetSize.push_back(targetSize);
      loops[l].edgeId.push_back(edgeId);
      // Counts past 10^8 segments on one edge are no mesh this filter could make.
      const double frozenCount = frozen->GetTuple1(k);
      if (!(frozenCount >= 0.0 && frozenCount <= MostFrozenCount) || frozenCount != std::floor(frozenCount))
      {
        throw ags::InputError("input cell " + std::to_string(edgeId) + " has a FrozenCount of " +
          agsvtk::Number(frozenCount) + " (InputSegmentFrozenCount value " + std::to_string(k) +
          "), not a whole number of segments from 0 to " + std::to_string(static_cast<long long>(MostFrozenCount)) +
          ": give the output of the Virtual Face Partitioner");
      }
      loops[l].frozenCount.push_back(static_cast<int>(frozenCount));
    }
  }
  return std::make_unique<ags::InputBoundary>(std::move(loops));
}

/// Throws InputError unless input point `id`, with LoopId `loop` (-1: on no loop) and
/// BoundaryParameter `parameter`, names a place on the input boundary.
void CheckBoundaryPlace(const ags::InputBoundary& boundary, vtkIdType id, double loop, double parameter)
{
  if (loop == -1.0)
  {
    return;
  }
  const bool known = loop >= 0.0 && loop < static_cast<double>(boundary.LoopCount()) && loop == std::floor(loop);
  if (!known || !(parameter >= 0.0 && parameter <= boundary.LoopLength(static_cast<std::size_t>(loop))))
  {
    throw ags::InputError("input point " + std::to_string(id) + " has LoopId " + agsvtk::Number(loop) +
      " and BoundaryParameter " + agsvtk::Number(parameter) + ", no place on the " +
      std::to_string(boundary.LoopCount()) + " loops of InputLoopPoints: give the output of the "
      "Virtual Face Partitioner");
  }
}

/// A stage-3 point on a loop of the input boundary (by LoopId and BoundaryParameter).
struct LoopPoint
{
  long long faceId = 0;
  long long loop = 0;
  double parameter = 0.0;
  vtkIdType id = 0;

  bool operator<(const LoopPoint& other) const
  {
    return std::tie(this->faceId, this->loop, this->parameter, this->id) <
      std::tie(other.faceId, other.loop, other.parameter, other.id);
  }
};

/// Throws InputError unless the virtual faces of `face` cover the area its loops enclose,
/// each loop the polygon of stage 3's points on it (`loopPoints`, sorted) in
/// BoundaryParameter order: the mesher's partition check finds virtual faces that overlap or
/// do not conform, and this one a virtual face left out or lying outside the face.
void CheckCoverage(const PartitionFace& face, const ags::PlaneFrame& frame, const agsvtk::PointReader& pointOf,
  const std::vector<LoopPoint>& loopPoints)
{
  auto first = std::lower_bound(loopPoints.begin(), loopPoints.end(), face.faceId,
    [](const LoopPoint& point, long long faceId) { return point.faceId < faceId; });
  const auto last = std::find_if(
    first, loopPoints.end(), [&face](const LoopPoint& point) { return point.faceId != face.faceId; });
  auto twiceArea = [&](auto begin, auto end, auto idOf) {
    std::vector<ags::Point2> polygon;
    for (auto it = begin; it != end; ++it)
    {
      polygon.push_back(frame.ToPlane(pointOf(idOf(*it))));
    }
    return ags::TwiceSignedArea(polygon);
  };
  double loopsArea = 0.0;
  double scale = 0.0;
  while (first != last)
  {
    const auto next = std::find_if(first, last, [&](const LoopPoint& point) { return point.loop != first->loop; });
    const double area = twiceArea(first, next, [](const LoopPoint& point) { return point.id; });
    loopsArea += area;
    scale += std::fabs(area);
    first = next;
  }
  double partsArea = 0.0;
  for (const std::vector<vtkIdType>& part : face.parts)
  {
    partsArea += twiceArea(part.begin(), part.end(), [](vtkIdType id) { return id; });
  }
  if (scale > 0.0 && !(std::fabs(partsArea - loopsArea) <= 1e-9 * scale))
  {
    throw ags::InputError("the virtual faces of face " + std::to_string(face.faceId) + " cover an area of " +
      agsvtk::Number(0.5 * partsArea) + ", but its loops enclose " + agsvtk::Number(0.5 * loopsArea) +
      ": a virtual face is missing or lies outside the face, so they do not partition it");
  }
}

/// How much more a count from a user's TargetSize weighs than one from the global size.
constexpr double UserSizeImportance = 10.0;

/// Where one face's points lie on the input boundary, and the edge descriptions that follow.
class BoundaryPlacement
{
public:
  BoundaryPlacement(const ags::InputBoundary* boundary, const ags::PlaneFrame& frame, double elementSize)
    : Boundary(boundary)
    , Frame(frame)
    , ElementSize(elementSize)
  {
  }

  /// Records point p's place on the boundary (loop < 0: none), checked by CheckBoundaryPlace.
  void Add(long long loop, double parameter)
  {
    const bool on = this->Boundary && loop >= 0;
    this->Loop.push_back(on ? loop : -1);
    this->Parameter.push_back(on ? parameter : -1.0);
  }
  bool OnBoundary(std::size_t p) const { return p < this->Loop.size() && this->Loop[p] >= 0; }
  /// Point p's place on the input boundary (loop -1: none).
  ags::BoundaryPlace Place(std::size_t p) const
  {
    return this->OnBoundary(p) ? ags::BoundaryPlace{ this->Loop[p], this->Parameter[p] } : ags::BoundaryPlace{};
  }
  /// The point of the input boundary a boundary point stands for.
  ags::Vec3 Position(std::size_t p) const
  {
    return this->Boundary->PointAt(static_cast<std::size_t>(this->Loop[p]), this->Parameter[p]);
  }

  ags::EdgeDescription Describe(const std::vector<std::size_t>& chain,
    const std::vector<ags::Point2>& positions, bool onBoundary, const ags::ItemNamer& pointName) const
  {
    ags::EdgeDescription edge;
    edge.startSize = this->VertexSize(chain.front());
    edge.endSize = this->VertexSize(chain.back());
    const long long loop = this->LoopOf(chain);
    if (!onBoundary || loop < 0)
    {
      edge.curve = positions;
      return edge;
    }
    const auto l = static_cast<std::size_t>(loop);
    const double from = this->ParameterOf(chain.front(), positions.front(), l);
    const double to = this->ParameterOf(chain.back(), positions.back(), l);
    for (const ags::Vec3& p : this->Boundary->Between(l, from, to))
    {
      edge.curve.push_back(this->Frame.ToPlane(p));
    }
    const ags::BoundarySpan span = this->Boundary->Span(l, from, to);
    if (span.partlyFrozen)
    {
      throw ags::InputError("input cell " + std::to_string(span.frozenEdge) + " has a FrozenCount of " +
        std::to_string(span.frozenCount) + ", but the boundary edge from " + pointName(chain.front()) +
        " to " + pointName(chain.back()) + " runs on past its end: a frozen cell must end at corners of the face");
    }
    edge.frozenGroup = span.frozenEdge;
    edge.frozenCount = span.frozenCount;
    // A size the user gave holds along the whole edge; the edges beside it grade to it.
    const double userSize = this->Boundary->SizeAt(l, from, true);
    if (userSize > 0.0)
    {
      edge.startSize = edge.endSize = userSize;
      edge.importance = UserSizeImportance;
    }
    return edge;
  }

private:
  /// The loop a boundary chain runs along: that of any of its points on the boundary.
  long long LoopOf(const std::vector<std::size_t>& chain) const
  {
    for (std::size_t p : chain)
    {
      if (this->OnBoundary(p))
      {
        return this->Loop[p];
      }
    }
    return -1;
  }
  /// A point's place on loop l: recorded, or, for a point the mesher added, projected.
  double ParameterOf(std::size_t p, const ags::Point2& position, std::size_t l) const
  {
    return this->OnBoundary(p) ? this->Parameter[p] : this->Boundary->Project(l, this->Frame.ToSpace(position));
  }
  /// The target size at a vertex: the smallest of the input edges it joins, so that the
  /// sizes of neighbouring edges grade into each other; the global size elsewhere.
  double VertexSize(std::size_t p) const
  {
    if (!this->OnBoundary(p))
    {
      return this->ElementSize;
    }
    const auto l = static_cast<std::size_t>(this->Loop[p]);
    double size = this->ElementSize;
    for (const bool after : { false, true })
    {
      const double own = this->Boundary->SizeAt(l, this->Parameter[p], after);
      size = std::min(size, own > 0.0 ? own : this->ElementSize);
    }
    return size;
  }

  const ags::InputBoundary* Boundary;
  ags::PlaneFrame Frame;
  double ElementSize;
  std::vector<long long> Loop;
  std::vector<double> Parameter;
};

/// One face's mesh, with what writing it needs.
struct MeshedFace
{
  ags::SubmapMesh mesh;
  long long faceId = 0;
  std::vector<vtkIdType> virtualFaceIds; ///< per input cycle
  std::vector<int> colors;               ///< per input cycle: its VirtualFaceColor
  ags::PlaneFrame frame;
  std::vector<ags::Vec3> positions;      ///< per input point of the face, as output
  std::vector<unsigned char> kinds;      ///< per input point of the face: its VertexKind
  std::vector<vtkIdType> partCells;      ///< per input cycle: its input cell
  /// With OutputBoundaryEdges or the input's own arrays: the mesh's boundary walks, and per
  /// walk where each node and the middle of each edge lie on the input (loop -1: nowhere).
  std::vector<ags::BoundaryCycle> boundary;
  std::vector<std::vector<ags::BoundaryPlace>> nodePlaces;
  std::vector<std::vector<ags::BoundaryPlace>> edgePlaces;
};

/// The mesh node's position in space: a stage 1–3 point's as output, or the mesher's.
ags::Vec3 NodePosition(const MeshedFace& face, std::size_t n)
{
  const long long source = n < face.mesh.vertexSource.size() ? face.mesh.vertexSource[n] : -1;
  return source >= 0 ? face.positions[static_cast<std::size_t>(source)] : face.frame.ToSpace(face.mesh.nodes[n]);
}

/// The face's mesh boundary (MeshedFace::boundary), with the places of its nodes and edges
/// on the input boundary when there is one; the stage 1–3 vertices are known (`onInput`).
void FindMeshBoundary(MeshedFace& face, const ags::InputBoundary* input, const BoundaryPlacement& onInput)
{
  const ags::SubmapMesh& mesh = face.mesh;
  face.boundary = ags::BoundaryCycles(mesh.quads, mesh.onBoundary);
  if (!input)
  {
    return;
  }
  const auto known = [&](std::size_t n) {
    const long long source = n < mesh.vertexSource.size() ? mesh.vertexSource[n] : -1;
    return source >= 0 ? onInput.Place(static_cast<std::size_t>(source)) : ags::BoundaryPlace{};
  };
  const auto position = [&face](std::size_t n) { return NodePosition(face, n); };
  for (const ags::BoundaryCycle& cycle : face.boundary)
  {
    std::vector<ags::BoundaryPlace> places = ags::PlaceCycle(*input, cycle, known, position);
    std::vector<ags::BoundaryPlace> middles(places.size());
    for (std::size_t k = 0; k < places.size(); ++k)
    {
      const ags::BoundaryPlace& a = places[k];
      const ags::BoundaryPlace& b = places[(k + 1) % places.size()];
      if (a.loop >= 0 && b.loop == a.loop)
      {
        const double length = input->LoopLength(static_cast<std::size_t>(a.loop));
        const double span = b.s > a.s ? b.s - a.s : b.s - a.s + length;
        middles[k] = { a.loop, std::fmod(a.s + span / 2.0, length) };
      }
    }
    face.nodePlaces.push_back(std::move(places));
    face.edgePlaces.push_back(std::move(middles));
  }
}

/// Where a face's mesh starts in the output: its first point, boundary line, quad (counted
/// from the first quad) and interval edge. The faces write their parts on the threads, each
/// from its own start: written one after another, they took a twentieth of the stage on a
/// model of 10,000 faces.
struct FaceStart
{
  vtkIdType point = 0;
  vtkIdType line = 0;
  vtkIdType quad = 0;
  vtkIdType edge = 0;
};

/// Each face's start, and past the last face the totals; boundary lines only with
/// `boundaryEdges`.
std::vector<FaceStart> FaceStarts(const std::vector<MeshedFace>& meshed, bool boundaryEdges)
{
  std::vector<FaceStart> starts(meshed.size() + 1);
  for (std::size_t f = 0; f < meshed.size(); ++f)
  {
    const ags::SubmapMesh& mesh = meshed[f].mesh;
    vtkIdType lines = 0;
    for (std::size_t c = 0; boundaryEdges && c < meshed[f].boundary.size(); ++c)
    {
      lines += static_cast<vtkIdType>(meshed[f].boundary[c].nodes.size());
    }
    starts[f + 1] = { starts[f].point + static_cast<vtkIdType>(mesh.nodes.size()), starts[f].line + lines,
      starts[f].quad + static_cast<vtkIdType>(mesh.quads.size()),
      starts[f].edge + static_cast<vtkIdType>(mesh.edges.size()) };
  }
  return starts;
}

/// The mesh's connectivity, 32-bit where the ids fit (half the memory of 10^7 quads), and
/// the number of cells at each node (`cellsAtNode`, sized to the nodes; counted up to 255,
/// enough to tell four from other counts) on the same pass over the quads; face by face on
/// `threads` threads.
template <typename Id>
vtkSmartPointer<vtkCellArray> QuadCells(const std::vector<MeshedFace>& meshed, const std::vector<FaceStart>& starts,
  std::size_t threads, std::vector<unsigned char>& cellsAtNode)
{
  const auto quadCount = static_cast<std::size_t>(starts.back().quad);
  using Array = vtkAOSDataArrayTemplate<Id>;
  auto offsets = vtkSmartPointer<Array>::New();
  auto connectivity = vtkSmartPointer<Array>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(quadCount + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * quadCount));
  Id* offset = offsets->GetPointer(0);
  Id* id = connectivity->GetPointer(0);
  for (std::size_t q = 0; q <= quadCount; ++q)
  {
    offset[q] = static_cast<Id>(4 * q);
  }
  ags::ForEachItem(meshed.size(), threads, [&](std::size_t, std::size_t f) {
    const auto firstPoint = static_cast<Id>(starts[f].point);
    unsigned char* cellsAt = cellsAtNode.data() + firstPoint;
    Id* faceConnectivity = id + 4 * starts[f].quad;
    for (const ags::Quad& quad : meshed[f].mesh.quads)
    {
      for (std::size_t node : quad)
      {
        *faceConnectivity++ = firstPoint + static_cast<Id>(node);
        cellsAt[node] += cellsAt[node] < std::numeric_limits<unsigned char>::max() ? 1 : 0;
      }
    }
  }, [](std::size_t) {});
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

/// The patch (a face meshed, MeshedFace::mesh.faceQuadEnd) that quad q is in.
std::size_t PatchOfQuad(const ags::SubmapMesh& mesh, std::size_t q)
{
  return static_cast<std::size_t>(
    std::upper_bound(mesh.faceQuadEnd.begin(), mesh.faceQuadEnd.end(), q) - mesh.faceQuadEnd.begin());
}

/// The boundary edges of the faces' meshes as line cells (MeshedFace::boundary, walk by walk).
vtkSmartPointer<vtkCellArray> BoundaryLines(const std::vector<MeshedFace>& meshed, vtkIdType lineCount)
{
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(lineCount + 1);
  connectivity->SetNumberOfValues(2 * lineCount);
  vtkIdType line = 0;
  vtkIdType firstPoint = 0;
  for (const MeshedFace& face : meshed)
  {
    for (const ags::BoundaryCycle& cycle : face.boundary)
    {
      for (std::size_t k = 0; k < cycle.nodes.size(); ++k, ++line)
      {
        offsets->SetValue(line, 2 * line);
        connectivity->SetValue(2 * line, firstPoint + static_cast<vtkIdType>(cycle.nodes[k]));
        connectivity->SetValue(2 * line + 1, firstPoint + static_cast<vtkIdType>(cycle.nodes[(k + 1) % cycle.nodes.size()]));
      }
    }
    firstPoint += static_cast<vtkIdType>(face.mesh.nodes.size());
  }
  offsets->SetValue(lineCount, 2 * lineCount);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(offsets, connectivity);
  return lines;
}

/// The quads of all faces' meshes left flat or inverted by the smoother.
std::size_t InvertedQuadCount(const std::vector<MeshedFace>& meshed)
{
  std::size_t inverted = 0;
  for (const MeshedFace& face : meshed)
  {
    inverted += std::accumulate(face.mesh.faceInvertedQuads.begin(), face.mesh.faceInvertedQuads.end(), std::size_t{ 0 });
  }
  return inverted;
}

/// VirtualFaceColor of the mesh's cells (the output's active scalars): each quad gets its
/// virtual face's colour, as stage 3 colours the same virtual faces (ags::ColorNeighbours
/// of the input's polygons), and a boundary line that of the quad beside it; the boundary
/// lines first, then the quads (`starts`: FaceStarts); face by face on `threads` threads.
void AddVirtualFaceColors(const std::vector<MeshedFace>& meshed, const std::vector<FaceStart>& starts,
  std::size_t threads, vtkCellData* cellData)
{
  const vtkIdType lineCount = starts.back().line;
  auto color = agsvtk::NamedArray<vtkIntArray>("VirtualFaceColor", lineCount + starts.back().quad);
  int* colors = color->GetPointer(0);
  ags::ForEachItem(meshed.size(), threads, [&](std::size_t, std::size_t f) {
    const MeshedFace& face = meshed[f];
    const ags::SubmapMesh& mesh = face.mesh;
    int* line = colors + starts[f].line;
    for (std::size_t c = 0; lineCount > 0 && c < face.boundary.size(); ++c)
    {
      for (std::size_t quad : face.boundary[c].quads)
      {
        *line++ = face.colors[mesh.faceOrigin[PatchOfQuad(mesh, quad)]];
      }
    }
    int* cell = colors + lineCount + starts[f].quad;
    for (std::size_t patch = 0, begin = 0; patch < mesh.faceQuadEnd.size(); begin = mesh.faceQuadEnd[patch++])
    {
      const std::size_t quads = mesh.faceQuadEnd[patch] - begin;
      cell = std::fill_n(cell, quads, face.colors[mesh.faceOrigin[patch]]);
    }
  }, [](std::size_t) {});
  cellData->SetScalars(color);
}

/// Writes the faces' meshes into the output, each array sized once and filled in place,
/// face by face on `threads` threads, with the counts per edge and the mesh's shape (maps,
/// primitives, irregular nodes); with `boundaryEdges`, the boundary edges as line cells
/// first (cell data: the virtual face of the quad beside each, its FaceId, Smoothed 0).
void WriteMesh(const std::vector<MeshedFace>& meshed, bool boundaryEdges, std::size_t threads, vtkPolyData* output)
{
  const std::vector<FaceStart> starts = FaceStarts(meshed, boundaryEdges);
  const auto nodeCount = static_cast<std::size_t>(starts.back().point);
  const auto quadCount = static_cast<std::size_t>(starts.back().quad);
  const auto nodes = static_cast<vtkIdType>(nodeCount);
  const vtkIdType lineCount = starts.back().line;
  const vtkIdType cells = lineCount + static_cast<vtkIdType>(quadCount);
  const vtkIdType edgeCount = starts.back().edge;
  double* xyz = nullptr;
  const vtkSmartPointer<vtkPoints> points = agsvtk::DoublePoints(nodes, xyz);
  auto onBoundary = agsvtk::NamedArray<vtkUnsignedCharArray>("OnBoundary", nodes);
  auto kind = agsvtk::NamedArray<vtkUnsignedCharArray>("VertexKind", nodes);
  auto virtualFaceId = agsvtk::NamedArray<vtkIdTypeArray>("VirtualFaceId", cells);
  auto faceId = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", cells);
  auto smoothed = agsvtk::NamedArray<vtkUnsignedCharArray>("Smoothed", cells);
  auto edgeEnds = agsvtk::NamedArray<vtkIdTypeArray>("IntervalEdgeEnds", 0);
  edgeEnds->SetNumberOfComponents(2);
  edgeEnds->SetNumberOfTuples(edgeCount);
  auto counts = agsvtk::NamedArray<vtkIdTypeArray>("IntervalCount", edgeCount);
  auto targets = agsvtk::NamedArray<vtkDoubleArray>("IntervalTarget", edgeCount);
  auto lengths = agsvtk::NamedArray<vtkDoubleArray>("IntervalEdgeLength", edgeCount);
  ags::ForEachItem(meshed.size(), threads, [&](std::size_t, std::size_t f) {
    const MeshedFace& face = meshed[f];
    const ags::SubmapMesh& mesh = face.mesh;
    const vtkIdType firstPoint = starts[f].point;
    // The topology's vertices first (a stage 1-3 point keeps its kind), then nodes of no kind.
    std::copy(mesh.onBoundary.begin(), mesh.onBoundary.end(), onBoundary->GetPointer(firstPoint));
    std::fill_n(kind->GetPointer(firstPoint), mesh.nodes.size(), 0);
    for (std::size_t n = 0; n < mesh.vertexSource.size(); ++n)
    {
      const long long source = mesh.vertexSource[n];
      if (source >= 0)
      {
        kind->SetValue(firstPoint + static_cast<vtkIdType>(n), face.kinds[static_cast<std::size_t>(source)]);
      }
    }
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    {
      const ags::Vec3 p = NodePosition(face, n);
      double* at = xyz + 3 * (firstPoint + static_cast<vtkIdType>(n));
      at[0] = p.x;
      at[1] = p.y;
      at[2] = p.z;
    }
    vtkIdType line = starts[f].line;
    for (std::size_t c = 0; boundaryEdges && c < face.boundary.size(); ++c)
    {
      for (std::size_t quad : face.boundary[c].quads)
      {
        virtualFaceId->SetValue(line, face.virtualFaceIds[mesh.faceOrigin[PatchOfQuad(mesh, quad)]]);
        faceId->SetValue(line, face.faceId);
        smoothed->SetValue(line, 0);
        ++line;
      }
    }
    // Each patch's quads follow each other: their cell values in runs.
    const vtkIdType cell = lineCount + starts[f].quad;
    for (std::size_t patch = 0, q = 0; patch < mesh.faceQuadEnd.size(); q = mesh.faceQuadEnd[patch++])
    {
      const std::size_t quads = mesh.faceQuadEnd[patch] - q;
      const vtkIdType first = cell + static_cast<vtkIdType>(q);
      std::fill_n(virtualFaceId->GetPointer(first), quads, face.virtualFaceIds[mesh.faceOrigin[patch]]);
    }
    std::fill_n(faceId->GetPointer(cell), mesh.quads.size(), face.faceId);
    std::copy(mesh.smoothed.begin(), mesh.smoothed.end(), smoothed->GetPointer(cell));
    vtkIdType edge = starts[f].edge;
    for (const ags::SubmapEdgeCount& count : mesh.edges)
    {
      edgeEnds->SetTypedComponent(edge, 0, firstPoint + static_cast<vtkIdType>(count.startNode));
      edgeEnds->SetTypedComponent(edge, 1, firstPoint + static_cast<vtkIdType>(count.endNode));
      counts->SetValue(edge, count.count);
      targets->SetValue(edge, count.target);
      lengths->SetValue(edge, count.length);
      ++edge;
    }
  }, [](std::size_t) {});
  std::size_t components = 0;
  std::size_t maps = 0;
  std::size_t primitives = 0;
  std::size_t smoothedCount = 0;
  for (const MeshedFace& face : meshed)
  {
    const ags::SubmapMesh& mesh = face.mesh;
    smoothedCount += static_cast<std::size_t>(std::count(mesh.smoothed.begin(), mesh.smoothed.end(), 1));
    components += mesh.componentCount;
    for (ags::PatchType type : mesh.faceTypes)
    {
      ++(type == ags::PatchType::Map ? maps : primitives);
    }
  }
  output->SetPoints(points);
  const bool narrow = 4 * quadCount < static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max()) &&
    nodeCount < static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max());
  // Interior nodes with other than four cells: in a conforming quad mesh an interior node
  // has as many edges as cells.
  std::vector<unsigned char> cellsAtNode(nodeCount, 0);
  output->SetPolys(narrow ? QuadCells<vtkTypeInt32>(meshed, starts, threads, cellsAtNode)
                          : QuadCells<vtkTypeInt64>(meshed, starts, threads, cellsAtNode));
  if (boundaryEdges)
  {
    output->SetLines(BoundaryLines(meshed, lineCount));
  }
  output->GetCellData()->AddArray(virtualFaceId);
  AddVirtualFaceColors(meshed, starts, threads, output->GetCellData());
  output->GetCellData()->AddArray(faceId);
  output->GetCellData()->AddArray(smoothed);
  output->GetPointData()->AddArray(onBoundary);
  output->GetPointData()->AddArray(kind);

  std::size_t interior = 0;
  std::size_t irregular = 0;
  for (vtkIdType n = 0; n < nodes; ++n)
  {
    if (!onBoundary->GetValue(n))
    {
      ++interior;
      irregular += cellsAtNode[static_cast<std::size_t>(n)] != 4 ? 1 : 0;
    }
  }
  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->AddArray(edgeEnds);
  fieldData->AddArray(counts);
  fieldData->AddArray(targets);
  fieldData->AddArray(lengths);
  agsvtk::AddFieldValue(fieldData, "IntervalComponentCount", static_cast<double>(components));
  agsvtk::AddFieldValue(fieldData, "QuadCount", static_cast<double>(quadCount));
  agsvtk::AddFieldValue(fieldData, "SmoothedCellCount", static_cast<double>(smoothedCount));
  agsvtk::AddFieldValue(fieldData, "InvertedQuadCount", static_cast<double>(InvertedQuadCount(meshed)));
  agsvtk::AddFieldValue(fieldData, "MapFaceCount", static_cast<double>(maps));
  agsvtk::AddFieldValue(fieldData, "PrimitiveFaceCount", static_cast<double>(primitives));
  agsvtk::AddFieldValue(fieldData, "IrregularNodeCount", static_cast<double>(irregular));
  agsvtk::AddFieldValue(fieldData, "IrregularNodePercent",
    interior > 0 ? 100.0 * static_cast<double>(irregular) / static_cast<double>(interior) : 0.0);
}

/// Adds the input's own arrays (stage 1's record) to the mesh: at its boundary nodes, on
/// its boundary edges (the first `lineCount` cells, from the input cell under each edge's
/// middle), and on each quad, from its virtual face's input cell.
void AddUserArrays(const std::vector<MeshedFace>& meshed, const agsvtk::UserArrays& userArrays, vtkIdType lineCount,
  vtkPolyData* input, vtkPolyData* output)
{
  std::size_t boundaryNodes = 0;
  std::size_t patches = 0;
  for (const MeshedFace& face : meshed)
  {
    for (const ags::BoundaryCycle& cycle : face.boundary)
    {
      boundaryNodes += cycle.nodes.size();
    }
    patches += face.mesh.faceQuadEnd.size();
  }
  std::vector<agsvtk::PlacedPoint> placed;
  placed.reserve(boundaryNodes);
  std::vector<agsvtk::CellSource> sources;
  sources.reserve((lineCount > 0 ? boundaryNodes : 0) + patches);
  vtkIdType firstPoint = 0;
  vtkIdType line = 0;
  vtkIdType firstQuad = lineCount;
  for (const MeshedFace& face : meshed)
  {
    for (std::size_t c = 0; c < face.nodePlaces.size(); ++c)
    {
      const std::vector<std::size_t>& nodes = face.boundary[c].nodes;
      for (std::size_t k = 0; k < nodes.size(); ++k)
      {
        const ags::BoundaryPlace& place = face.nodePlaces[c][k];
        if (place.loop >= 0)
        {
          placed.push_back({ firstPoint + static_cast<vtkIdType>(nodes[k]), place.loop, place.s });
        }
        const ags::BoundaryPlace& middle = face.edgePlaces[c][k];
        if (lineCount > 0 && middle.loop >= 0)
        {
          sources.push_back({ line, 1, agsvtk::CellSource::From::Segment, middle.loop, middle.s });
        }
        line += lineCount > 0 ? 1 : 0;
      }
    }
    const ags::SubmapMesh& mesh = face.mesh;
    for (std::size_t patch = 0, begin = 0; patch < mesh.faceQuadEnd.size(); begin = mesh.faceQuadEnd[patch++])
    {
      sources.push_back({ firstQuad + static_cast<vtkIdType>(begin), static_cast<vtkIdType>(mesh.faceQuadEnd[patch] - begin),
        agsvtk::CellSource::From::InputCell, face.partCells[mesh.faceOrigin[patch]] });
    }
    firstQuad += static_cast<vtkIdType>(mesh.quads.size());
    firstPoint += static_cast<vtkIdType>(mesh.nodes.size());
  }
  userArrays.AddPointArrays(output->GetPointData(), output->GetNumberOfPoints(), placed);
  userArrays.AddCellArrays(output->GetCellData(), output->GetNumberOfCells(), sources, input->GetCellData());
}

/// A warning naming the virtual faces (up to a few) whose quads the smoother left flat or
/// inverted: the mesh is output, but it is not one a solver should take as it is.
void WarnOfInvertedQuads(vtkSubmapTFIMesher* self, const std::vector<MeshedFace>& meshed)
{
  constexpr std::size_t NamesShown = 8;
  const std::size_t inverted = InvertedQuadCount(meshed);
  std::vector<std::string> names;
  for (const MeshedFace& face : meshed)
  {
    const ags::SubmapMesh& mesh = face.mesh;
    for (std::size_t patch = 0; patch < mesh.faceInvertedQuads.size(); ++patch)
    {
      const std::string name = std::to_string(face.virtualFaceIds[mesh.faceOrigin[patch]]);
      if (mesh.faceInvertedQuads[patch] > 0 && names.size() <= NamesShown &&
        std::find(names.begin(), names.end(), name) == names.end())
      {
        names.push_back(name);
      }
    }
  }
  if (inverted == 0)
  {
    return;
  }
  std::string list;
  for (std::size_t k = 0; k < std::min(names.size(), NamesShown); ++k)
  {
    list += (k > 0 ? ", " : "") + names[k];
  }
  const bool oneQuad = inverted == 1;
  const bool oneFace = names.size() == 1;
  vtkWarningWithObjectMacro(self, << inverted << (oneQuad ? " quad of the mesh is" : " quads of the mesh are")
                                  << " flat or inverted (scaled Jacobian <= 0; InvertedQuadCount), in virtual face"
                                  << (oneFace ? " " : "s ") << list << (names.size() > NamesShown ? " and more" : "")
                                  << ": the smoother could not untangle " << (oneQuad ? "it" : "them")
                                  << ". Another ElementSize, or split lines given by hand, may give "
                                  << (oneFace ? "this face" : "these faces") << " a mesh.");
}

/// Moves each point off the boundary (a stage-3 crossing) that lies next to a boundary
/// point, and closer to it than twice what that point moved onto the input boundary, by as
/// much: their short edge keeps its direction. A crossing 0.016 from a hole's vertex that
/// moved 0.018 onto the hole's arc was left behind, and the virtual face between them folded.
void FollowMovedBoundaryVertices(const std::vector<std::vector<std::size_t>>& cycles,
  const BoundaryPlacement& onInput, const std::vector<vtkIdType>& global, const agsvtk::PointReader& pointOf,
  const ags::PlaneFrame& frame, std::vector<ags::Vec3>& positions, std::vector<ags::Point2>& planar)
{
  std::vector<bool> followed(positions.size(), false);
  for (const std::vector<std::size_t>& cycle : cycles)
  {
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      for (const auto& [moved, follower] : { std::pair(cycle[k], cycle[(k + 1) % cycle.size()]),
             std::pair(cycle[(k + 1) % cycle.size()], cycle[k]) })
      {
        if (!onInput.OnBoundary(moved) || onInput.OnBoundary(follower) || followed[follower])
        {
          continue;
        }
        const ags::Vec3 from = pointOf(global[moved]);
        const ags::Vec3 shift = positions[moved] - from;
        if (ags::Length(positions[follower] - from) < 2.0 * ags::Length(shift))
        {
          positions[follower] = positions[follower] + shift;
          planar[follower] = frame.ToPlane(positions[follower]);
          followed[follower] = true;
        }
      }
    }
  }
}

/// Moves onto the input boundary shorter than this many element sizes are rounding.
constexpr double LeastMove = 1e-6;

/// Bends the split lines beside the boundary points that moved onto the input boundary
/// (ags::BendSharedSegmentsBesideMovedPoints); the bends are points of no kind.
void BendSplitLinesBesideMovedPoints(std::vector<std::vector<std::size_t>>& cycles,
  BoundaryPlacement& onInput, const std::vector<vtkIdType>& global, const agsvtk::PointReader& pointOf,
  double elementSize, MeshedFace& out, std::vector<ags::Point2>& planar, std::vector<bool>& isStageVertex,
  std::vector<bool>& isSharpTurn)
{
  std::vector<ags::MovedPoint> moved;
  for (std::size_t p = 0; p < global.size(); ++p)
  {
    if (!onInput.OnBoundary(p))
    {
      continue;
    }
    const ags::Point2 from = out.frame.ToPlane(pointOf(global[p]));
    if (ags::Length(planar[p] - from) > LeastMove * elementSize)
    {
      moved.push_back({ p, from });
    }
  }
  const std::size_t bends = ags::BendSharedSegmentsBesideMovedPoints(planar, cycles, moved);
  for (std::size_t p = planar.size() - bends; p < planar.size(); ++p)
  {
    out.positions.push_back(out.frame.ToSpace(planar[p]));
    out.kinds.push_back(0);
    isStageVertex.push_back(false);
    isSharpTurn.push_back(false);
    onInput.Add(-1, -1.0);
  }
}

/// How far a stage-3 point on the boundary may lie from the point of the input boundary its
/// BoundaryParameter names: it lies on a stage-1 chord, whose ends are on the input and at
/// most a detection spacing apart along it, and the spacing is at most stage 1's ElementSize
/// (the field value; the mesher's own when there is none). Twice that allows both.
double FarthestFromBoundaryPlace(vtkFieldData* fields, double elementSize)
{
  vtkDataArray* stageOneSize = fields->GetArray("ElementSize");
  const double size = stageOneSize && stageOneSize->GetNumberOfValues() == 1 ? stageOneSize->GetComponent(0, 0) : 0.0;
  return 2.0 * (std::isfinite(size) && size > 0.0 ? size : elementSize);
}

/// Throws InputError unless input point `id`, at `point`, lies within `farthest` of `place`,
/// where its BoundaryParameter puts it on the input boundary: points moved after stage 1
/// (in their plane: off it, the frame's check refuses them) would be meshed on the boundary
/// stage 1 recorded, where they no longer are.
void CheckNearItsPlace(vtkIdType id, const ags::Vec3& point, const ags::Vec3& place, double farthest)
{
  const double distance = ags::Length(point - place);
  if (!(distance <= farthest))
  {
    std::ostringstream s;
    s << "point " << id << " lies " << distance << " from the point of the input boundary its "
      << "LoopId and BoundaryParameter name, (" << place.x << ", " << place.y << ", " << place.z
      << "), farther than " << farthest << ", twice stage 1's ElementSize: were the points "
      << "moved after the Concavity Marker? Move its input instead";
    throw ags::InputError(s.str());
  }
}

/// Points each thread reads at least, so that a small input is read on one.
constexpr std::size_t PointsPerReadingThread = 4096;

/// Reads the partition and meshes each face (throws ags::InputError, ags::Aborted); finds
/// each mesh's boundary (MeshedFace::boundary) when `findBoundary`.
std::vector<MeshedFace> MeshFaces(
  vtkSubmapTFIMesher* self, vtkPolyData* input, const ags::SubmapOptions& options, bool findBoundary)
{
  const agsvtk::PointReader pointOf(input->GetPoints());
  std::vector<PartitionFace> faces = ReadPartition(input);
  const ags::DestroyedApartOnThrow<std::vector<PartitionFace>> facesOnAbort(faces);
  // With 10^5 virtual faces and more, each step here takes tenths of a second or more:
  // reports (and abort checks) between them.
  const ags::ProgressCallback reading = agsvtk::ItemProgress(self, 0, faces.size());
  ags::ReportProgress(reading, 0.0);
  vtkDataArray* kinds = input->GetPointData()->GetArray("VertexKind");
  const std::unique_ptr<ags::InputBoundary> boundary = ReadInputBoundary(input->GetFieldData());
  const agsvtk::FaceFrames recordedFrames(input->GetFieldData());
  const double farthestFromPlace = FarthestFromBoundaryPlace(input->GetFieldData(), options.elementSize);
  ags::ReportProgress(reading, 0.0);
  vtkDataArray* parameters = agsvtk::SizedArray(input, agsvtk::Association::Points, "BoundaryParameter");
  vtkDataArray* loopIds = agsvtk::SizedArray(input, agsvtk::Association::Points, "LoopId");
  if (boundary && (!parameters || !loopIds))
  {
    throw ags::InputError("the input has InputLoopPoints but no BoundaryParameter and LoopId "
                          "point arrays: give the output of the Virtual Face Partitioner");
  }
  if (!boundary)
  {
    vtkWarningWithObjectMacro(self, "The input carries no InputLoopPoints: boundary nodes are placed on the "
                    "stage-1 chords, not on the input boundary.");
  }
  // A boundary point where the face turns by more than the FeatureAngle is a vertex of the
  // mesher's topology too (ags::TurnsSharply).
  vtkDataArray* angles = agsvtk::SizedArray(input, agsvtk::Association::Points, "InteriorAngle");
  vtkDataArray* featureAngle = input->GetFieldData()->GetArray("FeatureAngle");
  const double cornerTurn = featureAngle && featureAngle->GetNumberOfTuples() > 0 ? featureAngle->GetTuple1(0) : -1.0;
  // Every point's kind and place on the input boundary, read and checked here, in chunks
  // on the threads (a fifth of a second on 10,000 faces): the faces' threads below read
  // copies. GetComponent, not GetTuple1, which writes to a buffer of the array's own.
  const vtkIdType pointCount = input->GetNumberOfPoints();
  std::vector<unsigned char> kindOf(static_cast<std::size_t>(pointCount));
  std::vector<unsigned char> turnsSharply(kindOf.size(), 0); // bytes: a vector<bool> is no place for threads
  std::vector<long long> loopOf(boundary ? kindOf.size() : 0);
  std::vector<double> parameterOf(boundary ? kindOf.size() : 0);
  const std::size_t readers =
    ags::ThreadCount(self->GetNumberOfThreads(), kindOf.size(), PointsPerReadingThread);
  // Abort checks only: a 10^6-vertex skyline's 1.8 million points take some 0.2 s.
  ags::ChunkProgress readProgress(reading, 0.0, 0.0, PointsPerReadingThread);
  ags::ForEachChunk(kindOf.size(), readers, [&](std::size_t chunk, std::size_t first, std::size_t last) {
    for (auto id = static_cast<vtkIdType>(first); id < static_cast<vtkIdType>(last); ++id)
    {
      readProgress.Step(chunk, static_cast<std::size_t>(id) - first, last - first);
      const auto point = static_cast<std::size_t>(id);
      const long long kind = agsvtk::WholeValue(kinds, id, "point");
      if (kind < 0 || kind > 6)
      {
        throw ags::InputError("point " + std::to_string(id) + " has VertexKind " +
          std::to_string(kind) + ", not one of 0..6");
      }
      kindOf[point] = static_cast<unsigned char>(kind);
      if (angles && cornerTurn >= 0.0 && kind == 0)
      {
        turnsSharply[point] = ags::TurnsSharply(angles->GetComponent(id, 0), cornerTurn) ? 1 : 0;
      }
      if (boundary)
      {
        const double loop = loopIds->GetComponent(id, 0);
        const double parameter = parameters->GetComponent(id, 0);
        CheckBoundaryPlace(*boundary, id, loop, parameter);
        loopOf[point] = static_cast<long long>(loop);
        parameterOf[point] = parameter;
      }
    }
  });
  ags::ReportProgress(reading, 0.0);
  // With the partition check, the points on each face's loops for the coverage check; not
  // on a piece of a parallel run, which may hold part of a face.
  std::vector<LoopPoint> loopPoints;
  vtkDataArray* pointFaceIds = agsvtk::SizedArray(input, agsvtk::Association::Points, "FaceId");
  const int pieces =
    self->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (boundary && options.verifyInput && pointFaceIds && pieces <= 1)
  {
    for (vtkIdType id = 0; id < pointCount; ++id)
    {
      const auto point = static_cast<std::size_t>(id);
      if (loopOf[point] >= 0)
      {
        loopPoints.push_back({ agsvtk::WholeValue(pointFaceIds, id, "point"), loopOf[point], parameterOf[point], id });
      }
    }
    std::sort(loopPoints.begin(), loopPoints.end());
  }

  // The faces on the threads, whichever is free taking the next; each face's result in its
  // own slot, so the output does not depend on the number of threads. Thread 0, the
  // calling one, reports progress for all; the others stop when it was told to.
  const std::size_t threads = ags::ThreadCount(self->GetNumberOfThreads(), faces.size(), 1);
  std::vector<MeshedFace> meshed(faces.size());
  const ags::DestroyedApartOnThrow<std::vector<MeshedFace>> meshedOnAbort(meshed);
  constexpr std::size_t NoLocal = static_cast<std::size_t>(-1);
  std::vector<std::vector<std::size_t>> localOfThread(threads);
  agsvtk::ForEachItemReporting(self, faces.size(), threads, [&](std::size_t thread, std::size_t f,
                                                           const ags::ProgressCallback& faceProgress) {
    const PartitionFace& face = faces[f];
    MeshedFace& out = meshed[f];
    out.faceId = face.faceId;
    out.virtualFaceIds = face.virtualFaceIds;
    out.partCells = face.partCells;
    const ags::PlaneFrame* recorded = recordedFrames.Find(face.faceId);
    out.frame = FrameOfFace(face, recorded, pointOf, faceProgress);
    ags::ReportProgress(faceProgress, 0.0);
    std::vector<std::size_t>& localOf = localOfThread[thread];
    localOf.resize(kindOf.size(), NoLocal);
    std::vector<vtkIdType> global;
    std::vector<ags::Point2> planar;
    std::vector<bool> isStageVertex;
    std::vector<bool> isSharpTurn;
    ags::PlaneReader inRecordedPlane(out.frame);
    BoundaryPlacement onInput(boundary.get(), out.frame, options.elementSize);
    std::vector<std::vector<std::size_t>> cycles(face.parts.size());
    const ags::DestroyedApartOnThrow<std::vector<std::vector<std::size_t>>> cyclesOnAbort(cycles);
    // Abort checks only: the mesher's progress starts after.
    const ags::LoopProgress indexing(faceProgress, face.parts.size(), 0.0, 0.0, PartsPerCheck);
    for (std::size_t p = 0; p < face.parts.size(); ++p)
    {
      indexing(p);
      for (vtkIdType id : face.parts[p])
      {
        const auto point = static_cast<std::size_t>(id);
        std::size_t& local = localOf[point];
        if (local == NoLocal)
        {
          local = global.size();
          global.push_back(id);
          onInput.Add(boundary ? loopOf[point] : -1, boundary ? parameterOf[point] : -1.0);
          // Stage 1–3 points keep their coordinates exactly, or, on the boundary, take the
          // point of the input boundary they stand for.
          const ags::Vec3 given = pointOf(id);
          out.positions.push_back(onInput.OnBoundary(local) ? onInput.Position(local) : given);
          if (onInput.OnBoundary(local))
          {
            CheckNearItsPlace(id, given, out.positions.back(), farthestFromPlace);
          }
          out.kinds.push_back(kindOf[point]);
          planar.push_back(out.frame.ToPlane(out.positions.back()));
          if (recorded)
          {
            inRecordedPlane(given); // the input's own point, where a move would show
          }
          isStageVertex.push_back(out.kinds.back() != 0);
          isSharpTurn.push_back(turnsSharply[point]);
        }
        cycles[p].push_back(local);
      }
    }
    if (recorded)
    {
      inRecordedPlane.Check("face " + std::to_string(face.faceId), agsvtk::FaceFrames::RecordName);
    }
    FollowMovedBoundaryVertices(cycles, onInput, global, pointOf, out.frame, out.positions, planar);
    BendSplitLinesBesideMovedPoints(
      cycles, onInput, global, pointOf, options.elementSize, out, planar, isStageVertex, isSharpTurn);
    out.colors = ags::ColorNeighbours(cycles, ags::PartOf(faceProgress, 0.0, 0.0));
    for (vtkIdType id : global)
    {
      localOf[static_cast<std::size_t>(id)] = NoLocal; // for the thread's next face
    }
    const ags::ItemNamer faceName = [&face](std::size_t p) {
      return "virtual face " + std::to_string(face.virtualFaceIds[p]) + " (input cell " +
        std::to_string(face.partCells[p]) + ")";
    };
    // Points past the face's own are those stage 4 added (bend splits, middles of edges).
    const ags::ItemNamer pointName = [&global](std::size_t p) {
      return p < global.size() ? "input point " + std::to_string(global[p]) : std::string("a point stage 4 added");
    };
    ags::EdgeDescriber describe;
    if (boundary)
    {
      describe = [&](const std::vector<std::size_t>& chain, const std::vector<ags::Point2>& positions,
                   bool onBoundary) { return onInput.Describe(chain, positions, onBoundary, pointName); };
    }
    out.mesh = ags::MeshSubmapWithSharpTurns(
      planar, isStageVertex, isSharpTurn, cycles, options, describe, faceName, pointName, ags::PlacesOf(out.frame),
      faceProgress);
    // After the mesher's own check, whose messages say more of overlaps and foldovers.
    if (!loopPoints.empty())
    {
      CheckCoverage(face, out.frame, pointOf, loopPoints);
    }
    if (findBoundary)
    {
      FindMeshBoundary(out, boundary.get(), onInput);
    }
  }, [](std::size_t thread) {
    if (thread != 0)
    {
      ags::ReleaseSolverMemory(); // GLPK's memory for a thread that ends here
    }
  });
  // Each face was held to the node budget; together they share it.
  std::size_t nodes = 0;
  for (const MeshedFace& face : meshed)
  {
    nodes += face.mesh.nodes.size();
  }
  if (nodes > options.maximumNodeCount)
  {
    throw ags::InputError("the faces' meshes have " + std::to_string(nodes) + " nodes together, above the limit of " +
      std::to_string(options.maximumNodeCount) +
      " (MaximumNodeCount, shared by the faces); increase the element size or MaximumNodeCount");
  }
  return meshed;
}

/// The output's quality summary: the smallest scaled Jacobian and the share of quads whose
/// angles all lie within 5° of 90°. Each quad is measured in its face's plane, against the
/// face's normal, by Verdict's definition (ags::QuadScaledJacobian: the smallest corner
/// cross product over its edges' lengths). Verdict's own quad_scaled_jacobian
/// (vtkMeshQuality) takes the normal of the quad itself, so a quad turned over reads as
/// positive there: on bracket_fillet at ElementSize 1 it saw 35 of the 194 quads the
/// smoother left inverted. A planar quad's scaled Jacobian is the smallest sine of its
/// corner angles, so its angles all lie in [85°, 95°] exactly when it is at least sin 85°.
/// Quads between abort checks while the quality is summed.
constexpr std::size_t QualityCellsPerAbortCheck = 65536;

/// Adds the quality summary of the faces' meshes to the field data, a face to a thread on
/// `threads` threads; false when `algorithm` was asked to abort.
bool AddQualitySummary(
  vtkAlgorithm* algorithm, const std::vector<MeshedFace>& meshed, vtkFieldData* fieldData, unsigned threads)
{
  const double orthogonalJacobian = std::sin(vtkMath::RadiansFromDegrees(85.0));
  std::size_t quadCount = 0;
  for (const MeshedFace& face : meshed)
  {
    quadCount += face.mesh.quads.size();
  }
  std::vector<double> minimumOf(meshed.size(), 1.0);
  std::vector<std::size_t> orthogonalOf(meshed.size(), 0);
  std::atomic<bool> stop{ false };
  const std::size_t faceThreads =
    std::min(ags::ThreadCount(threads, quadCount, QualityCellsPerAbortCheck), std::max<std::size_t>(meshed.size(), 1));
  ags::ForEachItem(meshed.size(), faceThreads, [&](std::size_t thread, std::size_t f) {
    const ags::SubmapMesh& mesh = meshed[f].mesh;
    const std::vector<ags::Point2>& n = mesh.nodes;
    for (std::size_t q = 0; q < mesh.quads.size() && !stop.load(); ++q)
    {
      // The calling thread asks (VTK's abort flag is not thread-safe); the others follow.
      if (thread == 0 && q % QualityCellsPerAbortCheck == QualityCellsPerAbortCheck - 1 && algorithm->CheckAbort())
      {
        stop = true;
      }
      const ags::Quad& quad = mesh.quads[q];
      const double jacobian = ags::QuadScaledJacobian(n[quad[0]], n[quad[1]], n[quad[2]], n[quad[3]]);
      minimumOf[f] = std::min(minimumOf[f], jacobian);
      orthogonalOf[f] += jacobian >= orthogonalJacobian ? 1 : 0;
    }
  }, [](std::size_t) {});
  if (stop || algorithm->CheckAbort())
  {
    return false;
  }
  const double minimum = quadCount > 0 ? *std::min_element(minimumOf.begin(), minimumOf.end()) : 0.0;
  const std::size_t orthogonal = std::accumulate(orthogonalOf.begin(), orthogonalOf.end(), std::size_t{ 0 });
  agsvtk::AddFieldValue(fieldData, "MinScaledJacobian", minimum);
  agsvtk::AddFieldValue(fieldData, "OrthogonalQuadPercent",
    quadCount > 0 ? 100.0 * static_cast<double>(orthogonal) / static_cast<double>(quadCount) : 0.0);
  return true;
}

} // namespace

int vtkSubmapTFIMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return agsvtk::RunStage(this, inputVector, outputVector, agsvtk::Needs::Points,
    "the output of the Virtual Face Partitioner", [this](vtkPolyData* input, vtkPolyData* output) { this->MeshPartition(input, output); });
}

void vtkSubmapTFIMesher::MeshPartition(vtkPolyData* input, vtkPolyData* output)
{
  if (std::isnan(this->ElementSize))
  {
    throw ags::InputError("ElementSize is nan: give a positive length, or 0 or less to use the "
                          "input's ElementSize field value");
  }
  ags::SubmapOptions options;
  options.elementSize = this->ElementSize > 0.0
    ? this->ElementSize
    : agsvtk::RequiredFieldValue(input->GetFieldData(), "ElementSize",
        "Virtual Face Partitioner (vtkVirtualFacePartitioner), or set ElementSize");
  options.smoothingThreshold = this->SmoothingThreshold;
  options.smoothingIterations = this->SmoothingIterations;
  options.maximumNodeCount = static_cast<std::size_t>(this->MaximumNodeCount);
  options.verifyInput = this->VerifyPartition;
  if (!(options.elementSize > 0.0) || !std::isfinite(options.elementSize))
  {
    throw ags::InputError("the element size is " + agsvtk::Number(options.elementSize) +
      ": set ElementSize, or give an input with a positive ElementSize field value (the "
      "Virtual Face Partitioner's output)");
  }
  const agsvtk::UserArrays userArrays(input->GetFieldData(), StageThree);
  const std::vector<MeshedFace> meshed =
    MeshFaces(this, input, options, this->OutputBoundaryEdges || userArrays.HasPointArrays());
  WriteMesh(meshed, this->OutputBoundaryEdges, ags::ThreadCount(static_cast<unsigned>(this->NumberOfThreads), meshed.size(), 1), output);
  if (!userArrays.Empty())
  {
    AddUserArrays(meshed, userArrays, output->GetNumberOfLines(), input, output);
  }
  WarnOfInvertedQuads(this, meshed);
  vtkFieldData* fieldData = output->GetFieldData();
  agsvtk::AddFieldValue(fieldData, "ElementSize", options.elementSize);
  if (this->ComputeQuality &&
    !AddQualitySummary(this, meshed, fieldData, static_cast<unsigned>(this->NumberOfThreads)))
  {
    output->Initialize(); // aborted: an empty output, as from the stages before
  }
}

void vtkSubmapTFIMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "SmoothingThreshold: " << this->SmoothingThreshold << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "MaximumNodeCount: " << this->MaximumNodeCount << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ComputeQuality: " << (this->ComputeQuality ? "On" : "Off") << "\n";
  os << indent << "OutputBoundaryEdges: " << (this->OutputBoundaryEdges ? "On" : "Off") << "\n";
  os << indent << "VerifyPartition: " << (this->VerifyPartition ? "On" : "Off") << "\n";
}
