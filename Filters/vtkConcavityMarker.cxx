// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkConcavityMarker.h"

#include "AgsUserArrays.h"
#include "AgsVtkHelpers.h"

#include "Core/Concavity.h"
#include "Core/Faces.h"
#include "Core/InputError.h"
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
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkConcavityMarker);

namespace
{

bool SamePoint(const ags::Vec3& a, const ags::Vec3& b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

/// Throws InputError unless input cell `cellId` has a valid TargetSize (a length; 0 uses
/// ElementSize) and FrozenCount (a whole number of mesh segments; 0 leaves the cell free),
/// where the input has those cell arrays.
void CheckSegmentControls(vtkDataArray* targetSizes, vtkDataArray* frozenCounts, vtkIdType cellId)
{
  auto refuse = [cellId](const char* name, double value, const char* expected) {
    std::ostringstream s;
    s << "input cell " << cellId << " has " << name << " " << value << ": give " << expected;
    throw ags::InputError(s.str());
  };
  const double size = targetSizes ? targetSizes->GetTuple1(cellId) : 0.0;
  if (!std::isfinite(size) || size < 0.0)
  {
    refuse("TargetSize", size, "a length > 0, or 0 to use ElementSize");
  }
  const double count = frozenCounts ? frozenCounts->GetTuple1(cellId) : 0.0;
  if (!std::isfinite(count) || count < 0.0 || count != std::floor(count) || count > 1e15)
  {
    refuse("FrozenCount", count, "a whole number of mesh segments, or 0 to leave the cell free");
  }
}

/// Reads the loops of the input: closed polylines and polygons in cell order, then the
/// loops that open polylines form end to end.
std::vector<ags::InputLoop> ReadLoops(vtkPolyData* input, vtkDataArray* faceIds)
{
  if (input->GetNumberOfStrips() > 0)
  {
    throw ags::InputError("the input has triangle strips: give face boundaries as closed "
                          "polylines or polygon cells");
  }
  agsvtk::SizedArray(input, agsvtk::Association::Cells, "Frozen");
  vtkDataArray* targetSizes = agsvtk::SizedArray(input, agsvtk::Association::Cells, "TargetSize");
  vtkDataArray* frozenCounts = agsvtk::SizedArray(input, agsvtk::Association::Cells, "FrozenCount");
  std::vector<ags::InputLoop> loops;
  std::vector<ags::InputChain> chains; // open polylines, to be joined into loops
  vtkPoints* points = input->GetPoints();
  const agsvtk::PointReader pointOf(points);
  const vtkIdType pointCount = points->GetNumberOfPoints();
  auto read = [&](vtkCellArray* cells, vtkIdType firstCellId, bool polylines) {
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      const vtkIdType cellId = firstCellId + it->GetCurrentCellId();
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      ags::InputLoop loop;
      loop.sourceCell = cellId;
      if (faceIds)
      {
        loop.faceId = agsvtk::WholeValue(faceIds, cellId, "input cell");
      }
      CheckSegmentControls(targetSizes, frozenCounts, cellId);
      agsvtk::CheckPointIds(cellId, size, ids, pointCount);
      loop.points.reserve(static_cast<std::size_t>(size));
      for (vtkIdType i = 0; i < size; ++i)
      {
        loop.points.push_back(pointOf(ids[i]));
      }
      loop.pointIds.assign(ids, ids + size);
      // A closing point (the first id repeated, or the same coordinates) is dropped.
      const bool closed = size > 1 &&
        (ids[0] == ids[size - 1] || SamePoint(loop.points.front(), loop.points.back()));
      if (closed)
      {
        loop.points.pop_back();
        loop.pointIds.pop_back();
      }
      else if (polylines)
      {
        chains.push_back({ std::move(loop.points), loop.sourceCell, loop.faceId, std::move(loop.pointIds) });
        continue;
      }
      loops.push_back(std::move(loop));
    }
  };
  const vtkIdType vertCount = input->GetNumberOfVerts();
  read(input->GetLines(), vertCount, true);
  read(input->GetPolys(), vertCount + input->GetNumberOfLines(), false);
  for (ags::InputLoop& joined : ags::JoinChains(chains))
  {
    loops.push_back(std::move(joined));
  }
  return loops;
}

/// The input cell a loop comes from, or -1 when it joins several.
long long SingleSourceCell(const ags::InputLoop& loop)
{
  const bool single = std::all_of(loop.segmentCells.begin(), loop.segmentCells.end(),
    [&loop](long long cell) { return cell == loop.sourceCell; });
  return single ? loop.sourceCell : -1;
}

/// Stage 1's record of the input boundary for stage 4 (docs/DATA_CONTRACT.md): every loop's
/// input points in the loop's direction from its first node, loop after loop in LoopId
/// order, the controls of each segment's input cell, and the arclength at each point, by
/// which BoundaryParameter places the nodes on the input rather than on their chords.
struct InputBoundary
{
  std::vector<double> points; ///< 3 coordinates per point
  std::vector<vtkIdType> pointIds; ///< the input point id of each point
  std::vector<vtkIdType> offsets{ 0 };
  std::vector<double> lengths;
  std::vector<double> targetSizes;
  std::vector<vtkIdType> edgeIds;
  std::vector<vtkIdType> frozenCounts;
  std::vector<std::vector<double>> arclengths; ///< per loop, at each point and back at the first

  /// The BoundaryParameter of node i of a marked loop.
  double ParameterOf(const ags::MarkedLoop& loop, std::size_t i) const
  {
    const std::vector<double>& arclength = this->arclengths[loop.inputLoop];
    const ags::InputPlace& place = loop.inputPlaces[i];
    const double start = arclength[place.segment];
    // Nodes on input points (t = 0) get the points' arclength exactly.
    return place.t == 0.0 ? start : start + place.t * (arclength[place.segment + 1] - start);
  }
};

/// Nodes each thread takes at least where one face's loop is recorded or written on several.
constexpr std::size_t NodesPerWritingThread = 1 << 15;

InputBoundary RecordInputBoundary(const std::vector<ags::InputLoop>& loops,
  const ags::ConcavityResult& result, vtkDataArray* targetSizes, vtkDataArray* frozenCounts,
  std::size_t threads, unsigned requestedThreads)
{
  std::vector<const ags::MarkedLoop*> marked(loops.size(), nullptr);
  for (const ags::MarkedFace& face : result.faces)
  {
    for (const ags::MarkedLoop& loop : face.loops)
    {
      marked[loop.inputLoop] = &loop;
    }
  }
  InputBoundary boundary;
  boundary.offsets.resize(loops.size() + 1, 0);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    boundary.offsets[l + 1] = boundary.offsets[l] + static_cast<vtkIdType>(loops[l].points.size());
  }
  const auto pointCount = static_cast<std::size_t>(boundary.offsets.back());
  boundary.points.resize(3 * pointCount);
  boundary.pointIds.resize(pointCount);
  boundary.targetSizes.resize(pointCount);
  boundary.edgeIds.resize(pointCount);
  boundary.frozenCounts.resize(pointCount);
  boundary.arclengths.resize(loops.size());
  boundary.lengths.resize(loops.size());
  // Loop by loop on the threads, each into its own range; GetComponent, not GetTuple1,
  // which writes to a buffer of the array's own.
  std::vector<std::vector<ags::Vec3>> orderedOf(threads);
  ags::ForEachItem(loops.size(), threads, [&](std::size_t thread, std::size_t l) {
    const ags::InputLoop& input = loops[l];
    const ags::MarkedLoop& loop = *marked[l]; // BuildFaces puts every loop in a face
    const std::size_t m = input.points.size();
    const auto first = static_cast<std::size_t>(boundary.offsets[l]);
    std::vector<ags::Vec3>& ordered = orderedOf[thread];
    ordered.resize(m);
    // A large loop recorded alone in chunks on the threads.
    const std::size_t chunks = threads > 1 ? 1 : ags::ThreadCount(requestedThreads, m, NodesPerWritingThread);
    ags::ForEachChunk(m, chunks, [&](std::size_t, std::size_t from, std::size_t to) {
      for (std::size_t k = from; k < to; ++k)
      {
        // Point k, and segment k from it to point k + 1, in the loop's direction.
        const std::size_t point =
          loop.reversedInput ? (loop.firstInputPoint + m - k) % m : (loop.firstInputPoint + k) % m;
        const std::size_t segment = loop.reversedInput ? (point + m - 1) % m : point;
        const ags::Vec3& p = input.points[point];
        ordered[k] = p;
        const std::size_t at = first + k;
        boundary.points[3 * at] = p.x;
        boundary.points[3 * at + 1] = p.y;
        boundary.points[3 * at + 2] = p.z;
        boundary.pointIds[at] = static_cast<vtkIdType>(input.pointIds[point]);
        const long long cell = input.SegmentCell(segment);
        boundary.edgeIds[at] = static_cast<vtkIdType>(cell);
        boundary.targetSizes[at] = targetSizes ? targetSizes->GetComponent(cell, 0) : 0.0;
        boundary.frozenCounts[at] =
          frozenCounts ? static_cast<vtkIdType>(frozenCounts->GetComponent(cell, 0)) : 0;
      }
    });
    boundary.arclengths[l] = agsvtk::ClosedArclengths(ordered);
    boundary.lengths[l] = boundary.arclengths[l].back();
  }, [](std::size_t) {});
  return boundary;
}

/// A cell array of the output: 0 on the `vertexCells` vertex cells, then `loopValues` on
/// the loop cells.
template <typename ArrayType>
vtkSmartPointer<ArrayType> LoopCellArray(
  const char* name, vtkIdType vertexCells, const std::vector<double>& loopValues)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfValues(vertexCells + static_cast<vtkIdType>(loopValues.size()));
  array->Fill(0);
  for (std::size_t i = 0; i < loopValues.size(); ++i)
  {
    array->SetValue(vertexCells + static_cast<vtkIdType>(i),
      static_cast<typename ArrayType::ValueType>(loopValues[i]));
  }
  return array;
}

} // namespace

int vtkConcavityMarker::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return agsvtk::RunStage(this, inputVector, outputVector, agsvtk::Needs::Cells,
    "faces as closed polylines or polygon cells", [this](vtkPolyData* input, vtkPolyData* output) { this->Mark(input, output); });
}

void vtkConcavityMarker::Mark(vtkPolyData* input, vtkPolyData* output)
{
  ags::ConcavityOptions options;
  options.elementSize = this->ElementSize;
  options.detectionSizeFactor = this->DetectionSizeFactor;
  options.angleTolerance = this->AngleTolerance;
  options.featureAngle = this->FeatureAngle;
  options.maximumNodeCount = static_cast<std::size_t>(this->MaximumNodeCount);
  options.threads = static_cast<unsigned>(this->NumberOfThreads);

  vtkDataArray* inputFrozen = input->GetCellData()->GetArray("Frozen");
  vtkDataArray* inputTargetSizes = input->GetCellData()->GetArray("TargetSize");
  vtkDataArray* inputFrozenCounts = input->GetCellData()->GetArray("FrozenCount");
  ags::CheckOptions(options);
  vtkDataArray* faceIds = agsvtk::SizedArray(input, agsvtk::Association::Cells, "FaceId");
  std::vector<ags::InputLoop> loops = ReadLoops(input, faceIds);
  // Building the faces (validation) and marking take about as long as each other. The
  // loops alone in their plane are checked for simplicity beside the marking and the output
  // (a third of BuildFaces on a loop of 10^6 points); their error comes first, as from
  // BuildFaces.
  ags::SimplicityChecks deferred;
  std::vector<ags::Face> faces = ags::BuildFaces(
    loops, faceIds != nullptr, agsvtk::ItemProgress(this, 0, 2), options.threads, &deferred);
  const std::size_t checkThreads = deferred.pending.empty() ? 1 : ags::ThreadCount(options.threads, 2, 1);
  ags::WorkBesideCheck(checkThreads, [&] {
    ags::ConcavityResult result = ags::MarkConcavity(faces, options, agsvtk::ItemProgress(this, 1, 2));

    // Where each face's points, vertex cells and loops start in the output, so that the
    // faces are written on the threads, each into its own ranges.
    struct FaceStart
    {
      vtkIdType point = 0;
      vtkIdType vert = 0;
      vtkIdType line = 0;
    };
    std::vector<FaceStart> starts(result.faces.size() + 1);
    // Each face's frame, for the later stages (freed with the face once written).
    std::vector<vtkIdType> frameFaceIds(result.faces.size());
    std::vector<ags::PlaneFrame> frames(result.faces.size());
    for (std::size_t f = 0; f < result.faces.size(); ++f)
    {
      frameFaceIds[f] = static_cast<vtkIdType>(result.faces[f].faceId);
      frames[f] = result.faces[f].frame;
      FaceStart next = starts[f];
      for (const ags::MarkedLoop& loop : result.faces[f].loops)
      {
        next.point += static_cast<vtkIdType>(loop.nodes.size());
        next.vert += std::count_if(loop.nodes.begin(), loop.nodes.end(),
          [](const ags::BoundaryNode& node) { return node.kind != ags::VertexKind::Boundary; });
        ++next.line;
      }
      starts[f + 1] = next;
    }
    const vtkIdType nodeCount = starts.back().point;
    const vtkIdType markedCount = starts.back().vert;
    const vtkIdType loopCount = starts.back().line;

    // Everything is sized up front and filled in place: on large faces, growing arrays
    // step by step costs more than the algorithm.
    double* coordinates = nullptr;
    const vtkSmartPointer<vtkPoints> points = agsvtk::DoublePoints(nodeCount, coordinates);
    auto kind = agsvtk::NamedArray<vtkUnsignedCharArray>("VertexKind", nodeCount);
    auto angle = agsvtk::NamedArray<vtkDoubleArray>("InteriorAngle", nodeCount);
    auto pointLoopId = agsvtk::NamedArray<vtkIdTypeArray>("LoopId", nodeCount);
    auto pointFaceId = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", nodeCount);
    auto parameter = agsvtk::NamedArray<vtkDoubleArray>("BoundaryParameter", nodeCount);
    const std::size_t threads = ags::ThreadCount(options.threads, result.faces.size(), 1);
    InputBoundary boundary =
      RecordInputBoundary(loops, result, inputTargetSizes, inputFrozenCounts, threads, options.threads);
    // Marking, recording and writing a 10^6-vertex face take some 0.1-0.2 s each.
    if (this->CheckAbort())
    {
      throw ags::Aborted();
    }
    // Vertex cells (making corners and reflex vertices visible as points) come first in
    // VTK's cell order, then one closed polyline per loop.
    const vtkIdType cellCount = markedCount + loopCount;
    auto cellLoopId = agsvtk::NamedArray<vtkIdTypeArray>("LoopId", cellCount);
    auto cellFaceId = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", cellCount);
    // A `Frozen` cell array on the input loops goes on to the loops of the output, where the
    // notch diagram reads it; TargetSize and FrozenCount go on where a loop comes from one
    // input cell (-1 where it joins several: the per-segment field data has them all).
    std::vector<double> loopFrozen(inputFrozen ? static_cast<std::size_t>(loopCount) : 0);
    std::vector<double> loopTargetSizes(inputTargetSizes ? static_cast<std::size_t>(loopCount) : 0);
    std::vector<double> loopFrozenCounts(inputFrozenCounts ? static_cast<std::size_t>(loopCount) : 0);
    vtkNew<vtkIdTypeArray> vertOffsets;
    vtkNew<vtkIdTypeArray> vertConnectivity;
    vertOffsets->SetNumberOfValues(markedCount + 1);
    vertConnectivity->SetNumberOfValues(markedCount);
    vtkNew<vtkIdTypeArray> lineOffsets;
    vtkNew<vtkIdTypeArray> lineConnectivity;
    lineOffsets->SetNumberOfValues(loopCount + 1);
    lineConnectivity->SetNumberOfValues(nodeCount + loopCount);

    vertOffsets->SetValue(0, 0);
    lineOffsets->SetValue(0, 0);
    // GetComponent, not GetTuple1, on the input's arrays: GetTuple1 shares a buffer.
    auto inputValue = [](vtkDataArray* array, vtkIdType cell) { return array->GetComponent(cell, 0); };
    agsvtk::ForEachItemReporting(this, result.faces.size(), threads,
      [&](std::size_t, std::size_t f, const ags::ProgressCallback&) {
        const ags::MarkedFace& face = result.faces[f];
        vtkIdType id = starts[f].point;
        vtkIdType vert = starts[f].vert;
        vtkIdType line = starts[f].line;
        vtkIdType connectivity = id + line; // each loop before takes its nodes and one more
        for (const ags::MarkedLoop& loop : face.loops)
        {
          const vtkIdType first = id;
          const auto loopId = static_cast<vtkIdType>(loop.inputLoop);
          // A large loop of a face written alone in chunks on the threads, each from the
          // vertex cells of the chunks before it.
          const std::size_t n = loop.nodes.size();
          const std::size_t chunks =
            threads > 1 ? 1 : ags::ThreadCount(options.threads, n, NodesPerWritingThread);
          std::vector<vtkIdType> chunkVert(chunks + 1, vert);
          ags::ForEachChunk(n, chunks, [&](std::size_t chunk, std::size_t from, std::size_t to) {
            chunkVert[chunk + 1] = std::count_if(loop.nodes.begin() + static_cast<std::ptrdiff_t>(from),
              loop.nodes.begin() + static_cast<std::ptrdiff_t>(to),
              [](const ags::BoundaryNode& node) { return node.kind != ags::VertexKind::Boundary; });
          });
          std::partial_sum(chunkVert.begin(), chunkVert.end(), chunkVert.begin());
          ags::ForEachChunk(n, chunks, [&](std::size_t chunk, std::size_t from, std::size_t to) {
            vtkIdType chunkVertex = chunkVert[chunk];
            for (std::size_t i = from; i < to; ++i)
            {
              const ags::BoundaryNode& node = loop.nodes[i];
              const vtkIdType nodeId = first + static_cast<vtkIdType>(i);
              const ags::Vec3 p = face.frame.ToSpace(node.position);
              coordinates[3 * nodeId] = p.x;
              coordinates[3 * nodeId + 1] = p.y;
              coordinates[3 * nodeId + 2] = p.z;
              kind->SetValue(nodeId, static_cast<unsigned char>(node.kind));
              angle->SetValue(nodeId, node.interiorAngle);
              pointLoopId->SetValue(nodeId, loopId);
              pointFaceId->SetValue(nodeId, face.faceId);
              parameter->SetValue(nodeId, boundary.ParameterOf(loop, i));
              if (node.kind != ags::VertexKind::Boundary)
              {
                vertConnectivity->SetValue(chunkVertex, nodeId);
                cellLoopId->SetValue(chunkVertex, loopId);
                cellFaceId->SetValue(chunkVertex, face.faceId);
                ++chunkVertex;
                vertOffsets->SetValue(chunkVertex, chunkVertex);
              }
              lineConnectivity->SetValue(connectivity + static_cast<vtkIdType>(i), nodeId);
            }
          });
          id += static_cast<vtkIdType>(n);
          vert = chunkVert.back();
          connectivity += static_cast<vtkIdType>(n);
          lineConnectivity->SetValue(connectivity++, first);
          lineOffsets->SetValue(line + 1, connectivity);
          cellLoopId->SetValue(markedCount + line, loopId);
          cellFaceId->SetValue(markedCount + line, face.faceId);
          const ags::InputLoop& inputLoop = loops[loop.inputLoop];
          const auto at = static_cast<std::size_t>(line);
          if (inputFrozen)
          {
            loopFrozen[at] = inputValue(inputFrozen, inputLoop.sourceCell) != 0.0 ? 1.0 : 0.0;
          }
          const long long cell = SingleSourceCell(inputLoop);
          if (inputTargetSizes)
          {
            loopTargetSizes[at] = cell >= 0 ? inputValue(inputTargetSizes, cell) : -1.0;
          }
          if (inputFrozenCounts)
          {
            loopFrozenCounts[at] = cell >= 0 ? inputValue(inputFrozenCounts, cell) : -1.0;
          }
          ++line;
        }
        // Freed here, on the threads: on the calling thread freeing 10,000 faces took a
        // quarter of the stage's serial time.
        for (const ags::MarkedLoop& loop : face.loops)
        {
          loops[loop.inputLoop] = ags::InputLoop();
          boundary.arclengths[loop.inputLoop] = std::vector<double>();
        }
        faces[f] = ags::Face();
        result.faces[f] = ags::MarkedFace();
      },
      [](std::size_t) {});
    vtkNew<vtkCellArray> verts;
    verts->SetData(vertOffsets, vertConnectivity);
    vtkNew<vtkCellArray> lines;
    lines->SetData(lineOffsets, lineConnectivity);

    output->SetPoints(points);
    output->SetVerts(verts);
    output->SetLines(lines);
    output->GetPointData()->SetScalars(kind);
    output->GetPointData()->AddArray(angle);
    output->GetPointData()->AddArray(pointLoopId);
    output->GetPointData()->AddArray(pointFaceId);
    output->GetPointData()->AddArray(parameter);
    output->GetCellData()->AddArray(cellLoopId);
    output->GetCellData()->AddArray(cellFaceId);
    if (inputFrozen)
    {
      output->GetCellData()->AddArray(
        LoopCellArray<vtkUnsignedCharArray>("Frozen", markedCount, loopFrozen));
    }
    if (inputTargetSizes)
    {
      output->GetCellData()->AddArray(
        LoopCellArray<vtkDoubleArray>("TargetSize", markedCount, loopTargetSizes));
    }
    if (inputFrozenCounts)
    {
      output->GetCellData()->AddArray(
        LoopCellArray<vtkIdTypeArray>("FrozenCount", markedCount, loopFrozenCounts));
    }

    vtkFieldData* fieldData = output->GetFieldData();
    agsvtk::AddFieldValue(fieldData, "ElementSize", this->ElementSize);
    agsvtk::AddFieldValue(fieldData, "AngleTolerance", this->AngleTolerance);
    agsvtk::AddFieldValue(fieldData, "DetectionSizeFactor", this->DetectionSizeFactor);
    agsvtk::AddFieldValue(fieldData, "FeatureAngle", this->FeatureAngle);
    agsvtk::AddFieldValue(fieldData, "ReflexCount", static_cast<double>(result.ReflexCount()));
    agsvtk::AddFieldValue(fieldData, "ReflexCornerCount", static_cast<double>(result.reflexCornerCount));
    agsvtk::AddFieldValue(fieldData, "VirtualReflexCount", static_cast<double>(result.virtualReflexCount));
    agsvtk::AddFieldValue(fieldData, "CornerCount", static_cast<double>(result.cornerCount));
    agsvtk::AddFieldValue(fieldData, "FaceCount", static_cast<double>(result.faces.size()));
    fieldData->AddArray(agsvtk::ArrayOf<vtkDoubleArray>("InputLoopPoints", boundary.points, 3));
    fieldData->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("InputLoopOffsets", boundary.offsets));
    fieldData->AddArray(agsvtk::ArrayOf<vtkDoubleArray>("InputLoopLength", boundary.lengths));
    fieldData->AddArray(
      agsvtk::ArrayOf<vtkDoubleArray>("InputSegmentTargetSize", boundary.targetSizes));
    fieldData->AddArray(agsvtk::ArrayOf<vtkIdTypeArray>("InputSegmentEdgeId", boundary.edgeIds));
    fieldData->AddArray(
      agsvtk::ArrayOf<vtkIdTypeArray>("InputSegmentFrozenCount", boundary.frozenCounts));
    agsvtk::FaceFrames::Write(fieldData, frameFaceIds, frames);

    // The input's own arrays: recorded on the input boundary, then read back from the record
    // as every later stage does, at the nodes and on the loop cells.
    agsvtk::RecordUserArrays(this, input, boundary.pointIds, boundary.edgeIds, fieldData);
    const agsvtk::UserArrays userArrays(fieldData, "Concavity Marker");
    if (!userArrays.Empty())
    {
      std::vector<agsvtk::PlacedPoint> placed(static_cast<std::size_t>(nodeCount));
      for (vtkIdType i = 0; i < nodeCount; ++i)
      {
        placed[static_cast<std::size_t>(i)] = { i, pointLoopId->GetValue(i), parameter->GetValue(i) };
      }
      userArrays.AddPointArrays(output->GetPointData(), nodeCount, placed);
      std::vector<agsvtk::CellSource> loopCells;
      for (vtkIdType l = 0; l < loopCount; ++l)
      {
        loopCells.push_back(
          { markedCount + l, 1, agsvtk::CellSource::From::Loop, cellLoopId->GetValue(markedCount + l) });
      }
      userArrays.AddCellArrays(output->GetCellData(), cellCount, loopCells);
    }
  }, [&deferred] { deferred.Run(); });
}

void vtkConcavityMarker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "DetectionSizeFactor: " << this->DetectionSizeFactor << "\n";
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "MaximumNodeCount: " << this->MaximumNodeCount << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
