// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSubmapTFIMesher.h"

#include "AgsVtkHelpers.h"
#include "Core/Faces.h"
#include "Core/InputBoundary.h"
#include "Core/InputError.h"
#include "Core/SubmapMesher.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMeshQuality.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuad.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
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

vtkDataArray* RequiredArray(vtkFieldData* data, const char* name, const char* where)
{
  vtkDataArray* array = data->GetArray(name);
  if (!array)
  {
    throw ags::InputError(std::string("the input has no ") + name + " " + where +
      " array: give the output of the Virtual Face Partitioner");
  }
  return array;
}

std::vector<PartitionFace> ReadPartition(vtkPolyData* input)
{
  vtkDataArray* faceIds = RequiredArray(input->GetCellData(), "FaceId", "cell");
  vtkDataArray* virtualFaceIds = RequiredArray(input->GetCellData(), "VirtualFaceId", "cell");
  RequiredArray(input->GetPointData(), "VertexKind", "point");
  for (vtkDataArray* array : { faceIds, virtualFaceIds })
  {
    if (array->GetNumberOfTuples() != input->GetNumberOfCells())
    {
      throw ags::InputError(std::string("the ") + array->GetName() + " cell array has " +
        std::to_string(array->GetNumberOfTuples()) + " values for " +
        std::to_string(input->GetNumberOfCells()) + " cells");
    }
  }
  if (input->GetPointData()->GetArray("VertexKind")->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    throw ags::InputError("the VertexKind point array does not have one value per point");
  }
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
    const long long faceId = static_cast<long long>(faceIds->GetTuple1(cellId));
    const auto inserted = faceIndex.emplace(faceId, faces.size());
    if (inserted.second)
    {
      faces.emplace_back();
      faces.back().faceId = faceId;
    }
    PartitionFace& face = faces[inserted.first->second];
    face.parts.emplace_back(ids, ids + size);
    face.partCells.push_back(cellId);
    face.virtualFaceIds.push_back(static_cast<vtkIdType>(virtualFaceIds->GetTuple1(cellId)));
  }
  if (faces.empty())
  {
    throw ags::InputError("the input has no polygons: give the output of the Virtual Face Partitioner");
  }
  return faces;
}

/// The frame of a face's plane, from its largest virtual face (counter-clockwise around
/// the face normal, as stage 3 outputs them).
ags::PlaneFrame FrameOfFace(const PartitionFace& face, const agsvtk::PointReader& pointOf)
{
  ags::PlaneFrame frame;
  double largest = -1.0;
  for (std::size_t p = 0; p < face.parts.size(); ++p)
  {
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
  return frame;
}

/// Stage 1's record of the input loops, passed on by stages 2 and 3; null when the input
/// carries none (boundary nodes then go on stage 1's chords).
std::unique_ptr<ags::InputBoundary> ReadInputBoundary(vtkFieldData* fields)
{
  vtkDataArray* points = fields->GetArray("InputLoopPoints");
  if (!points)
  {
    return nullptr;
  }
  vtkDataArray* offsets = RequiredArray(fields, "InputLoopOffsets", "field");
  vtkDataArray* sizes = RequiredArray(fields, "InputSegmentTargetSize", "field");
  vtkDataArray* edges = RequiredArray(fields, "InputSegmentEdgeId", "field");
  vtkDataArray* frozen = RequiredArray(fields, "InputSegmentFrozenCount", "field");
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
      loops[l].targetSize.push_back(sizes->GetTuple1(k));
      loops[l].edgeId.push_back(static_cast<long long>(edges->GetTuple1(k)));
      loops[l].frozenCount.push_back(static_cast<int>(frozen->GetTuple1(k)));
    }
  }
  return std::make_unique<ags::InputBoundary>(std::move(loops));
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

  /// Records point p's place on the boundary (loop < 0: none).
  void Add(long long loop, double parameter)
  {
    const bool on = this->Boundary && loop >= 0 &&
      static_cast<std::size_t>(loop) < this->Boundary->LoopCount() && parameter >= 0.0;
    this->Loop.push_back(on ? loop : -1);
    this->Parameter.push_back(on ? parameter : -1.0);
  }
  bool OnBoundary(std::size_t p) const { return p < this->Loop.size() && this->Loop[p] >= 0; }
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

/// The output's quality summary: by Verdict (vtkMeshQuality's per-cell functions, on one
/// reused quad rather than three passes of the filter), the smallest scaled Jacobian and
/// the share of quads whose angles are all within 5° of 90°.
void AddQualitySummary(vtkPolyData* mesh, vtkFieldData* fieldData)
{
  vtkNew<vtkQuad> quad;
  vtkPoints* corners = quad->GetPoints();
  const agsvtk::PointReader pointOf(mesh->GetPoints());
  const vtkIdType* connectivity =
    vtkIdTypeArray::FastDownCast(mesh->GetPolys()->GetConnectivityArray())->GetPointer(0);
  const vtkIdType cells = mesh->GetNumberOfPolys();
  double minimum = cells > 0 ? 1.0 : 0.0;
  vtkIdType orthogonal = 0;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    for (vtkIdType k = 0; k < 4; ++k)
    {
      const ags::Vec3 p = pointOf(connectivity[4 * c + k]);
      corners->SetPoint(k, p.x, p.y, p.z);
    }
    minimum = std::min(minimum, vtkMeshQuality::QuadScaledJacobian(quad));
    if (vtkMeshQuality::QuadMinAngle(quad) >= 85.0 && vtkMeshQuality::QuadMaxAngle(quad) <= 95.0)
    {
      ++orthogonal;
    }
  }
  agsvtk::AddFieldValue(fieldData, "MinScaledJacobian", minimum);
  agsvtk::AddFieldValue(fieldData, "OrthogonalQuadPercent",
    cells > 0 ? 100.0 * static_cast<double>(orthogonal) / static_cast<double>(cells) : 0.0);
}

} // namespace

int vtkSubmapTFIMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input is empty: give the output of the Virtual Face Partitioner.");
    return 1;
  }
  ags::SubmapOptions options;
  options.elementSize = this->ElementSize > 0.0
    ? this->ElementSize
    : agsvtk::FieldValue(input->GetFieldData(), "ElementSize", 0.0);
  options.smoothingThreshold = this->SmoothingThreshold;
  options.smoothingIterations = this->SmoothingIterations;

  const agsvtk::PointReader pointOf(input->GetPoints());
  std::vector<double> coordinates;
  std::vector<vtkIdType> quadIds;
  std::vector<vtkIdType> cellVirtualFaceId;
  std::vector<vtkIdType> cellFaceId;
  std::vector<unsigned char> cellSmoothed;
  std::vector<unsigned char> pointOnBoundary;
  std::vector<unsigned char> pointKind;
  std::vector<vtkIdType> edgeEnds;
  std::vector<double> edgeLength;
  std::vector<double> edgeTarget;
  std::vector<vtkIdType> edgeCount;
  std::size_t components = 0;
  std::size_t mapFaces = 0;
  std::size_t primitiveFaces = 0;
  try
  {
    if (!(options.elementSize > 0.0) || !std::isfinite(options.elementSize))
    {
      throw ags::InputError("no element size: set ElementSize, or give an input with an "
                            "ElementSize field value (the Virtual Face Partitioner's output)");
    }
    const std::vector<PartitionFace> faces = ReadPartition(input);
    vtkDataArray* kinds = input->GetPointData()->GetArray("VertexKind");
    const std::unique_ptr<ags::InputBoundary> boundary = ReadInputBoundary(input->GetFieldData());
    vtkDataArray* parameters = input->GetPointData()->GetArray("BoundaryParameter");
    vtkDataArray* loopIds = input->GetPointData()->GetArray("LoopId");
    if (boundary && (!parameters || !loopIds))
    {
      throw ags::InputError("the input has InputLoopPoints but no BoundaryParameter and LoopId "
                            "point arrays: give the output of the Virtual Face Partitioner");
    }
    if (!boundary)
    {
      vtkWarningMacro("The input carries no InputLoopPoints: boundary nodes are placed on the "
                      "stage-1 chords, not on the input boundary.");
    }
    constexpr std::size_t NoLocal = static_cast<std::size_t>(-1);
    std::vector<std::size_t> localOf(static_cast<std::size_t>(input->GetNumberOfPoints()), NoLocal);
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const PartitionFace& face = faces[f];
      const ags::PlaneFrame frame = FrameOfFace(face, pointOf);
      std::vector<vtkIdType> global;
      std::vector<ags::Point2> planar;
      std::vector<bool> isVertex;
      BoundaryPlacement onInput(boundary.get(), frame, options.elementSize);
      std::vector<std::vector<std::size_t>> cycles(face.parts.size());
      for (std::size_t p = 0; p < face.parts.size(); ++p)
      {
        for (vtkIdType id : face.parts[p])
        {
          std::size_t& local = localOf[static_cast<std::size_t>(id)];
          if (local == NoLocal)
          {
            local = global.size();
            global.push_back(id);
            onInput.Add(boundary ? static_cast<long long>(loopIds->GetTuple1(id)) : -1,
              boundary ? parameters->GetTuple1(id) : -1.0);
            planar.push_back(frame.ToPlane(onInput.OnBoundary(local) ? onInput.Position(local) : pointOf(id)));
            isVertex.push_back(kinds->GetTuple1(id) != 0.0);
          }
          cycles[p].push_back(local);
        }
      }
      for (vtkIdType id : global)
      {
        localOf[static_cast<std::size_t>(id)] = NoLocal; // for the next face
      }
      const ags::ItemNamer faceName = [&face](std::size_t p) {
        return "virtual face " + std::to_string(face.virtualFaceIds[p]) + " (input cell " +
          std::to_string(face.partCells[p]) + ")";
      };
      const ags::ItemNamer pointName = [&global](std::size_t p) {
        return "input point " + std::to_string(global[p]);
      };
      auto progress = [this, f, &faces](double fraction) {
        this->UpdateProgress((static_cast<double>(f) + fraction) / static_cast<double>(faces.size()));
        return !this->CheckAbort();
      };
      ags::EdgeDescriber describe;
      if (boundary)
      {
        describe = [&](const std::vector<std::size_t>& chain, const std::vector<ags::Point2>& positions,
                     bool onBoundary) { return onInput.Describe(chain, positions, onBoundary, pointName); };
      }
      const ags::SubmapMesh mesh =
        ags::MeshSubmap(planar, isVertex, cycles, options, describe, faceName, pointName, progress);

      const vtkIdType firstPoint = static_cast<vtkIdType>(pointKind.size());
      for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
      {
        // Stage 1–3 vertices keep their coordinates exactly (on the input boundary where
        // they stand for a point of it).
        const long long source = mesh.sourcePoint[n];
        const auto local = static_cast<std::size_t>(source);
        const ags::Vec3 p = source < 0 ? frame.ToSpace(mesh.nodes[n])
          : onInput.OnBoundary(local)   ? onInput.Position(local)
                                        : pointOf(global[local]);
        coordinates.insert(coordinates.end(), { p.x, p.y, p.z });
        pointOnBoundary.push_back(mesh.onBoundary[n]);
        pointKind.push_back(source >= 0
            ? static_cast<unsigned char>(kinds->GetTuple1(global[static_cast<std::size_t>(source)]))
            : 0);
      }
      for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      {
        for (std::size_t node : mesh.quads[q])
        {
          quadIds.push_back(firstPoint + static_cast<vtkIdType>(node));
        }
        cellVirtualFaceId.push_back(face.virtualFaceIds[mesh.quadFace[q]]);
        cellFaceId.push_back(face.faceId);
        cellSmoothed.push_back(mesh.smoothed[q]);
      }
      for (const ags::SubmapEdgeCount& edge : mesh.edges)
      {
        edgeEnds.push_back(firstPoint + static_cast<vtkIdType>(edge.startNode));
        edgeEnds.push_back(firstPoint + static_cast<vtkIdType>(edge.endNode));
        edgeLength.push_back(edge.length);
        edgeTarget.push_back(edge.target);
        edgeCount.push_back(edge.count);
      }
      components += mesh.componentCount;
      for (ags::PatchType type : mesh.faceTypes)
      {
        ++(type == ags::PatchType::Map ? mapFaces : primitiveFaces);
      }
    }
  }
  catch (const ags::InputError& error)
  {
    vtkErrorMacro("" << error.what() << ".");
    return 1;
  }
  catch (const ags::Aborted&)
  {
    return 1;
  }

  vtkNew<vtkPoints> points;
  points->SetData(agsvtk::ArrayOf<vtkDoubleArray>(nullptr, coordinates, 3));
  output->SetPoints(points);
  const std::size_t quadCount = cellFaceId.size();
  std::vector<vtkIdType> offsets(quadCount + 1);
  for (std::size_t q = 0; q <= quadCount; ++q)
  {
    offsets[q] = static_cast<vtkIdType>(4 * q);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(agsvtk::ArrayOf<vtkIdTypeArray>(nullptr, offsets),
    agsvtk::ArrayOf<vtkIdTypeArray>(nullptr, quadIds));
  output->SetPolys(polys);
  vtkCellData* cellData = output->GetCellData();
  cellData->SetScalars(agsvtk::ArrayOf<vtkIdTypeArray>("VirtualFaceId", cellVirtualFaceId));
  cellData->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("FaceId", cellFaceId));
  cellData->AddArray(agsvtk::ArrayOf<vtkUnsignedCharArray>("Smoothed", cellSmoothed));
  vtkPointData* pointData = output->GetPointData();
  pointData->AddArray(agsvtk::ArrayOf<vtkUnsignedCharArray>("OnBoundary", pointOnBoundary));
  pointData->AddArray(agsvtk::ArrayOf<vtkUnsignedCharArray>("VertexKind", pointKind));

  // Interior nodes with other than four cells: in a conforming quad mesh an interior
  // node has as many edges as cells.
  std::vector<int> cellsAtPoint(pointKind.size(), 0);
  for (vtkIdType id : quadIds)
  {
    ++cellsAtPoint[static_cast<std::size_t>(id)];
  }
  std::size_t interior = 0;
  std::size_t irregular = 0;
  for (std::size_t p = 0; p < cellsAtPoint.size(); ++p)
  {
    if (!pointOnBoundary[p])
    {
      ++interior;
      irregular += cellsAtPoint[p] != 4 ? 1 : 0;
    }
  }
  vtkFieldData* fieldData = output->GetFieldData();
  agsvtk::AddFieldValue(fieldData, "ElementSize", options.elementSize);
  fieldData->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("IntervalEdgeEnds", edgeEnds, 2));
  fieldData->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("IntervalCount", edgeCount));
  fieldData->AddArray(agsvtk::ArrayOf<vtkDoubleArray>("IntervalTarget", edgeTarget));
  fieldData->AddArray(agsvtk::ArrayOf<vtkDoubleArray>("IntervalEdgeLength", edgeLength));
  agsvtk::AddFieldValue(fieldData, "IntervalComponentCount", static_cast<double>(components));
  agsvtk::AddFieldValue(fieldData, "QuadCount", static_cast<double>(quadCount));
  agsvtk::AddFieldValue(fieldData, "SmoothedCellCount",
    static_cast<double>(std::count(cellSmoothed.begin(), cellSmoothed.end(), 1)));
  agsvtk::AddFieldValue(fieldData, "MapFaceCount", static_cast<double>(mapFaces));
  agsvtk::AddFieldValue(fieldData, "PrimitiveFaceCount", static_cast<double>(primitiveFaces));
  agsvtk::AddFieldValue(fieldData, "IrregularNodeCount", static_cast<double>(irregular));
  agsvtk::AddFieldValue(fieldData, "IrregularNodePercent",
    interior > 0 ? 100.0 * static_cast<double>(irregular) / static_cast<double>(interior) : 0.0);
  if (this->ComputeQuality)
  {
    AddQualitySummary(output, fieldData);
  }
  return 1;
}

void vtkSubmapTFIMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "SmoothingThreshold: " << this->SmoothingThreshold << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "ComputeQuality: " << (this->ComputeQuality ? "On" : "Off") << "\n";
}
