// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkVirtualFacePartitioner.h"

#include "AgsUserArrays.h"
#include "AgsVtkHelpers.h"
#include "Core/FaceColoring.h"
#include "Core/Faces.h"
#include "Core/FrameReading.h"
#include "Core/InputError.h"
#include "Core/PartitionCheck.h"
#include "Core/Release.h"
#include "Core/VirtualEdgeCheck.h"
#include "Core/VirtualTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkVirtualFacePartitioner);

namespace
{

constexpr int BoundaryEdge = 0;
constexpr int SplitLineEdge = 1;
constexpr int BridgeEdge = 2;

/// The stage whose output this filter reads, for messages.
constexpr const char* StageTwo = "Notch Diagram Builder (vtkNotchDiagramBuilder)";

/// Lists of input point ids in one array (a vector per list was 445,000 allocations at 10^6
/// vertices): list k is ids[start[k] .. start[k + 1]).
struct IdLists
{
  std::vector<vtkIdType> ids;
  std::vector<std::size_t> start{ 0 };

  std::size_t size() const { return this->start.size() - 1; }
  const vtkIdType* begin(std::size_t k) const { return this->ids.data() + this->start[k]; }
  const vtkIdType* end(std::size_t k) const { return this->ids.data() + this->start[k + 1]; }
  std::size_t Length(std::size_t k) const { return this->start[k + 1] - this->start[k]; }
  void Append(const vtkIdType* first, const vtkIdType* last)
  {
    this->ids.insert(this->ids.end(), first, last);
    this->start.push_back(this->ids.size());
  }
};

/// One face of a stage-2 output: its loops and virtual edges as point ids of the input.
struct DiagramFace
{
  long long faceId = 0;
  IdLists loops;
  std::vector<vtkIdType> loopCells; ///< each loop's input cell
  IdLists virtualEdges;
  std::vector<vtkIdType> virtualEdgeCells; ///< each virtual edge's input cell, for messages
};

/// The faces of a stage-2 output, by its cell arrays EdgeKind and FaceId.
std::vector<DiagramFace> ReadDiagram(vtkPolyData* input, vtkDataArray* edgeKind, vtkDataArray* faceIds)
{
  std::map<long long, std::size_t> faceIndex;
  std::vector<DiagramFace> faces;
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    const vtkIdType cellId = input->GetNumberOfVerts() + it->GetCurrentCellId();
    const long long kind = agsvtk::WholeValue(edgeKind, cellId, "input cell");
    if (kind != BoundaryEdge && kind != SplitLineEdge && kind != BridgeEdge)
    {
      continue; // candidates (EdgeKind 3) are for inspection only
    }
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    agsvtk::CheckPointIds(cellId, size, ids, input->GetNumberOfPoints());
    const long long faceId = agsvtk::WholeValue(faceIds, cellId, "input cell");
    const auto inserted = faceIndex.try_emplace(faceId, faces.size()); // no node made when known
    if (inserted.second)
    {
      faces.emplace_back();
      faces.back().faceId = faceId;
    }
    DiagramFace& face = faces[inserted.first->second];
    if (kind == BoundaryEdge)
    {
      if (size < 4 || ids[0] != ids[size - 1])
      {
        throw ags::InputError("input cell " + std::to_string(cellId) +
          " is a boundary cell but not a closed loop: give the output of the Notch Diagram Builder");
      }
      face.loops.Append(ids, ids + size - 1);
      face.loopCells.push_back(cellId);
    }
    else
    {
      face.virtualEdges.Append(ids, ids + size);
      face.virtualEdgeCells.push_back(cellId);
    }
  }
  if (faces.empty())
  {
    throw ags::InputError("the input has no loops: give the output of the Notch Diagram Builder");
  }
  // Grown by doubling, the lists are copied to their size: at 10^6 vertices their spare
  // capacity raised stage 3's peak by 8 MiB.
  for (DiagramFace& face : faces)
  {
    for (IdLists* lists : { &face.loops, &face.virtualEdges })
    {
      lists->ids.shrink_to_fit();
      lists->start.shrink_to_fit();
    }
  }
  return faces;
}


constexpr std::size_t NoLocal = static_cast<std::size_t>(-1);

/// A face's virtual faces as BuildVirtualFaces gives them, before they are written: its
/// input points by local index (`global`, the first `inputPointCount` of the topology's
/// points), and the partition check's complaint or the error met.
struct PartitionedFace
{
  long long faceId = 0;
  ags::PlaneFrame frame;
  vtkIdType outerCell = -1; ///< the input cell of the face's outer loop
  std::vector<vtkIdType> global;
  std::size_t inputPointCount = 0;
  ags::VirtualTopologyResult topology;
  std::vector<std::vector<std::size_t>> parts;
  std::vector<int> colors; ///< per part, its VirtualFaceColor
  /// Per part, what is written of its ags::VirtualFace (the topology's faces are freed once
  /// their vertices are in `parts`: 48 bytes each, 900,000 at 10^6 vertices).
  struct PartValues
  {
    double area;
    int logicalSides;
    bool convex;
  };
  std::vector<PartValues> values;
  std::string problem;
  std::exception_ptr error;
};

/// Input points each thread copies at least, so that a small input is copied on one.
constexpr std::size_t PointsPerCopyingThread = 1 << 16;

/// Point ids a face lists at least for its frame to be found on a thread of its own.
constexpr std::size_t PointsForFrameThread = 1 << 16;

struct PartitionChecks
{
  double cornerAngle = 0.0;
  double convexTolerance = 0.0;
  bool verifyPartition = true;
  bool verifyEveryPair = false;
  /// Threads for one face's own walk (1 where the faces share the threads). The colouring
  /// beside the check, on a thread of its own, would save 0.1 s at 10^6 vertices but raised
  /// the peak from 594 to 636 MiB: their working sets add up.
  unsigned faceThreads = 1;
};

/// Parts each thread looks at least for one that walks an edge both ways.
constexpr std::size_t PartsPerThread = 1 << 14;

/// Whether a part walks an edge both ways (a bridge), the parts shared out among `threads`.
bool AnyWalksAnEdgeBothWays(const std::vector<std::vector<std::size_t>>& parts, unsigned threads)
{
  const std::size_t chunks = ags::ThreadCount(threads, parts.size(), PartsPerThread);
  std::vector<char> found(chunks, 0);
  ags::ForEachChunk(parts.size(), chunks, [&](std::size_t chunk, std::size_t first, std::size_t last) {
    found[chunk] = std::any_of(parts.begin() + static_cast<std::ptrdiff_t>(first),
      parts.begin() + static_cast<std::ptrdiff_t>(last), ags::WalksAnEdgeBothWays);
  });
  return std::find(found.begin(), found.end(), 1) != found.end();
}

/// Walks one face into its virtual faces (and checks them); `localOf` maps input point ids
/// to local indices, all NoLocal before and after. The face's lists of input point ids are
/// freed once read. Throws InputError, ags::Aborted.
PartitionedFace PartitionOneFace(DiagramFace& face, const ags::PlaneFrame* recordedFrame,
  const agsvtk::PointReader& pointOf, std::vector<std::size_t>& localOf, const PartitionChecks& check,
  const ags::ProgressCallback& progress)
{
  PartitionedFace result;
  // The face's 2D frame: stage 1's record, or else that of its largest loop, its outer
  // loop, which runs counter-clockwise around it; the outer loop is the largest.
  auto findFrame = [&] {
    // A loop alone is the largest: its area is not measured (a 10^6-vertex loop's took 20 ms).
    const bool severalLoops = face.loops.size() > 1;
    if (recordedFrame && !severalLoops)
    {
      result.frame = *recordedFrame;
      result.outerCell = face.loopCells.front();
      return;
    }
    double largest = -1.0;
    for (std::size_t l = 0; l < face.loops.size(); ++l)
    {
      ags::InputLoop loop;
      loop.points.reserve(face.loops.Length(l));
      for (const vtkIdType* id = face.loops.begin(l); id != face.loops.end(l); ++id)
      {
        loop.points.push_back(pointOf(*id));
      }
      const ags::PlaneFrame loopFrame = recordedFrame ? *recordedFrame : ags::FrameOfLoop(loop);
      double size = 0.0;
      if (severalLoops)
      {
        std::vector<ags::Point2> planar;
        planar.reserve(loop.points.size());
        for (const ags::Vec3& p : loop.points)
        {
          planar.push_back(loopFrame.ToPlane(p));
        }
        size = std::fabs(ags::TwiceSignedArea(planar));
      }
      if (size > largest)
      {
        largest = size;
        result.frame = loopFrame;
        result.outerCell = face.loopCells[l];
      }
    }
  };

  // Local indices for the core, in the order the ids first appear; idCount bounds the
  // face's points, to reserve for.
  const std::size_t idCount = face.loops.ids.size() + face.virtualEdges.ids.size();
  std::vector<vtkIdType>& global = result.global;
  auto index = [&](vtkIdType id) {
    std::size_t& known = localOf[static_cast<std::size_t>(id)];
    if (known == NoLocal)
    {
      known = global.size();
      global.push_back(id);
    }
    return known;
  };
  auto localLists = [&](const IdLists& lists) {
    std::vector<std::vector<std::size_t>> localIds(lists.size());
    for (std::size_t l = 0; l < lists.size(); ++l)
    {
      localIds[l].reserve(lists.Length(l));
      for (const vtkIdType* id = lists.begin(l); id != lists.end(l); ++id)
      {
        localIds[l].push_back(index(*id));
      }
    }
    return localIds;
  };
  std::vector<std::vector<std::size_t>> loops;
  std::vector<std::vector<std::size_t>> virtualEdges;
  // The frame beside the local indices (80 and 30 ms on a 10^6-vertex face without stage 1's
  // record of the frame, which leaves only the outer loop to find among holes): both only read
  // the face's lists, and the frame's error (a loop that is not planar, say) comes first,
  // as when it was found first.
  ags::WorkBesideCheck(idCount >= PointsForFrameThread ? ags::ThreadCount(check.faceThreads, 2, 1) : 1,
    [&] {
      global.reserve(idCount);
      loops = localLists(face.loops);
      virtualEdges = localLists(face.virtualEdges);
    },
    findFrame);
  // Read: freed before the walk, which needs several times their memory.
  face.loops = IdLists();
  face.virtualEdges = IdLists();
  for (vtkIdType id : global)
  {
    localOf[static_cast<std::size_t>(id)] = NoLocal; // for the thread's next face
  }
  // Abort checks between the steps before the walk.
  ags::ReportProgress(progress, 0.0);
  // The points once the ids are known: sized by them, not by idCount (which counts the
  // points shared by lines and loops again, a third more at 10^6 vertices).
  auto planarPoints = [&] {
    std::vector<ags::Point2> planar;
    planar.reserve(global.size());
    ags::PlaneReader toPlane(result.frame);
    for (vtkIdType id : global)
    {
      planar.push_back(toPlane(pointOf(id)));
    }
    if (recordedFrame)
    {
      toPlane.Check("face " + std::to_string(face.faceId), agsvtk::FaceFrames::RecordName);
    }
    return planar;
  };
  std::vector<ags::Point2> planar = planarPoints();
  result.inputPointCount = planar.size();
  ags::ReportProgress(progress, 0.0);
  // A line that leaves the face fails the partition check, or makes a part that walks
  // an edge both ways, so with the check the line check runs only then.
  const ags::ItemNamer edgeName = [&face](std::size_t e) {
    return "the split line or bridge in input cell " + std::to_string(face.virtualEdgeCells[e]);
  };
  const ags::PlaceNamer placeName = ags::PlacesOf(result.frame);
  auto checkVirtualEdges = [&](const std::vector<ags::Point2>& points) {
    ags::CheckVirtualEdgesInside(points, loops, virtualEdges, edgeName, placeName);
  };
  if (!check.verifyPartition)
  {
    checkVirtualEdges(planar);
  }
  // The walk and the check take about as long as each other.
  const ags::ProgressCallback walkProgress = [&progress](double fraction) { return progress(0.5 * fraction); };
  const ags::ProgressCallback checkProgress = [&progress](double fraction) { return progress(0.5 + 0.5 * fraction); };
  try
  {
    // The points become the topology's first: not copied, and not held beside the walk.
    result.topology = ags::BuildVirtualFaces(std::move(planar), loops, virtualEdges, check.cornerAngle,
      check.convexTolerance, edgeName, placeName, walkProgress, check.faceThreads);
  }
  catch (const ags::InputError&)
  {
    if (check.verifyPartition)
    {
      checkVirtualEdges(planarPoints());
    }
    throw;
  }
  result.parts.resize(result.topology.faces.size());
  result.values.reserve(result.parts.size());
  for (std::size_t p = 0; p < result.parts.size(); ++p)
  {
    ags::VirtualFace& virtualFace = result.topology.faces[p];
    result.parts[p] = std::move(virtualFace.vertices);
    result.values.push_back({ virtualFace.area, virtualFace.logicalSides, virtualFace.convex });
  }
  ags::Release(result.topology.faces);
  auto colourAndCheck = [&] {
    result.colors = ags::ColorNeighbours(result.parts, ags::PartOf(progress, 0.5, 0.5));
    if (check.verifyPartition)
    {
      result.problem = ags::CheckPartition(result.topology.points, loops, result.parts,
        check.verifyEveryPair ? ags::OverlapTest::EveryPair : ags::OverlapTest::WhereUnproven, checkProgress,
        check.faceThreads);
    }
  };
  // A part that walks an edge both ways (each bridge makes one) takes the line check
  // whatever the partition check finds: it then runs beside the colouring and that check
  // (on a face of 4,000 bridged holes about as long as the check), its error after theirs
  // (an abort), as when it ran after them.
  if (check.verifyPartition && AnyWalksAnEdgeBothWays(result.parts, check.faceThreads))
  {
    std::exception_ptr lineError;
    ags::WorkBesideCheck(ags::ThreadCount(check.faceThreads, 2, 1), colourAndCheck, [&] {
      try
      {
        checkVirtualEdges(result.topology.points);
      }
      catch (...)
      {
        lineError = std::current_exception();
      }
    });
    if (lineError)
    {
      std::rethrow_exception(lineError);
    }
    return result;
  }
  colourAndCheck();
  if (check.verifyPartition && !result.problem.empty())
  {
    checkVirtualEdges(result.topology.points);
  }
  return result;
}

} // namespace

int vtkVirtualFacePartitioner::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return agsvtk::RunStage(this, inputVector, outputVector, agsvtk::Needs::Points,
    "the output of the Notch Diagram Builder", [this](vtkPolyData* input, vtkPolyData* output) { this->Partition(input, output); });
}

void vtkVirtualFacePartitioner::Partition(vtkPolyData* input, vtkPolyData* output)
{
  // The arrays first: they say best whether this is a stage-2 output (field data passes on
  // from any earlier stage).
  using agsvtk::Association;
  vtkDataArray* edgeKind = agsvtk::RequiredSizedArray(input, Association::Cells, "EdgeKind", StageTwo);
  vtkDataArray* faceIds = agsvtk::RequiredSizedArray(input, Association::Cells, "FaceId", StageTwo);
  agsvtk::RequiredSizedArray(input, Association::Points, "VertexKind", StageTwo);
  vtkFieldData* inputFields = input->GetFieldData();
  const double cornerAngle = agsvtk::RequiredFieldValue(inputFields, "FeatureAngle", StageTwo);
  const double convexTolerance =
    agsvtk::RequiredFieldValue(inputFields, "SplitAngleTolerance", StageTwo);
  const double reflexCount = agsvtk::RequiredFieldValue(inputFields, "ReflexCount", StageTwo);
  const double elementSize = agsvtk::RequiredFieldValue(inputFields, "ElementSize", StageTwo);

  const agsvtk::FaceFrames recordedFrames(inputFields);
  const agsvtk::PointReader pointOf(input->GetPoints());
  // The faces on the threads, each into its own slot; the output is then written in face
  // order, and the error reported is the first face's, whatever the number of threads.
  std::vector<PartitionedFace> partitioned;
  { // the faces read from the input are freed before the output is written
    if (this->CheckAbort())
    {
      throw ags::Aborted(); // after copying the points, as before reading the faces: 0.1 s each at 10^6
    }
    std::vector<DiagramFace> faces = ReadDiagram(input, edgeKind, faceIds);
    if (this->CheckAbort())
    {
      throw ags::Aborted();
    }
    partitioned.resize(faces.size());
    const std::size_t threads = ags::ThreadCount(this->NumberOfThreads, faces.size(), 1);
    // A face alone has the threads for its own steps; several share them, one face each.
    const PartitionChecks check{ cornerAngle, convexTolerance, this->VerifyPartition, this->VerifyEveryPair,
      threads > 1 ? 1u : static_cast<unsigned>(this->NumberOfThreads) };
    // Input point id to the face's local index: the ids are dense, so a vector does.
    std::vector<std::vector<std::size_t>> localOfThread(threads);
    agsvtk::ForEachItemReporting(this, faces.size(), threads,
      [&](std::size_t thread, std::size_t f, const ags::ProgressCallback& progress) {
        std::vector<std::size_t>& localOf = localOfThread[thread];
        localOf.resize(static_cast<std::size_t>(input->GetNumberOfPoints()), NoLocal);
        try
        {
          partitioned[f] = PartitionOneFace(
            faces[f], recordedFrames.Find(faces[f].faceId), pointOf, localOf, check, progress);
        }
        catch (...)
        {
          partitioned[f].error = std::current_exception();
        }
        partitioned[f].faceId = faces[f].faceId;
      },
      [](std::size_t) {});
  }
  // The output's sizes first, so that every array is allocated once, at its size: points
  // inserted one by one past the input's grew the points and each point array to twice
  // their size (83 MiB of the 10^6 skyline's output).
  // Where each face's interior points, polygons and polygon point ids start in the output,
  // so that the faces are written on the threads, each into its own ranges.
  struct FaceStart
  {
    vtkIdType interiorPoint = 0;
    vtkIdType part = 0;
    vtkIdType polyId = 0;
  };
  std::vector<FaceStart> starts(partitioned.size());
  vtkIdType interiorPointCount = 0;
  vtkIdType partCount = 0;
  vtkIdType partPointCount = 0;
  std::set<long long> partitionedFaceIds;
  for (std::size_t f = 0; f < partitioned.size(); ++f)
  {
    const PartitionedFace& face = partitioned[f];
    starts[f] = { interiorPointCount, partCount, partPointCount };
    if (face.error)
    {
      std::rethrow_exception(face.error);
    }
    if (!face.problem.empty())
    {
      throw ags::InputError("the virtual faces of face " + std::to_string(face.faceId) +
        " fail the partition check (" + face.problem + "; numbered from VirtualFaceId " +
        std::to_string(partCount) + "): please report this input");
    }
    interiorPointCount += static_cast<vtkIdType>(face.topology.points.size() - face.inputPointCount);
    partCount += static_cast<vtkIdType>(face.parts.size());
    for (const std::vector<std::size_t>& part : face.parts)
    {
      partPointCount += static_cast<vtkIdType>(part.size());
    }
    if (!face.parts.empty())
    {
      partitionedFaceIds.insert(face.faceId);
    }
  }
  // The input's split lines and bridges as lines, when shown: cell data lists them before
  // the polygons, with -1 (none) in the polygons' arrays.
  vtkNew<vtkCellArray> lines;
  if (this->ShowVirtualEdges)
  {
    auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      const int kind = static_cast<int>(
        edgeKind->GetTuple1(input->GetNumberOfVerts() + it->GetCurrentCellId()));
      if (kind == SplitLineEdge || kind == BridgeEdge)
      {
        vtkIdType size;
        const vtkIdType* ids;
        it->GetCurrentCell(size, ids);
        lines->InsertNextCell(size, ids);
      }
    }
    output->SetLines(lines);
  }
  const vtkIdType lineCount = lines->GetNumberOfCells();

  // The polygons and their cell data, written into arrays of their final size.
  const vtkIdType inputPointCount = input->GetNumberOfPoints();
  const vtkIdType cellCount = lineCount + partCount;
  auto polyOffsets = agsvtk::NamedArray<vtkIdTypeArray>(nullptr, partCount + 1);
  auto polyIds = agsvtk::NamedArray<vtkIdTypeArray>(nullptr, partPointCount);
  auto virtualFaceIds = agsvtk::NamedArray<vtkIdTypeArray>("VirtualFaceId", cellCount);
  auto colors = agsvtk::NamedArray<vtkIntArray>("VirtualFaceColor", cellCount);
  auto logicalSides = agsvtk::NamedArray<vtkIdTypeArray>("LogicalSides", cellCount);
  auto isConvex = agsvtk::NamedArray<vtkUnsignedCharArray>("IsConvex", cellCount);
  auto areas = agsvtk::NamedArray<vtkDoubleArray>("Area", cellCount);
  auto faceIdOfCell = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", cellCount);
  std::fill_n(virtualFaceIds->GetPointer(0), lineCount, -1);
  std::fill_n(colors->GetPointer(0), lineCount, -1);
  std::fill_n(logicalSides->GetPointer(0), lineCount, -1);
  std::fill_n(isConvex->GetPointer(0), lineCount, 0);
  std::fill_n(areas->GetPointer(0), lineCount, -1.0);
  std::fill_n(faceIdOfCell->GetPointer(0), lineCount, -1);
  polyOffsets->SetValue(0, 0);
  // Each face's polygons take the input's own cell arrays from its outer loop.
  std::vector<agsvtk::CellSource> faceCells(partitioned.size());
  const std::size_t faceThreads = ags::ThreadCount(this->NumberOfThreads, partitioned.size(), 1);
  // First the polygons, face by face on the threads, each into its own ranges; their vertex
  // lists (900,000 at 10^6 vertices) are then freed before the points and point data are
  // allocated: the interior vertices' ids are known already.
  ags::ForEachItem(partitioned.size(), faceThreads, [&](std::size_t, std::size_t f) {
    PartitionedFace& face = partitioned[f];
    const long long faceId = face.faceId;
    vtkIdType nextPoint = inputPointCount + starts[f].interiorPoint;
    for (std::size_t p = face.inputPointCount; p < face.topology.points.size(); ++p)
    {
      face.global.push_back(nextPoint++);
    }
    vtkIdType part = starts[f].part;
    faceCells[f] = { lineCount + part, static_cast<vtkIdType>(face.parts.size()),
      agsvtk::CellSource::From::InputCell, face.outerCell };
    vtkIdType polyId = starts[f].polyId;
    for (std::size_t p = 0; p < face.parts.size(); ++p)
    {
      const PartitionedFace::PartValues& values = face.values[p];
      for (std::size_t v : face.parts[p])
      {
        polyIds->SetValue(polyId++, face.global[v]);
      }
      polyOffsets->SetValue(part + 1, polyId);
      const vtkIdType cell = lineCount + part;
      virtualFaceIds->SetValue(cell, part);
      logicalSides->SetValue(cell, values.logicalSides);
      colors->SetValue(cell, face.colors[p]);
      isConvex->SetValue(cell, values.convex ? 1 : 0);
      areas->SetValue(cell, values.area);
      faceIdOfCell->SetValue(cell, faceId);
      ++part;
    }
    ags::Release(face.parts);
    ags::Release(face.values);
    ags::Release(face.colors);
  }, [](std::size_t) {});

  // Double precision, as stages 1 and 2 output, so that the virtual faces share the exact
  // points the check and the next stage see. Copied point by point: DeepCopy converts each
  // coordinate through the generic array interface, which cost a tenth of the filter's time.
  double* coordinates = nullptr;
  const vtkSmartPointer<vtkPoints> points =
    agsvtk::DoublePoints(inputPointCount + interiorPointCount, coordinates);
  const std::size_t copyingThreads =
    ags::ThreadCount(this->NumberOfThreads, static_cast<std::size_t>(inputPointCount),
      PointsPerCopyingThread);
  ags::ForEachChunk(static_cast<std::size_t>(inputPointCount), copyingThreads,
    [&](std::size_t, std::size_t first, std::size_t last) {
      for (auto id = static_cast<vtkIdType>(first); id < static_cast<vtkIdType>(last); ++id)
      {
        const ags::Vec3 p = pointOf(id);
        coordinates[3 * id] = p.x;
        coordinates[3 * id + 1] = p.y;
        coordinates[3 * id + 2] = p.z;
      }
    });
  // The input's point data goes on; interior vertices get VertexKind 5, -1 in LoopId and
  // BoundaryParameter (they are on no loop), and no value in the input's own arrays.
  struct InteriorValue
  {
    vtkDataArray* array;
    double value;
    bool isFaceId;
  };
  std::vector<InteriorValue> interiorValues;
  std::vector<std::pair<vtkDataArray*, vtkDataArray*>> copies; // each array to its input's
  vtkPointData* inputPointData = input->GetPointData();
  vtkPointData* pointData = output->GetPointData();
  for (int a = 0; a < inputPointData->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* source = inputPointData->GetArray(a);
    if (!source)
    {
      pointData->AddArray(inputPointData->GetAbstractArray(a)); // not numbers: passed as it is
      continue;
    }
    auto copy = vtk::TakeSmartPointer(source->NewInstance());
    copy->SetName(source->GetName());
    copy->SetNumberOfComponents(source->GetNumberOfComponents());
    copy->CopyComponentNames(source);
    copy->SetNumberOfTuples(inputPointCount + interiorPointCount);
    copies.push_back({ copy, source });
    const int index = pointData->AddArray(copy);
    const int attribute = inputPointData->IsArrayAnAttribute(a);
    if (attribute >= 0)
    {
      pointData->SetActiveAttribute(index, attribute);
    }
    const std::string name = source->GetName() ? source->GetName() : "";
    interiorValues.push_back({ copy, name == "VertexKind" ? 5.0
        : name == "InteriorAngle"                        ? 360.0
        : name == "LoopId" || name == "BoundaryParameter" ? -1.0
                                                         : agsvtk::UserArrays::NoValue(copy),
      name == "FaceId" });
  }
  // An array a thread: each copy touches only its own array and its source.
  ags::ForEachItem(copies.size(), std::min(copyingThreads, copies.size()),
    [&](std::size_t, std::size_t a) {
      copies[a].first->InsertTuples(0, inputPointCount, 0, copies[a].second);
    },
    [](std::size_t) {});

  // Then each face's interior points, on the threads (distinct tuples: SetTuple is safe).
  std::vector<std::vector<double>> tupleOf(faceThreads);
  ags::ForEachItem(partitioned.size(), faceThreads, [&](std::size_t thread, std::size_t f) {
    PartitionedFace& face = partitioned[f];
    const ags::VirtualTopologyResult& topology = face.topology;
    std::vector<double>& tuple = tupleOf[thread];
    for (std::size_t p = face.inputPointCount; p < topology.points.size(); ++p)
    {
      const vtkIdType id = face.global[p];
      const ags::Vec3 q = face.frame.ToSpace(topology.points[p]);
      coordinates[3 * id] = q.x;
      coordinates[3 * id + 1] = q.y;
      coordinates[3 * id + 2] = q.z;
      for (const InteriorValue& interior : interiorValues)
      {
        tuple.assign(static_cast<std::size_t>(interior.array->GetNumberOfComponents()),
          interior.isFaceId ? static_cast<double>(face.faceId) : interior.value);
        interior.array->SetTuple(id, tuple.data());
      }
    }
    face = PartitionedFace(); // freed as soon as written
  }, [](std::size_t) {});

  output->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  polys->SetData(polyOffsets, polyIds);
  output->SetPolys(polys);
  vtkCellData* cellData = output->GetCellData();
  // Shown by the few colours of VirtualFaceColor, neighbours differing, however many
  // virtual faces there are; VirtualFaceId stays the identity to select by.
  cellData->AddArray(virtualFaceIds);
  cellData->SetScalars(colors);
  cellData->AddArray(logicalSides);
  cellData->AddArray(isConvex);
  cellData->AddArray(areas);
  cellData->AddArray(faceIdOfCell);
  agsvtk::UserArrays(inputFields, StageTwo).AddCellArrays(cellData, cellCount, faceCells, input->GetCellData());
  // Eqn (2) bounds the parts of one face: over F faces, r / 2 + F and r + F.
  const auto faceCount = static_cast<double>(partitionedFaceIds.size());
  const auto virtualFaceCount = static_cast<std::size_t>(partCount);
  vtkFieldData* fieldData = output->GetFieldData();
  agsvtk::AddFieldValue(fieldData, "ElementSize", elementSize);
  agsvtk::AddFieldValue(fieldData, "VirtualFaceCount", static_cast<double>(virtualFaceCount));
  agsvtk::AddFieldValue(fieldData, "ReflexCount", reflexCount);
  agsvtk::AddFieldValue(fieldData, "LowerBound", reflexCount / 2.0 + faceCount);
  agsvtk::AddFieldValue(fieldData, "UpperBound", reflexCount + faceCount);
  agsvtk::PassInputBoundary(inputFields, fieldData);
}

void vtkVirtualFacePartitioner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShowVirtualEdges: " << (this->ShowVirtualEdges ? "On" : "Off") << "\n";
  os << indent << "VerifyPartition: " << (this->VerifyPartition ? "On" : "Off") << "\n";
  os << indent << "VerifyEveryPair: " << (this->VerifyEveryPair ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
