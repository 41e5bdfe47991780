// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkNotchDiagramBuilder.h"

#include "AgsVtkHelpers.h"
#include "Core/Faces.h"
#include "Core/InputError.h"
#include "Core/JoinedLoop.h"
#include "Core/NotchDiagram.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkNotchDiagramBuilder);

namespace
{

constexpr unsigned char BoundaryEdge = 0;
constexpr unsigned char SplitLineEdge = 1;
constexpr unsigned char BridgeEdge = 2;
constexpr unsigned char CandidateEdge = 3;
constexpr unsigned char JoinedLoopEdge = 4;

/// A stage-1 face read back: the core's MarkedFace plus what the output needs.
struct InputFace
{
  ags::MarkedFace face;
  std::vector<vtkIdType> loopIds; ///< LoopId of each of face.loops
  std::vector<bool> frozen;       ///< per loop, from the `Frozen` cell data
};

vtkDataArray* RequiredPointArray(vtkPolyData* input, const char* name)
{
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  if (!array)
  {
    throw ags::InputError(std::string("the input has no point array ") + name +
      ": give the output of the Concavity Marker (vtkConcavityMarker)");
  }
  if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    throw ags::InputError(std::string("the point array ") + name + " has " +
      std::to_string(array->GetNumberOfTuples()) + " values for " +
      std::to_string(input->GetNumberOfPoints()) + " points");
  }
  return array;
}

template <typename Container>
void MoveToFront(Container& items, std::size_t index)
{
  std::rotate(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(index),
    items.begin() + static_cast<std::ptrdiff_t>(index) + 1);
}

/// Reads the closed polylines of a stage-1 output back into faces.
std::vector<InputFace> ReadFaces(vtkPolyData* input)
{
  vtkDataArray* kinds = RequiredPointArray(input, "VertexKind");
  vtkDataArray* angles = RequiredPointArray(input, "InteriorAngle");
  vtkDataArray* loopIds = RequiredPointArray(input, "LoopId");
  vtkDataArray* faceIds = RequiredPointArray(input, "FaceId");
  vtkDataArray* frozen = input->GetCellData()->GetArray("Frozen");
  if (frozen && frozen->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    throw ags::InputError("the cell array Frozen has " + std::to_string(frozen->GetNumberOfTuples()) +
      " values for " + std::to_string(input->GetNumberOfCells()) + " cells");
  }
  if (input->GetNumberOfLines() == 0)
  {
    throw ags::InputError("the input has no loops (line cells): give the output of the "
                          "Concavity Marker (vtkConcavityMarker)");
  }
  const agsvtk::PointReader pointOf(input->GetPoints());
  std::map<long long, std::size_t> faceIndex;
  std::vector<InputFace> faces;
  std::vector<std::vector<ags::InputLoop>> spacePoints; // per face, per loop

  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    const vtkIdType cellId = input->GetNumberOfVerts() + it->GetCurrentCellId();
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    agsvtk::CheckPointIds(cellId, size, ids, input->GetNumberOfPoints());
    if (size < 4 || ids[0] != ids[size - 1])
    {
      throw ags::InputError("input cell " + std::to_string(cellId) +
        " is not a closed loop of the Concavity Marker's output (its last point must repeat "
        "its first)");
    }
    const long long faceId = static_cast<long long>(faceIds->GetTuple1(ids[0]));
    auto inserted = faceIndex.emplace(faceId, faces.size());
    if (inserted.second)
    {
      faces.emplace_back();
      faces.back().face.faceId = faceId;
      spacePoints.emplace_back();
    }
    InputFace& face = faces[inserted.first->second];
    ags::MarkedLoop loop;
    loop.inputLoop = static_cast<std::size_t>(loopIds->GetTuple1(ids[0]));
    std::vector<ags::Vec3> loopPoints;
    for (vtkIdType i = 0; i + 1 < size; ++i)
    {
      const double kind = kinds->GetTuple1(ids[i]);
      if (!(kind >= 0 && kind <= 6))
      {
        throw ags::InputError("point " + std::to_string(ids[i]) + " has VertexKind " +
          std::to_string(kind) + ", not one of 0..6");
      }
      ags::BoundaryNode node;
      node.kind = static_cast<ags::VertexKind>(static_cast<int>(kind));
      node.interiorAngle = angles->GetTuple1(ids[i]);
      loop.nodes.push_back(node);
      loopPoints.push_back(pointOf(ids[i]));
    }
    face.face.loops.push_back(std::move(loop));
    face.loopIds.push_back(static_cast<vtkIdType>(loopIds->GetTuple1(ids[0])));
    face.frozen.push_back(frozen && frozen->GetTuple1(cellId) != 0.0);
    spacePoints[inserted.first->second].push_back({ std::move(loopPoints), -1, -1 });
  }

  // The frame comes from the face's largest loop, its outer loop; holes must run clockwise.
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    InputFace& face = faces[f];
    std::size_t outer = 0;
    double outerArea = -1.0;
    std::vector<ags::Point2> planar;
    for (std::size_t l = 0; l < spacePoints[f].size(); ++l)
    {
      const ags::PlaneFrame frame = ags::FrameOfLoop(spacePoints[f][l]);
      planar.clear();
      for (const ags::Vec3& p : spacePoints[f][l].points)
      {
        planar.push_back(frame.ToPlane(p));
      }
      const double area = std::fabs(ags::TwiceSignedArea(planar));
      if (area > outerArea)
      {
        outer = l;
        outerArea = area;
        face.face.frame = frame;
      }
    }
    MoveToFront(face.face.loops, outer);
    MoveToFront(face.loopIds, outer);
    MoveToFront(face.frozen, outer);
    MoveToFront(spacePoints[f], outer);
    for (std::size_t l = 0; l < face.face.loops.size(); ++l)
    {
      ags::MarkedLoop& loop = face.face.loops[l];
      std::vector<ags::Point2> planar;
      for (std::size_t i = 0; i < loop.nodes.size(); ++i)
      {
        loop.nodes[i].position = face.face.frame.ToPlane(spacePoints[f][l].points[i]);
        planar.push_back(loop.nodes[i].position);
      }
      loop.isHole = l > 0;
      if ((ags::TwiceSignedArea(planar) > 0.0) == loop.isHole)
      {
        throw ags::InputError("loop " + std::to_string(face.loopIds[l]) + " of face " +
          std::to_string(face.face.faceId) + (loop.isHole ? " is a hole but runs counter-clockwise"
                                                          : " runs clockwise") +
          ": the input does not look like the Concavity Marker's output");
      }
    }
  }
  return faces;
}

} // namespace

void vtkNotchDiagramBuilder::AddFrozenEdge(vtkIdType loopId, vtkIdType edge)
{
  this->FrozenEdges.emplace_back(loopId, edge);
  this->Modified();
}

void vtkNotchDiagramBuilder::RemoveAllFrozenEdges()
{
  if (!this->FrozenEdges.empty())
  {
    this->FrozenEdges.clear();
    this->Modified();
  }
}

int vtkNotchDiagramBuilder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input is empty: give the output of the Concavity Marker.");
    return 1;
  }
  vtkFieldData* inputFields = input->GetFieldData();
  ags::NotchDiagramOptions options;
  options.elementSize = agsvtk::FieldValue(inputFields, "ElementSize", -1.0);
  options.splitAngleTolerance = this->SplitAngleTolerance;
  options.angleWeight = this->AngleWeight;
  options.lengthWeight = this->LengthWeight;
  options.minEdgeEndDistance = this->MinEdgeEndDistance;
  options.type = static_cast<ags::DiagramType>(this->DiagramType);
  options.keepCandidates = this->ShowCandidates;
  options.smoothHoleSplits = this->SmoothHoleSplits;
  options.threads = static_cast<unsigned>(this->NumberOfThreads);

  std::vector<InputFace> faces;
  std::vector<ags::NotchDiagram> diagrams;
  try
  {
    if (!(options.elementSize > 0.0))
    {
      throw ags::InputError("the input has no positive ElementSize field value: give the output "
                            "of the Concavity Marker");
    }
    faces = ReadFaces(input);
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      std::vector<ags::FrozenEdge> frozenEdges;
      for (const auto& frozen : this->FrozenEdges)
      {
        const auto& ids = faces[f].loopIds;
        const auto at = std::find(ids.begin(), ids.end(), frozen.first);
        if (at != ids.end())
        {
          frozenEdges.push_back({ static_cast<std::size_t>(at - ids.begin()),
            static_cast<std::size_t>(frozen.second) });
        }
      }
      diagrams.push_back(
        ags::BuildNotchDiagram(faces[f].face, options, faces[f].frozen, frozenEdges));
      this->UpdateProgress(static_cast<double>(f + 1) / static_cast<double>(faces.size()));
      if (this->CheckAbort())
      {
        return 1;
      }
    }
  }
  catch (const ags::InputError& error)
  {
    vtkErrorMacro("" << error.what() << ".");
    return 1;
  }

  // Points: every loop's nodes with the pair vertices inserted in order. Points, cells and
  // their data are gathered in vectors and copied into VTK arrays at the end: one
  // InsertNext call per value cost as much as reading the input.
  std::vector<double> coordinates;
  std::vector<unsigned char> kinds;
  std::vector<double> angles;
  std::vector<vtkIdType> pointLoopIds;
  std::vector<vtkIdType> pointFaceIds;
  struct LineCell
  {
    std::vector<vtkIdType> ids;
    unsigned char kind;
    double factor;
    vtkIdType loopId;
    vtkIdType faceId;
  };
  std::vector<LineCell> lineCells;
  // The face's cells from `faceCells` on: its loops, split lines, then bridges.
  auto joinedLoopCell = [&](const ags::NotchDiagram& diagram, std::size_t faceCells, vtkIdType faceId) {
    const std::size_t loopCount = diagram.face.loops.size();
    std::vector<std::vector<std::size_t>> loops;
    for (std::size_t l = 0; l < loopCount; ++l)
    {
      const auto& ids = lineCells[faceCells + l].ids;
      loops.emplace_back(ids.begin(), ids.end() - 1);
    }
    std::vector<ags::LoopJoin> joins;
    auto join = [&](const ags::SplitLine& line, std::size_t cell) {
      const auto& ids = lineCells[cell].ids;
      joins.push_back({ line.from.loop, line.to.loop, { ids.begin(), ids.end() } });
    };
    for (std::size_t i = 0; i < diagram.splitLines.size(); ++i)
    {
      const ags::SplitLine& line = diagram.splitLines[i];
      if (line.endsOnLine == ags::SplitLine::NoLine && line.from.loop != line.to.loop)
      {
        join(line, faceCells + loopCount + i);
      }
    }
    for (std::size_t i = 0; i < diagram.bridges.size(); ++i)
    {
      join(diagram.bridges[i], faceCells + loopCount + diagram.splitLines.size() + i);
    }
    const std::vector<std::size_t> joined = ags::JoinedLoop(loops, joins);
    return LineCell{ { joined.begin(), joined.end() }, JoinedLoopEdge, 0.0, -1, faceId };
  };
  std::size_t splitLineCount = 0;
  std::size_t bridgeCount = 0;
  std::size_t partCount = 0;
  std::size_t reflexCount = 0;

  auto addPoint = [&](const ags::PlaneFrame& frame, ags::Point2 p, ags::VertexKind k,
                    double a, vtkIdType loopId, vtkIdType faceId) {
    const ags::Vec3 q = frame.ToSpace(p);
    coordinates.insert(coordinates.end(), { q.x, q.y, q.z });
    kinds.push_back(static_cast<unsigned char>(k));
    angles.push_back(a);
    pointLoopIds.push_back(loopId);
    pointFaceIds.push_back(faceId);
    return static_cast<vtkIdType>(kinds.size() - 1);
  };

  if (this->ShowJoinedLoop && this->DiagramType != NOTCH)
  {
    vtkWarningMacro("ShowJoinedLoop applies to the notch diagram only: the dent and "
                    "rectangle diagrams join holes through chains of lines.");
  }
  // Reserved for the nodes and one new point per line: growing step by step would copy, and
  // fresh pages are costly (page faults).
  std::size_t pointEstimate = 0;
  std::size_t lineEstimate = 0;
  for (const ags::NotchDiagram& diagram : diagrams)
  {
    for (const ags::MarkedLoop& loop : diagram.face.loops)
    {
      pointEstimate += loop.nodes.size();
    }
    const std::size_t lines = diagram.splitLines.size() + diagram.bridges.size() + diagram.candidates.size();
    pointEstimate += lines;
    lineEstimate += diagram.face.loops.size() + lines;
  }
  coordinates.reserve(3 * pointEstimate);
  kinds.reserve(pointEstimate);
  angles.reserve(pointEstimate);
  pointLoopIds.reserve(pointEstimate);
  pointFaceIds.reserve(pointEstimate);
  lineCells.reserve(lineEstimate + faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const std::size_t faceCells = lineCells.size();
    const ags::NotchDiagram& diagram = diagrams[f];
    const ags::MarkedFace& face = diagram.face; // with its smooth holes split
    splitLineCount += diagram.splitLines.size();
    bridgeCount += diagram.bridges.size();
    std::vector<std::vector<bool>> bridgeEnd(face.loops.size());
    for (std::size_t l = 0; l < face.loops.size(); ++l)
    {
      bridgeEnd[l].assign(face.loops[l].nodes.size(), false);
    }
    for (const ags::SplitLine& bridge : diagram.bridges)
    {
      bridgeEnd[bridge.from.loop][bridge.from.node] = true;
      bridgeEnd[bridge.to.loop][bridge.to.node] = true;
    }
    partCount += diagram.partCount;
    reflexCount += diagram.reflexCount;
    // Pair vertices by loop, in loop order (node, then t): inside a segment (t > 0) they
    // become new points.
    using Place = std::pair<std::size_t, double>;
    std::vector<std::vector<std::pair<Place, vtkIdType>>> placeIds(face.loops.size());
    std::vector<std::vector<vtkIdType>> nodeIds(face.loops.size());
    for (const ags::SplitLine& line : diagram.splitLines)
    {
      if (line.endsOnLine == ags::SplitLine::NoLine)
      {
        placeIds[line.to.loop].push_back({ { line.to.node, line.to.t }, -1 });
      }
    }
    for (auto& places : placeIds)
    {
      std::sort(places.begin(), places.end());
      places.erase(std::unique(places.begin(), places.end(),
                     [](const auto& a, const auto& b) { return a.first == b.first; }),
        places.end());
    }
    for (std::size_t l = 0; l < face.loops.size(); ++l)
    {
      const ags::MarkedLoop& loop = face.loops[l];
      const vtkIdType loopId = faces[f].loopIds[l];
      LineCell cell{ {}, BoundaryEdge, 0.0, loopId, face.faceId };
      auto place = placeIds[l].begin();
      for (std::size_t i = 0; i < loop.nodes.size(); ++i)
      {
        const ags::BoundaryNode& node = loop.nodes[i];
        ags::VertexKind nodeKind = bridgeEnd[l][i] ? ags::VertexKind::Bridge : node.kind;
        if (place != placeIds[l].end() && place->first == std::make_pair(i, 0.0))
        {
          if (nodeKind == ags::VertexKind::Boundary)
          {
            nodeKind = ags::VertexKind::Pair;
          }
          ++place;
        }
        cell.ids.push_back(
          addPoint(face.frame, node.position, nodeKind, node.interiorAngle, loopId, face.faceId));
        nodeIds[l].push_back(cell.ids.back());
        for (; place != placeIds[l].end() && place->first.first == i; ++place)
        {
          const ags::Point2 a = node.position;
          const ags::Point2 b = loop.nodes[(i + 1) % loop.nodes.size()].position;
          place->second = addPoint(face.frame, a + place->first.second * (b - a),
            ags::VertexKind::Pair, 180.0, loopId, face.faceId);
          cell.ids.push_back(place->second);
        }
      }
      cell.ids.push_back(cell.ids.front());
      lineCells.push_back(std::move(cell));
    }
    auto idOf = [&](const ags::LoopPlace& p) {
      if (!(p.t > 0.0))
      {
        return nodeIds[p.loop][p.node];
      }
      const auto& places = placeIds[p.loop];
      const Place key{ p.node, p.t };
      return std::lower_bound(places.begin(), places.end(), key,
        [](const auto& entry, const Place& k) { return entry.first < k; })->second;
    };
    // Dent lines may end on an earlier line: an interior vertex (VertexKind 5) that the
    // earlier line passes through, in order from its start.
    const std::size_t firstLine = lineCells.size();
    std::vector<std::vector<std::pair<double, vtkIdType>>> interior(diagram.splitLines.size());
    for (const ags::SplitLine& line : diagram.splitLines)
    {
      vtkIdType to = -1;
      if (line.endsOnLine != ags::SplitLine::NoLine)
      {
        const ags::SplitLine& hit = diagram.splitLines[line.endsOnLine];
        const double along = ags::Length(line.end - hit.start);
        // Lines that end on the same point of a line from either side share its vertex.
        auto& onHit = interior[line.endsOnLine];
        const auto same = std::find_if(onHit.begin(), onHit.end(), [&](const auto& other) {
          return std::fabs(other.first - along) <= 1e-9 * options.elementSize;
        });
        if (same != onHit.end())
        {
          to = same->second;
        }
        else
        {
          to = addPoint(face.frame, line.end, ags::VertexKind::Interior, 360.0, -1, face.faceId);
          onHit.emplace_back(along, to);
        }
      }
      else
      {
        to = idOf(line.to);
      }
      lineCells.push_back({ { idOf(line.from), to }, SplitLineEdge, line.factor, -1, face.faceId });
    }
    for (std::size_t i = 0; i < interior.size(); ++i)
    {
      std::sort(interior[i].begin(), interior[i].end());
      std::vector<vtkIdType>& ids = lineCells[firstLine + i].ids;
      for (const auto& along : interior[i])
      {
        ids.insert(ids.end() - 1, along.second);
      }
    }
    // Bridges are discretized at ElementSize (paper 5.5): their inner nodes are plain
    // boundary nodes of the joined loop.
    for (const ags::SplitLine& bridge : diagram.bridges)
    {
      LineCell cell{ { idOf(bridge.from) }, BridgeEdge, bridge.factor, -1, face.faceId };
      const auto steps = static_cast<int>(
        std::ceil(ags::Length(bridge.end - bridge.start) / options.elementSize - 1e-9));
      for (int k = 1; k < steps; ++k)
      {
        const double t = static_cast<double>(k) / steps;
        cell.ids.push_back(addPoint(face.frame, bridge.start + t * (bridge.end - bridge.start),
          ags::VertexKind::Boundary, 180.0, -1, face.faceId));
      }
      cell.ids.push_back(idOf(bridge.to));
      lineCells.push_back(std::move(cell));
    }
    for (const ags::SplitLine& candidate : diagram.candidates)
    {
      const vtkIdType to = addPoint(face.frame, candidate.end, ags::VertexKind::Boundary, 180.0,
        faces[f].loopIds[candidate.to.loop], face.faceId);
      lineCells.push_back(
        { { idOf(candidate.from), to }, CandidateEdge, candidate.factor, -1, face.faceId });
    }
    if (this->ShowJoinedLoop && this->DiagramType == NOTCH)
    {
      try
      {
        lineCells.push_back(joinedLoopCell(diagram, faceCells, face.faceId));
      }
      catch (const ags::InputError& error)
      {
        vtkErrorMacro("face " << face.faceId << ": " << error.what() << ".");
        return 1;
      }
    }
  }

  // Vertex cells on the marked points, then the line cells.
  const std::size_t vertCount = static_cast<std::size_t>(std::count_if(kinds.begin(), kinds.end(),
    [](unsigned char k) { return k != static_cast<unsigned char>(ags::VertexKind::Boundary); }));
  std::vector<vtkIdType> vertIds;
  vertIds.reserve(vertCount);
  std::vector<unsigned char> edgeKinds;
  std::vector<double> factors;
  std::vector<vtkIdType> cellLoopIds;
  std::vector<vtkIdType> cellFaceIds;
  const std::size_t cellCount = vertCount + lineCells.size();
  edgeKinds.reserve(cellCount);
  factors.reserve(cellCount);
  cellLoopIds.reserve(cellCount);
  cellFaceIds.reserve(cellCount);
  for (std::size_t id = 0; id < kinds.size(); ++id)
  {
    if (kinds[id] != static_cast<unsigned char>(ags::VertexKind::Boundary))
    {
      vertIds.push_back(static_cast<vtkIdType>(id));
      edgeKinds.push_back(BoundaryEdge);
      factors.push_back(0.0);
      cellLoopIds.push_back(pointLoopIds[id]);
      cellFaceIds.push_back(pointFaceIds[id]);
    }
  }
  std::vector<vtkIdType> vertOffsets(vertIds.size() + 1);
  std::iota(vertOffsets.begin(), vertOffsets.end(), vtkIdType{ 0 });
  std::vector<vtkIdType> lineOffsets{ 0 };
  lineOffsets.reserve(lineCells.size() + 1);
  std::vector<vtkIdType> lineIds;
  std::size_t lineIdCount = 0;
  for (const LineCell& cell : lineCells)
  {
    lineIdCount += cell.ids.size();
  }
  lineIds.reserve(lineIdCount);
  for (const LineCell& cell : lineCells)
  {
    lineIds.insert(lineIds.end(), cell.ids.begin(), cell.ids.end());
    lineOffsets.push_back(static_cast<vtkIdType>(lineIds.size()));
    edgeKinds.push_back(cell.kind);
    factors.push_back(cell.factor);
    cellLoopIds.push_back(cell.loopId);
    cellFaceIds.push_back(cell.faceId);
  }

  vtkNew<vtkPoints> points;
  points->SetData(agsvtk::ArrayOf<vtkDoubleArray>(nullptr, coordinates, 3));
  output->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  verts->SetData(agsvtk::ArrayOf<vtkIdTypeArray>(nullptr, vertOffsets),
    agsvtk::ArrayOf<vtkIdTypeArray>(nullptr, vertIds));
  output->SetVerts(verts);
  vtkNew<vtkCellArray> lines;
  lines->SetData(agsvtk::ArrayOf<vtkIdTypeArray>(nullptr, lineOffsets),
    agsvtk::ArrayOf<vtkIdTypeArray>(nullptr, lineIds));
  output->SetLines(lines);
  output->GetPointData()->AddArray(agsvtk::ArrayOf<vtkUnsignedCharArray>("VertexKind", kinds));
  output->GetPointData()->AddArray(agsvtk::ArrayOf<vtkDoubleArray>("InteriorAngle", angles));
  output->GetPointData()->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("LoopId", pointLoopIds));
  output->GetPointData()->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("FaceId", pointFaceIds));
  output->GetCellData()->SetScalars(agsvtk::ArrayOf<vtkUnsignedCharArray>("EdgeKind", edgeKinds));
  output->GetCellData()->AddArray(agsvtk::ArrayOf<vtkDoubleArray>("SplitLineFactor", factors));
  output->GetCellData()->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("LoopId", cellLoopIds));
  output->GetCellData()->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("FaceId", cellFaceIds));
  vtkFieldData* fieldData = output->GetFieldData();
  agsvtk::AddFieldValue(fieldData, "ElementSize", options.elementSize);
  agsvtk::AddFieldValue(
    fieldData, "AngleTolerance", agsvtk::FieldValue(inputFields, "AngleTolerance", 60.0));
  agsvtk::AddFieldValue(fieldData, "SplitAngleTolerance", this->SplitAngleTolerance);
  agsvtk::AddFieldValue(
    fieldData, "FeatureAngle", agsvtk::FieldValue(inputFields, "FeatureAngle", 30.0));
  agsvtk::AddFieldValue(fieldData, "AngleWeight", this->AngleWeight);
  agsvtk::AddFieldValue(fieldData, "LengthWeight", this->LengthWeight);
  agsvtk::AddFieldValue(fieldData, "MinEdgeEndDistance",
    this->MinEdgeEndDistance < 0 ? options.elementSize : this->MinEdgeEndDistance);
  agsvtk::AddFieldValue(fieldData, "DiagramType", this->DiagramType);
  agsvtk::AddFieldValue(fieldData, "ReflexCount", static_cast<double>(reflexCount));
  agsvtk::AddFieldValue(fieldData, "SplitLineCount", static_cast<double>(splitLineCount));
  agsvtk::AddFieldValue(fieldData, "BridgeCount", static_cast<double>(bridgeCount));
  agsvtk::AddFieldValue(fieldData, "SmoothHoleSplits", this->SmoothHoleSplits);
  agsvtk::AddFieldValue(fieldData, "PartCount", static_cast<double>(partCount));
  return 1;
}

void vtkNotchDiagramBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SplitAngleTolerance: " << this->SplitAngleTolerance << "\n";
  os << indent << "AngleWeight: " << this->AngleWeight << "\n";
  os << indent << "LengthWeight: " << this->LengthWeight << "\n";
  os << indent << "MinEdgeEndDistance: " << this->MinEdgeEndDistance << "\n";
  static const char* const diagramTypeNames[] = { "Notch", "Dent", "MinimumRectangles" };
  os << indent << "DiagramType: " << diagramTypeNames[this->DiagramType] << "\n";
  os << indent << "ShowCandidates: " << (this->ShowCandidates ? "On" : "Off") << "\n";
  os << indent << "ShowJoinedLoop: " << (this->ShowJoinedLoop ? "On" : "Off") << "\n";
  os << indent << "SmoothHoleSplits: " << this->SmoothHoleSplits << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "FrozenEdges:";
  for (const auto& frozen : this->FrozenEdges)
  {
    os << " (" << frozen.first << ", " << frozen.second << ")";
  }
  os << "\n";
}
