// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkNotchDiagramBuilder.h"

#include "AgsUserArrays.h"
#include "AgsVtkHelpers.h"
#include "Core/DiagramGraph.h"
#include "Core/FaceBoundary.h"
#include "Core/Faces.h"
#include "Core/FrameReading.h"
#include "Core/InputError.h"
#include "Core/JoinedLoop.h"
#include "Core/NotchDiagram.h"
#include "Core/Threads.h"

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
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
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

/// The stage whose output this filter reads, for messages.
constexpr const char* StageOne = "Concavity Marker (vtkConcavityMarker)";

/// A stage-1 face read back: the core's MarkedFace plus what the output needs.
struct InputFace
{
  ags::MarkedFace face; ///< moved into the core, which makes it the diagram's
  /// Per loop, where a hole's nodes lay before the core split the smooth holes (the outer
  /// loop, which it leaves as it is, has none): the inserted points' BoundaryParameter is
  /// placed from them.
  std::vector<std::vector<ags::Point2>> holePositions;
  std::vector<vtkIdType> loopIds; ///< LoopId of each of face.loops
  std::vector<bool> frozen;       ///< per loop, from the `Frozen` cell data
  /// Per loop, the BoundaryParameter of each node (empty without that point array).
  std::vector<std::vector<double>> parameters;
  /// Per loop, its input loop's length (InputLoopLength; 0 without BoundaryParameter), read
  /// here: VTK's GetTuple1 writes to a buffer of the array's own, not for the threads.
  std::vector<double> loopLengths;
};

/// What stage 1 recorded of the input boundary (docs/DATA_CONTRACT.md), as far as stage 2
/// uses it: to give the points it inserts on the loops their BoundaryParameter, and to
/// freeze the edges on input cells with a FrozenCount. Without BoundaryParameter (a stage-1
/// output made by hand) there is none, and stage 2 outputs no BoundaryParameter.
struct InputBoundary
{
  vtkDataArray* parameters = nullptr; ///< the point array BoundaryParameter
  vtkDataArray* points = nullptr;     ///< field data InputLoopPoints, ...
  vtkDataArray* offsets = nullptr;
  vtkDataArray* lengths = nullptr;
  vtkDataArray* frozenCounts = nullptr;

  vtkIdType LoopCount() const { return this->lengths->GetNumberOfTuples(); }
  double LoopLength(vtkIdType loopId) const { return this->lengths->GetTuple1(loopId); }
  /// Loop `loopId`'s input points, in its direction from its first node.
  std::vector<ags::Vec3> LoopPoints(vtkIdType loopId) const
  {
    std::vector<ags::Vec3> result;
    for (auto k = this->FirstPoint(loopId); k < this->FirstPoint(loopId + 1); ++k)
    {
      double p[3];
      this->points->GetTuple(k, p);
      result.push_back({ p[0], p[1], p[2] });
    }
    return result;
  }
  vtkIdType FirstPoint(vtkIdType loopId) const
  {
    return static_cast<vtkIdType>(this->offsets->GetTuple1(loopId));
  }
};

InputBoundary ReadInputBoundary(vtkPolyData* input)
{
  InputBoundary boundary;
  boundary.parameters = agsvtk::SizedArray(input, agsvtk::Association::Points, "BoundaryParameter");
  if (!boundary.parameters)
  {
    return boundary;
  }
  vtkFieldData* fields = input->GetFieldData();
  boundary.points = fields->GetArray("InputLoopPoints");
  boundary.offsets = fields->GetArray("InputLoopOffsets");
  boundary.lengths = fields->GetArray("InputLoopLength");
  boundary.frozenCounts = fields->GetArray("InputSegmentFrozenCount");
  bool consistent = boundary.points && boundary.offsets && boundary.lengths &&
    boundary.frozenCounts && boundary.points->GetNumberOfComponents() == 3 &&
    boundary.offsets->GetNumberOfTuples() == boundary.lengths->GetNumberOfTuples() + 1 &&
    boundary.FirstPoint(0) == 0 &&
    boundary.FirstPoint(boundary.LoopCount()) == boundary.points->GetNumberOfTuples() &&
    boundary.frozenCounts->GetNumberOfTuples() == boundary.points->GetNumberOfTuples();
  for (vtkIdType l = 0; consistent && l < boundary.LoopCount(); ++l)
  {
    consistent = boundary.FirstPoint(l + 1) - boundary.FirstPoint(l) >= 3;
  }
  if (!consistent)
  {
    throw ags::InputError("the input has the point array BoundaryParameter but no consistent "
                          "InputLoopPoints, InputLoopOffsets, InputLoopLength and "
                          "InputSegmentFrozenCount field data: give the output of the "
                          "Concavity Marker (vtkConcavityMarker)");
  }
  return boundary;
}

template <typename Container>
void MoveToFront(Container& items, std::size_t index)
{
  std::rotate(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(index),
    items.begin() + static_cast<std::ptrdiff_t>(index) + 1);
}

/// Nodes a face alone has at least for its parts to be counted on a thread of their own
/// (a thread takes about 60 µs to start).
constexpr std::size_t NodesForPartCountThread = 1 << 14;

/// Faces each thread takes at least in ReadFaces, so that a few faces are read on one.
constexpr std::size_t FacesPerReadingThread = 64;

/// Nodes each thread takes at least where ReadFaces reads one face's loop on several.
constexpr std::size_t NodesPerReadingThread = 1 << 15;

/// Points each thread takes at least where one face's output is written on several.
constexpr std::size_t PointsPerWritingThread = 1 << 15;

/// Reads the closed polylines of a stage-1 output back into faces, the faces' frames and
/// orientations on up to `requestedThreads` threads (0: one per core).
std::vector<InputFace> ReadFaces(vtkPolyData* input, const InputBoundary& boundary, unsigned requestedThreads)
{
  using agsvtk::Association;
  vtkDataArray* kinds = agsvtk::RequiredSizedArray(input, Association::Points, "VertexKind", StageOne);
  vtkDataArray* angles = agsvtk::RequiredSizedArray(input, Association::Points, "InteriorAngle", StageOne);
  vtkDataArray* loopIds = agsvtk::RequiredSizedArray(input, Association::Points, "LoopId", StageOne);
  vtkDataArray* faceIds = agsvtk::RequiredSizedArray(input, Association::Points, "FaceId", StageOne);
  vtkDataArray* frozen = agsvtk::SizedArray(input, Association::Cells, "Frozen");
  if (input->GetNumberOfLines() == 0)
  {
    throw ags::InputError("the input has no loops (line cells): give the output of the "
                          "Concavity Marker (vtkConcavityMarker)");
  }
  // Which face each loop cell belongs to, from one pass over the cells that reads only
  // their first points; the loops' nodes are read face by face on the threads below.
  std::map<long long, std::size_t> faceIndex;
  std::vector<InputFace> faces;
  std::vector<std::vector<vtkIdType>> cellsOf; // per face, per loop: its index among the lines
  vtkCellArray* lines = input->GetLines();
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType line = 0; line < lines->GetNumberOfCells(); ++line)
  {
    const vtkIdType cellId = input->GetNumberOfVerts() + line;
    vtkIdType size;
    const vtkIdType* ids;
    lines->GetCellAtId(line, size, ids, cellPoints);
    agsvtk::CheckPointIds(cellId, size, ids, input->GetNumberOfPoints());
    if (size < 4 || ids[0] != ids[size - 1])
    {
      throw ags::InputError("input cell " + std::to_string(cellId) +
        " is not a closed loop of the Concavity Marker's output (its last point must repeat "
        "its first)");
    }
    const long long faceId = agsvtk::WholeValue(faceIds, ids[0], "point");
    auto inserted = faceIndex.emplace(faceId, faces.size());
    if (inserted.second)
    {
      faces.emplace_back();
      faces.back().face.faceId = faceId;
      cellsOf.emplace_back();
    }
    InputFace& face = faces[inserted.first->second];
    const long long loopId = agsvtk::WholeValue(loopIds, ids[0], "point");
    if (loopId < 0)
    {
      throw ags::InputError("input cell " + std::to_string(cellId) + " starts at point " +
        std::to_string(ids[0]) + ", whose LoopId " + std::to_string(loopId) +
        " is no loop: give the output of the " + StageOne);
    }
    if (boundary.parameters && !(loopId < boundary.LoopCount()))
    {
      throw ags::InputError("input cell " + std::to_string(cellId) + " has LoopId " +
        std::to_string(loopId) + ", but the InputLoopLength field data " +
        "has " + std::to_string(boundary.LoopCount()) + " loops");
    }
    ags::MarkedLoop loop;
    loop.inputLoop = static_cast<std::size_t>(loopId);
    face.face.loops.push_back(std::move(loop));
    face.loopIds.push_back(static_cast<vtkIdType>(loopId));
    face.frozen.push_back(frozen && frozen->GetTuple1(cellId) != 0.0);
    face.loopLengths.push_back(boundary.parameters ? boundary.LoopLength(loopId) : 0.0);
    cellsOf[inserted.first->second].push_back(line);
  }

  // The frame is stage 1's record (or, without one, found from the face's largest loop);
  // the outer loop is the largest; holes must run clockwise. Face by face on the threads
  // (the error reported is that of the first face that has one, as on one thread): on a
  // model of many faces, reading them is a tenth of the stage.
  const agsvtk::FaceFrames recordedFrames(input->GetFieldData());
  const std::size_t threads = ags::ThreadCount(requestedThreads, faces.size(), FacesPerReadingThread);
  std::vector<vtkSmartPointer<vtkIdList>> cellPointsOf(threads);
  const agsvtk::PointReader pointOf(input->GetPoints());
  ags::ForEachItem(faces.size(), threads, [&](std::size_t thread, std::size_t f) {
    InputFace& face = faces[f];
    const ags::PlaneFrame* recorded = recordedFrames.Find(face.face.faceId);
    auto loopName = [&](std::size_t l) {
      return "loop " + std::to_string(face.loopIds[l]) + " of face " + std::to_string(face.face.faceId);
    };
    if (!cellPointsOf[thread])
    {
      cellPointsOf[thread] = vtkSmartPointer<vtkIdList>::New();
    }
    // Without a record, the points in space, to find the frame from.
    std::vector<ags::InputLoop> spacePoints(recorded ? 0 : cellsOf[f].size());
    face.parameters.resize(cellsOf[f].size());
    for (std::size_t l = 0; l < cellsOf[f].size(); ++l)
    {
      vtkIdType size;
      const vtkIdType* ids;
      lines->GetCellAtId(cellsOf[f][l], size, ids, cellPointsOf[thread]);
      // Sized once: a staircase's loop of 2 10^5 nodes grew each buffer through 18 copies.
      const auto nodeCount = static_cast<std::size_t>(size - 1);
      std::vector<ags::BoundaryNode>& nodes = face.face.loops[l].nodes;
      nodes.resize(nodeCount);
      if (!recorded)
      {
        spacePoints[l].points.resize(nodeCount);
      }
      face.parameters[l].resize(boundary.parameters ? nodeCount : 0);
      // A large loop of a face read alone in chunks on the threads (the error reported is
      // the first node's that has one, as on one thread).
      const std::size_t nodeThreads =
        threads > 1 ? 1 : ags::ThreadCount(requestedThreads, nodeCount, NodesPerReadingThread);
      std::vector<ags::PlaneReader> readers(nodeThreads, ags::PlaneReader(recorded ? *recorded : ags::PlaneFrame()));
      // GetComponent, not GetTuple1, which writes to a buffer of the array's own.
      ags::ForEachChunk(nodeCount, nodeThreads, [&](std::size_t chunk, std::size_t first, std::size_t last) {
        for (std::size_t i = first; i < last; ++i)
        {
          const double kind = kinds->GetComponent(ids[i], 0);
          if (!(kind >= 0 && kind <= 6))
          {
            throw ags::InputError("point " + std::to_string(ids[i]) + " has VertexKind " +
              agsvtk::Number(kind) + ", not one of 0..6");
          }
          nodes[i].kind = static_cast<ags::VertexKind>(static_cast<int>(kind));
          nodes[i].interiorAngle = angles->GetComponent(ids[i], 0);
          if (recorded)
          {
            nodes[i].position = readers[chunk](pointOf(ids[i]));
          }
          else
          {
            spacePoints[l].points[i] = pointOf(ids[i]);
          }
          if (boundary.parameters)
          {
            face.parameters[l][i] = boundary.parameters->GetComponent(ids[i], 0);
          }
        }
      });
      if (recorded)
      {
        for (std::size_t chunk = 1; chunk < readers.size(); ++chunk)
        {
          readers[0].Merge(readers[chunk]);
        }
        readers[0].Check(loopName(l), agsvtk::FaceFrames::RecordName);
      }
    }
    std::vector<ags::Point2> planar;
    auto positionsOf = [&planar](const ags::MarkedLoop& loop) -> const std::vector<ags::Point2>& {
      planar.clear();
      for (const ags::BoundaryNode& node : loop.nodes)
      {
        planar.push_back(node.position);
      }
      return planar;
    };
    // A loop alone is the outer loop: its area is not measured.
    const bool severalLoops = face.face.loops.size() > 1;
    std::size_t outer = 0;
    double outerArea = -1.0;
    if (recorded)
    {
      face.face.frame = *recorded;
      for (std::size_t l = 0; l < face.face.loops.size() && severalLoops; ++l)
      {
        const double area = std::fabs(ags::TwiceSignedArea(positionsOf(face.face.loops[l])));
        if (area > outerArea)
        {
          outer = l;
          outerArea = area;
        }
      }
    }
    else
    {
      for (std::size_t l = 0; l < spacePoints.size(); ++l)
      {
        const ags::PlaneFrame frame = ags::FrameOfLoop(spacePoints[l]);
        double area = 0.0;
        if (severalLoops)
        {
          planar.clear();
          for (const ags::Vec3& p : spacePoints[l].points)
          {
            planar.push_back(frame.ToPlane(p));
          }
          area = std::fabs(ags::TwiceSignedArea(planar));
        }
        if (area > outerArea)
        {
          outer = l;
          outerArea = area;
          face.face.frame = frame;
        }
      }
      for (std::size_t l = 0; l < spacePoints.size(); ++l)
      {
        std::vector<ags::BoundaryNode>& nodes = face.face.loops[l].nodes;
        for (std::size_t i = 0; i < nodes.size(); ++i)
        {
          nodes[i].position = face.face.frame.ToPlane(spacePoints[l].points[i]);
        }
      }
    }
    MoveToFront(face.face.loops, outer);
    MoveToFront(face.loopIds, outer);
    MoveToFront(face.frozen, outer);
    MoveToFront(face.parameters, outer);
    MoveToFront(face.loopLengths, outer);
    const ags::PlaceNamer placeName = ags::PlacesOf(face.face.frame);
    for (std::size_t l = 0; l < face.face.loops.size(); ++l)
    {
      ags::MarkedLoop& loop = face.face.loops[l];
      const std::vector<ags::Point2>& positions = positionsOf(loop);
      loop.isHole = l > 0;
      if ((ags::TwiceSignedArea(positions) > 0.0) == loop.isHole)
      {
        throw ags::InputError(loopName(l) + (loop.isHole ? " is a hole but runs counter-clockwise"
                                                          : " runs clockwise") +
          ": the input does not look like the Concavity Marker's output");
      }
      ags::CheckNoDuplicatePoints(loopName(l), positions, placeName);
    }
  }, [](std::size_t) {});
  return faces;
}

/// The BoundaryParameter at fraction t of the chord between nodes with parameters `from`
/// and `to`: on the chord that closes the loop, `to` wraps round to the loop's length.
double ParameterAlongChord(double from, double to, double t, double loopLength)
{
  if (to <= from)
  {
    to += loopLength;
  }
  const double parameter = from + t * (to - from);
  return parameter >= loopLength ? parameter - loopLength : parameter;
}

/// The BoundaryParameter of every node of a loop of stage 2's face: the stage-1 loop
/// (its nodes at `original`, with `parameters`) with the smooth-hole split points inserted,
/// which SplitSmoothHoles puts on the stage-1 chords, copying the other nodes unchanged.
std::vector<double> SplitLoopParameters(const std::vector<ags::Point2>& original,
  const std::vector<double>& parameters, const std::vector<ags::BoundaryNode>& split,
  double loopLength)
{
  if (split.size() == parameters.size())
  {
    return parameters; // no point inserted (the outer loop, a hole not split)
  }
  const std::size_t n = original.size();
  std::vector<double> result;
  result.reserve(split.size());
  std::size_t next = 0; // the next original node
  for (std::size_t i = 0; i < split.size(); ++i)
  {
    const ags::Point2 p = split[i].position;
    const bool inserted = split.size() - i > n - next &&
      (next == n || p.x != original[next].x || p.y != original[next].y);
    if (!inserted)
    {
      result.push_back(parameters[next++]);
      continue;
    }
    const std::size_t before = (next + n - 1) % n;
    const ags::Point2 a = original[before];
    const ags::Point2 b = original[next % n];
    result.push_back(ParameterAlongChord(parameters[before], parameters[next % n],
      ags::Length(p - a) / ags::Length(b - a), loopLength));
  }
  return result;
}

/// Freezes the edges of a stage-1 face that lie on input cells with a FrozenCount, as the
/// `Frozen` cell array freezes loops: no pair vertex goes on them. An edge (between vertex
/// nodes, counted as FaceBoundary does from the loop's first vertex node) is frozen when
/// one of its chords runs along a segment of such a cell. A loop without corners is frozen
/// whole: stage 2 may split it anew (smooth holes), and its edges are not known here.
void FreezeCountedEdges(
  InputFace& face, const InputBoundary& boundary, std::vector<ags::FrozenEdge>& frozenEdges)
{
  for (std::size_t l = 0; l < face.face.loops.size(); ++l)
  {
    const vtkIdType loopId = face.loopIds[l];
    const vtkIdType firstPoint = boundary.FirstPoint(loopId);
    const auto m = static_cast<std::size_t>(boundary.FirstPoint(loopId + 1) - firstPoint);
    // How many frozen input segments come before each input point.
    std::vector<std::size_t> frozenBefore(m + 1, 0);
    for (std::size_t k = 0; k < m; ++k)
    {
      const vtkIdType segment = firstPoint + static_cast<vtkIdType>(k);
      const bool frozen = boundary.frozenCounts->GetTuple1(segment) > 0;
      frozenBefore[k + 1] = frozenBefore[k] + (frozen ? 1 : 0);
    }
    if (frozenBefore[m] == 0)
    {
      continue;
    }
    const std::vector<double> arclength = agsvtk::ClosedArclengths(boundary.LoopPoints(loopId));
    const std::vector<ags::BoundaryNode>& nodes = face.face.loops[l].nodes;
    const std::vector<double>& parameters = face.parameters[l];
    const std::size_t n = nodes.size();
    auto chordFrozen = [&](std::size_t i) {
      const double from = parameters[i];
      double to = parameters[(i + 1) % n];
      if (to <= from)
      {
        to += boundary.LoopLength(loopId);
      }
      // The input segments the chord runs along, from the one holding its start to the one
      // holding its end; the margin keeps a chord ending on a cell's end off the next cell.
      const double margin = 1e-9 * (to - from);
      auto segmentAt = [&](std::vector<double>::const_iterator bound) {
        const auto k = static_cast<std::size_t>(bound - arclength.begin());
        return std::min(std::max<std::size_t>(k, 1), m) - 1;
      };
      const std::size_t first =
        segmentAt(std::upper_bound(arclength.begin(), arclength.end(), from + margin));
      const std::size_t last =
        segmentAt(std::lower_bound(arclength.begin(), arclength.end(), to - margin));
      return first <= last && frozenBefore[last + 1] > frozenBefore[first];
    };
    const bool hasCorners =
      std::any_of(nodes.begin(), nodes.end(), [](const ags::BoundaryNode& node) {
        return node.kind == ags::VertexKind::Corner || node.kind == ags::VertexKind::Reflex;
      });
    if (!hasCorners)
    {
      for (std::size_t i = 0; i < n && !face.frozen[l]; ++i)
      {
        face.frozen[l] = chordFrozen(i);
      }
      continue;
    }
    const auto firstVertex = static_cast<std::size_t>(std::find_if(nodes.begin(), nodes.end(),
      [](const ags::BoundaryNode& node) { return ags::IsVertexKind(node.kind); }) - nodes.begin());
    std::size_t edge = 0;
    bool edgeFrozen = false;
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::size_t i = (firstVertex + k) % n;
      if (k > 0 && ags::IsVertexKind(nodes[i].kind))
      {
        ++edge;
        edgeFrozen = false;
      }
      if (!edgeFrozen && chordFrozen(i))
      {
        frozenEdges.push_back({ l, edge });
        edgeFrozen = true;
      }
    }
  }
}

/// Warns of the reflex vertices of a face whose split line the notch search found by a
/// fallback (ags::SplitLineFallback), naming each by its loop and position: one warning per
/// kind of fallback.
void WarnOfFallbacks(
  vtkAlgorithm* self, const ags::NotchDiagram& diagram, const std::vector<vtkIdType>& loopIds)
{
  for (const auto fallback : { ags::SplitLineFallback::NoEndDistance, ags::SplitLineFallback::SectorMiddle })
  {
    std::ostringstream vertices;
    std::size_t count = 0;
    for (const ags::SplitLine& line : diagram.splitLines)
    {
      if (line.fallback == fallback)
      {
        const ags::Vec3 p = diagram.face.frame.ToSpace(line.start);
        vertices << (count++ > 0 ? "; " : "") << "loop " << loopIds[line.from.loop] << " at ("
                 << p.x << ", " << p.y << ", " << p.z << ")";
      }
    }
    if (count == 0)
    {
      continue;
    }
    if (fallback == ags::SplitLineFallback::NoEndDistance)
    {
      vtkWarningWithObjectMacro(self, "Face " << diagram.face.faceId << ": no split line keeps "
        "MinEdgeEndDistance from the edge ends at " << count << " reflex vertex(es), whose lines "
        "end closer: " << vertices.str() << ".");
    }
    else
    {
      vtkWarningWithObjectMacro(self, "Face " << diagram.face.faceId << ": no projection, node "
        "or vertex resolves " << count << " reflex vertex(es), whose lines run along the middle "
        "of their resolving sector: " << vertices.str() << ".");
    }
  }
}

/// One face's part of the output, its point ids counted from the face's first point:
/// written on the face's thread, then concatenated with the others.
struct FaceOutput
{
  std::vector<double> coordinates; ///< 3 per point
  std::vector<unsigned char> kinds;
  std::vector<double> angles;
  std::vector<vtkIdType> loopIds;
  std::vector<double> parameters; ///< BoundaryParameter; -1 off the loops
  /// The line cells' point ids one cell after another, where each cell ends in them, and
  /// their cell data (FaceId is the face's): flat, not a vector per cell (a 10^6 skyline
  /// has 445,000 split lines of two or three points).
  std::vector<vtkIdType> lineIds;
  std::vector<std::size_t> lineEnds;
  std::vector<unsigned char> lineKinds;
  std::vector<double> lineFactors;
  std::vector<vtkIdType> lineLoopIds;

  template <typename Ids>
  void AddLine(const Ids& ids, unsigned char kind, double factor, vtkIdType loopId)
  {
    this->lineIds.insert(this->lineIds.end(), ids.begin(), ids.end());
    this->lineEnds.push_back(this->lineIds.size());
    this->lineKinds.push_back(kind);
    this->lineFactors.push_back(factor);
    this->lineLoopIds.push_back(loopId);
  }
  std::size_t LineStart(std::size_t cell) const { return cell > 0 ? this->lineEnds[cell - 1] : 0; }
  std::vector<std::size_t> LineIdsOf(std::size_t cell) const
  {
    return { this->lineIds.begin() + static_cast<std::ptrdiff_t>(this->LineStart(cell)),
      this->lineIds.begin() + static_cast<std::ptrdiff_t>(this->lineEnds[cell]) };
  }
};

/// The point ids of the cell that shows the face's loops joined into one (ShowJoinedLoop),
/// from the face's cells: its loops, split lines, then bridges.
std::vector<std::size_t> JoinedLoopIds(const ags::NotchDiagram& diagram, const FaceOutput& cells)
{
  const std::size_t loopCount = diagram.face.loops.size();
  std::vector<std::vector<std::size_t>> loops;
  for (std::size_t l = 0; l < loopCount; ++l)
  {
    loops.push_back(cells.LineIdsOf(l));
    loops.back().pop_back(); // the closing id
  }
  std::vector<ags::LoopJoin> joins;
  auto join = [&](const ags::SplitLine& line, std::size_t cell) {
    joins.push_back({ line.from.loop, line.to.loop, cells.LineIdsOf(cell) });
  };
  for (std::size_t i = 0; i < diagram.splitLines.size(); ++i)
  {
    const ags::SplitLine& line = diagram.splitLines[i];
    if (line.endsOnLine == ags::SplitLine::NoLine && line.from.loop != line.to.loop)
    {
      join(line, loopCount + i);
    }
  }
  for (std::size_t i = 0; i < diagram.bridges.size(); ++i)
  {
    join(diagram.bridges[i], loopCount + diagram.splitLines.size() + i);
  }
  return ags::JoinedLoop(loops, joins);
}

/// Face `input`'s part of the output: every loop's nodes with the pair vertices inserted
/// in order, the loops, split lines, bridges and candidates as cells, with the joined loop
/// when `joinedLoop`; BoundaryParameter from stage 1's when `hasParameters`. Reads no VTK
/// array: it runs on the threads. Asks `progress` whether to go on between its steps (a
/// 10^6-vertex face's take some 0.2 s each).
FaceOutput WriteFace(const InputFace& input, const ags::NotchDiagram& diagram, double elementSize,
  bool hasParameters, bool joinedLoop, const ags::ProgressCallback& progress)
{
  FaceOutput out;
  const ags::MarkedFace& face = diagram.face; // with its smooth holes split
  const ags::DiagramGraph graph = ags::BuildDiagramGraph(diagram, elementSize);
  ags::ReportProgress(progress, 1.0);
  // Sized for the nodes and one new point per candidate line.
  const std::size_t pointEstimate = graph.points.size() + diagram.candidates.size();
  out.coordinates.reserve(3 * pointEstimate);
  out.kinds.reserve(pointEstimate);
  out.angles.reserve(pointEstimate);
  out.loopIds.reserve(pointEstimate);
  out.parameters.reserve(pointEstimate);
  const std::size_t lineCount = face.loops.size() + graph.splitLines.size() + graph.bridges.size() +
    diagram.candidates.size() + (joinedLoop ? 1 : 0);
  out.lineEnds.reserve(lineCount);
  out.lineKinds.reserve(lineCount);
  out.lineFactors.reserve(lineCount);
  out.lineLoopIds.reserve(lineCount);
  auto addPoint = [&](ags::Point2 p, ags::VertexKind k, double a, vtkIdType loopId, double parameter) {
    const ags::Vec3 q = face.frame.ToSpace(p);
    out.coordinates.insert(out.coordinates.end(), { q.x, q.y, q.z });
    out.kinds.push_back(static_cast<unsigned char>(k));
    out.angles.push_back(a);
    out.loopIds.push_back(loopId);
    out.parameters.push_back(parameter);
    return static_cast<vtkIdType>(out.kinds.size() - 1);
  };
  // The BoundaryParameter of every node of the face's loops, from stage 1's.
  std::vector<std::vector<double>> nodeParameters(face.loops.size());
  for (std::size_t l = 0; hasParameters && l < face.loops.size(); ++l)
  {
    nodeParameters[l] = SplitLoopParameters(input.holePositions[l], input.parameters[l],
      face.loops[l].nodes, input.loopLengths[l]);
  }
  for (const ags::DiagramPoint& point : graph.points)
  {
    const ags::LoopPlace& place = point.place;
    const vtkIdType loopId = point.OnLoop() ? input.loopIds[place.loop] : -1;
    double parameter = -1.0;
    if (point.OnLoop() && hasParameters)
    {
      const std::vector<double>& parameters = nodeParameters[place.loop];
      parameter = place.t > 0.0
        ? ParameterAlongChord(parameters[place.node], parameters[(place.node + 1) % parameters.size()],
            place.t, input.loopLengths[place.loop])
        : parameters[place.node];
    }
    addPoint(point.position, point.kind, point.interiorAngle, loopId, parameter);
  }
  ags::ReportProgress(progress, 1.0);
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    out.AddLine(graph.loops[l], BoundaryEdge, 0.0, input.loopIds[l]);
    const vtkIdType first = out.lineIds[out.LineStart(l)];
    out.lineIds.push_back(first); // closed
    ++out.lineEnds.back();
  }
  for (std::size_t k = 0; k < graph.splitLines.size(); ++k)
  {
    out.AddLine(graph.splitLines[k], SplitLineEdge, diagram.splitLines[k].factor, -1);
  }
  for (std::size_t k = 0; k < graph.bridges.size(); ++k)
  {
    out.AddLine(graph.bridges[k], BridgeEdge, diagram.bridges[k].factor, -1);
  }
  for (const ags::SplitLine& candidate : diagram.candidates)
  {
    // A free point, on no loop (LoopId and BoundaryParameter -1): stage 4 checks the place
    // on the loops of every point that has a LoopId.
    const vtkIdType to = addPoint(candidate.end, ags::VertexKind::Boundary, 180.0, -1, -1.0);
    const vtkIdType from = static_cast<vtkIdType>(graph.nodePoints[candidate.from.loop][candidate.from.node]);
    out.AddLine(std::array<vtkIdType, 2>{ from, to }, CandidateEdge, candidate.factor, -1);
  }
  if (joinedLoop)
  {
    try
    {
      out.AddLine(JoinedLoopIds(diagram, out), JoinedLoopEdge, 0.0, -1);
    }
    catch (const ags::InputError& error)
    {
      throw ags::InputError("face " + std::to_string(face.faceId) + ": " + error.what());
    }
  }
  return out;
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
  return agsvtk::RunStage(this, inputVector, outputVector, agsvtk::Needs::Points,
    "the output of the Concavity Marker", [this](vtkPolyData* input, vtkPolyData* output) { this->BuildDiagram(input, output); });
}

void vtkNotchDiagramBuilder::BuildDiagram(vtkPolyData* input, vtkPolyData* output)
{
  vtkFieldData* inputFields = input->GetFieldData();
  ags::NotchDiagramOptions options;
  options.elementSize = agsvtk::RequiredFieldValue(inputFields, "ElementSize", StageOne);
  options.splitAngleTolerance = this->SplitAngleTolerance;
  options.angleWeight = this->AngleWeight;
  options.lengthWeight = this->LengthWeight;
  options.minEdgeEndDistance = this->MinEdgeEndDistance;
  options.type = static_cast<ags::DiagramType>(this->DiagramType);
  options.keepCandidates = this->ShowCandidates;
  options.smoothHoleSplits = this->SmoothHoleSplits;
  options.threads = static_cast<unsigned>(this->NumberOfThreads);

  if (!(options.elementSize > 0.0))
  {
    throw ags::InputError("the ElementSize field value is " + agsvtk::Number(options.elementSize) +
      ", not a positive length: give the output of the Concavity Marker");
  }
  const double angleTolerance = agsvtk::RequiredFieldValue(inputFields, "AngleTolerance", StageOne);
  const double featureAngle = agsvtk::RequiredFieldValue(inputFields, "FeatureAngle", StageOne);
  const InputBoundary boundary = ReadInputBoundary(input);
  std::vector<InputFace> faces = ReadFaces(input, boundary, options.threads);
  // The frozen edges read on this thread (GetTuple1 writes to the array's own buffer).
  std::vector<std::vector<ags::FrozenEdge>> frozenEdgesOf(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    std::vector<ags::FrozenEdge>& frozenEdges = frozenEdgesOf[f];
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
    if (boundary.parameters)
    {
      FreezeCountedEdges(faces[f], boundary, frozenEdges);
    }
  }
  const bool joinedLoop = this->ShowJoinedLoop && this->DiagramType == NOTCH;
  // Several faces on the threads, one each (a face's own searches then run on one); a
  // single face's reflex vertices on the threads. Each face's part of the output is
  // written there too, then the parts are concatenated: written on the calling thread,
  // they took a third of the stage on a model of 10,000 faces.
  const std::size_t faceThreads = faces.size() > 1 ? ags::ThreadCount(options.threads, faces.size(), 1) : 1;
  ags::NotchDiagramOptions faceOptions = options;
  faceOptions.threads = faceThreads > 1 ? 1 : options.threads;
  // A large face alone counts its parts beside writing its output, on a thread of its own:
  // both only read the diagram (at 10^6 vertices 0.1 s and 0.3 s on one thread).
  std::size_t nodeCount = 0;
  for (const InputFace& face : faces)
  {
    for (const ags::MarkedLoop& loop : face.face.loops)
    {
      nodeCount += loop.nodes.size();
    }
  }
  faceOptions.countParts = !(faces.size() == 1 && nodeCount >= NodesForPartCountThread &&
    ags::ThreadCount(options.threads, 2, 1) > 1);
  std::vector<ags::NotchDiagram> diagrams(faces.size());
  std::vector<FaceOutput> parts(faces.size());
  agsvtk::ForEachItemReporting(this, faces.size(), faceThreads,
    [&](std::size_t, std::size_t f, const ags::ProgressCallback& progress) {
      InputFace& face = faces[f];
      face.holePositions.resize(face.face.loops.size());
      for (std::size_t l = 1; boundary.parameters && l < face.face.loops.size(); ++l)
      {
        for (const ags::BoundaryNode& node : face.face.loops[l].nodes)
        {
          face.holePositions[l].push_back(node.position);
        }
      }
      diagrams[f] = ags::BuildNotchDiagram(std::move(face.face), faceOptions, face.frozen, frozenEdgesOf[f], progress);
      const auto write = [&] {
        parts[f] = WriteFace(
          faces[f], diagrams[f], options.elementSize, boundary.parameters != nullptr, joinedLoop, progress);
      };
      if (faceOptions.countParts)
      {
        write();
        return;
      }
      std::size_t partCount = 0;
      ags::ForEachChunk(2, 2, [&](std::size_t step, std::size_t, std::size_t) {
        if (step == 0)
        {
          write(); // on the calling thread, which reports progress
        }
        else
        {
          partCount = ags::CountDiagramParts(diagrams[f]);
        }
      });
      diagrams[f].partCount = partCount;
    },
    [](std::size_t) {});
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    WarnOfFallbacks(this, diagrams[f], faces[f].loopIds);
  }
  if (this->ShowJoinedLoop && this->DiagramType != NOTCH)
  {
    vtkWarningMacro("ShowJoinedLoop applies to the notch diagram only: the dent and "
                    "rectangle diagrams join holes through chains of lines.");
  }

  // The faces' parts one after another, each written on the threads into its place in
  // the output's arrays, sized once (one InsertNext call per value cost as much as reading
  // the input): its points, vertex cells on its marked points, its line cells. Cell data
  // lists the vertex cells of all faces first, then the line cells.
  struct PartStart
  {
    std::size_t point = 0;
    std::size_t vert = 0;
    std::size_t line = 0;
    std::size_t lineId = 0;
  };
  std::vector<PartStart> starts(faces.size() + 1);
  std::size_t splitLineCount = 0;
  std::size_t bridgeCount = 0;
  std::size_t partCount = 0;
  std::size_t reflexCount = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const FaceOutput& part = parts[f];
    const auto marked = static_cast<std::size_t>(std::count_if(part.kinds.begin(), part.kinds.end(),
      [](unsigned char k) { return k != static_cast<unsigned char>(ags::VertexKind::Boundary); }));
    starts[f + 1] = { starts[f].point + part.kinds.size(), starts[f].vert + marked,
      starts[f].line + part.lineEnds.size(), starts[f].lineId + part.lineIds.size() };
    splitLineCount += diagrams[f].splitLines.size();
    bridgeCount += diagrams[f].bridges.size();
    partCount += diagrams[f].partCount;
    reflexCount += diagrams[f].reflexCount;
  }
  const auto pointCount = static_cast<vtkIdType>(starts.back().point);
  const auto vertCount = static_cast<vtkIdType>(starts.back().vert);
  const auto lineCount = static_cast<vtkIdType>(starts.back().line);
  const vtkIdType cellCount = vertCount + lineCount;
  auto kinds = agsvtk::NamedArray<vtkUnsignedCharArray>("VertexKind", pointCount);
  auto angles = agsvtk::NamedArray<vtkDoubleArray>("InteriorAngle", pointCount);
  auto pointLoopIds = agsvtk::NamedArray<vtkIdTypeArray>("LoopId", pointCount);
  auto pointFaceIds = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", pointCount);
  auto pointParameters = agsvtk::NamedArray<vtkDoubleArray>("BoundaryParameter", pointCount);
  double* coordinates = nullptr;
  const vtkSmartPointer<vtkPoints> points = agsvtk::DoublePoints(pointCount, coordinates);
  auto vertOffsets = agsvtk::NamedArray<vtkIdTypeArray>(nullptr, vertCount + 1);
  auto vertIds = agsvtk::NamedArray<vtkIdTypeArray>(nullptr, vertCount);
  auto lineOffsets = agsvtk::NamedArray<vtkIdTypeArray>(nullptr, lineCount + 1);
  auto lineIds = agsvtk::NamedArray<vtkIdTypeArray>(nullptr, static_cast<vtkIdType>(starts.back().lineId));
  auto edgeKinds = agsvtk::NamedArray<vtkUnsignedCharArray>("EdgeKind", cellCount);
  auto factors = agsvtk::NamedArray<vtkDoubleArray>("SplitLineFactor", cellCount);
  auto cellLoopIds = agsvtk::NamedArray<vtkIdTypeArray>("LoopId", cellCount);
  auto cellFaceIds = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", cellCount);
  std::iota(vertOffsets->GetPointer(0), vertOffsets->GetPointer(0) + vertCount + 1, vtkIdType{ 0 });
  lineOffsets->SetValue(0, 0);
  if (this->CheckAbort())
  {
    throw ags::Aborted();
  }
  ags::ForEachItem(faces.size(), faceThreads, [&](std::size_t, std::size_t f) {
    const FaceOutput& part = parts[f];
    const PartStart& start = starts[f];
    const vtkIdType faceId = diagrams[f].face.faceId;
    const auto firstPoint = static_cast<vtkIdType>(start.point);
    const auto firstLineId = static_cast<vtkIdType>(start.lineId);
    // A face written alone in chunks on the threads: its points, then its vertex cells (each
    // chunk's after those the chunks before it counted), its lines' ids and its lines.
    const std::size_t pointCount = part.kinds.size();
    const std::size_t chunks =
      faceThreads > 1 ? 1 : ags::ThreadCount(options.threads, pointCount, PointsPerWritingThread);
    std::vector<vtkIdType> chunkVert(chunks + 1, static_cast<vtkIdType>(start.vert));
    ags::ForEachChunk(pointCount, chunks, [&](std::size_t chunk, std::size_t from, std::size_t to) {
      const auto first = static_cast<std::ptrdiff_t>(from);
      const auto last = static_cast<std::ptrdiff_t>(to);
      const vtkIdType at = firstPoint + first;
      std::copy(
        part.coordinates.begin() + 3 * first, part.coordinates.begin() + 3 * last, coordinates + 3 * at);
      std::copy(part.kinds.begin() + first, part.kinds.begin() + last, kinds->GetPointer(at));
      std::copy(part.angles.begin() + first, part.angles.begin() + last, angles->GetPointer(at));
      std::copy(part.loopIds.begin() + first, part.loopIds.begin() + last, pointLoopIds->GetPointer(at));
      std::fill_n(pointFaceIds->GetPointer(at), last - first, faceId);
      std::copy(
        part.parameters.begin() + first, part.parameters.begin() + last, pointParameters->GetPointer(at));
      chunkVert[chunk + 1] = std::count_if(part.kinds.begin() + first, part.kinds.begin() + last,
        [](unsigned char k) { return k != static_cast<unsigned char>(ags::VertexKind::Boundary); });
    });
    std::partial_sum(chunkVert.begin(), chunkVert.end(), chunkVert.begin());
    ags::ForEachChunk(pointCount, chunks, [&](std::size_t chunk, std::size_t from, std::size_t to) {
      vtkIdType vert = chunkVert[chunk];
      for (std::size_t i = from; i < to; ++i)
      {
        if (part.kinds[i] != static_cast<unsigned char>(ags::VertexKind::Boundary))
        {
          vertIds->SetValue(vert, firstPoint + static_cast<vtkIdType>(i));
          edgeKinds->SetValue(vert, BoundaryEdge);
          factors->SetValue(vert, 0.0);
          cellLoopIds->SetValue(vert, part.loopIds[i]);
          cellFaceIds->SetValue(vert, faceId);
          ++vert;
        }
      }
      const std::size_t ids = part.lineIds.size();
      for (std::size_t k = ids * chunk / chunks; k < ids * (chunk + 1) / chunks; ++k)
      {
        lineIds->SetValue(firstLineId + static_cast<vtkIdType>(k), firstPoint + part.lineIds[k]);
      }
      const std::size_t cells = part.lineEnds.size();
      for (std::size_t c = cells * chunk / chunks; c < cells * (chunk + 1) / chunks; ++c)
      {
        const auto line = static_cast<vtkIdType>(start.line + c);
        lineOffsets->SetValue(line + 1, firstLineId + static_cast<vtkIdType>(part.lineEnds[c]));
        const vtkIdType cellId = vertCount + line;
        edgeKinds->SetValue(cellId, part.lineKinds[c]);
        factors->SetValue(cellId, part.lineFactors[c]);
        cellLoopIds->SetValue(cellId, part.lineLoopIds[c]);
        cellFaceIds->SetValue(cellId, faceId);
      }
    });
    // Freed here, on the threads: on the calling thread freeing 10,000 faces' diagrams
    // and parts took a twentieth of the stage.
    parts[f] = FaceOutput();
    diagrams[f] = ags::NotchDiagram();
    faces[f] = InputFace();
  }, [](std::size_t) {});
  // Writing a diagram of 10^6 points (one face, one thread) takes half a second.
  if (this->CheckAbort())
  {
    throw ags::Aborted();
  }

  output->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  verts->SetData(vertOffsets, vertIds);
  output->SetVerts(verts);
  vtkNew<vtkCellArray> lines;
  lines->SetData(lineOffsets, lineIds);
  output->SetLines(lines);
  output->GetPointData()->AddArray(kinds);
  output->GetPointData()->AddArray(angles);
  output->GetPointData()->AddArray(pointLoopIds);
  output->GetPointData()->AddArray(pointFaceIds);
  if (boundary.parameters)
  {
    output->GetPointData()->AddArray(pointParameters);
  }
  output->GetCellData()->SetScalars(edgeKinds);
  output->GetCellData()->AddArray(factors);
  output->GetCellData()->AddArray(cellLoopIds);
  output->GetCellData()->AddArray(cellFaceIds);
  // The input's own arrays, from stage 1's record: at the points on the loops, on the loops.
  const agsvtk::UserArrays userArrays(inputFields, StageOne);
  if (!userArrays.Empty())
  {
    std::vector<agsvtk::PlacedPoint> placed;
    for (vtkIdType id = 0; id < pointCount; ++id)
    {
      if (pointLoopIds->GetValue(id) >= 0 && pointParameters->GetValue(id) >= 0.0)
      {
        placed.push_back({ id, pointLoopIds->GetValue(id), pointParameters->GetValue(id) });
      }
    }
    userArrays.AddPointArrays(output->GetPointData(), pointCount, placed);
    std::vector<agsvtk::CellSource> loopCells;
    for (vtkIdType cell = vertCount; cell < cellCount; ++cell)
    {
      if (edgeKinds->GetValue(cell) == BoundaryEdge)
      {
        loopCells.push_back({ cell, 1, agsvtk::CellSource::From::Loop, cellLoopIds->GetValue(cell) });
      }
    }
    userArrays.AddCellArrays(output->GetCellData(), cellCount, loopCells);
  }
  vtkFieldData* fieldData = output->GetFieldData();
  agsvtk::AddFieldValue(fieldData, "ElementSize", options.elementSize);
  agsvtk::AddFieldValue(fieldData, "AngleTolerance", angleTolerance);
  agsvtk::AddFieldValue(fieldData, "SplitAngleTolerance", this->SplitAngleTolerance);
  agsvtk::AddFieldValue(fieldData, "FeatureAngle", featureAngle);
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
  agsvtk::PassInputBoundary(inputFields, fieldData);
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
