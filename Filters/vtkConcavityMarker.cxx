// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkConcavityMarker.h"

#include "AgsVtkHelpers.h"

#include "Core/Concavity.h"
#include "Core/Faces.h"
#include "Core/InputError.h"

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
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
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

/// Reads the loops of the input: closed polylines and polygons in cell order, then the
/// loops that open polylines form end to end.
std::vector<ags::InputLoop> ReadLoops(vtkPolyData* input, vtkDataArray* faceIds)
{
  if (input->GetNumberOfStrips() > 0)
  {
    throw ags::InputError("the input has triangle strips: give face boundaries as closed "
                          "polylines or polygon cells");
  }
  for (const char* name : { "FaceId", "Frozen" })
  {
    vtkDataArray* array = input->GetCellData()->GetArray(name);
    if (array && array->GetNumberOfTuples() != input->GetNumberOfCells())
    {
      throw ags::InputError(std::string("the ") + name + " cell array has " +
        std::to_string(array->GetNumberOfTuples()) + " values for " +
        std::to_string(input->GetNumberOfCells()) + " cells");
    }
  }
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
        const double faceId = faceIds->GetTuple1(cellId);
        if (!std::isfinite(faceId) || faceId != std::floor(faceId) || std::fabs(faceId) > 1e15)
        {
          throw ags::InputError("input cell " + std::to_string(cellId) +
            " has a FaceId that is not an integer: " + std::to_string(faceId));
        }
        loop.faceId = static_cast<long long>(faceId);
      }
      agsvtk::CheckPointIds(cellId, size, ids, pointCount);
      loop.points.reserve(static_cast<std::size_t>(size));
      for (vtkIdType i = 0; i < size; ++i)
      {
        loop.points.push_back(pointOf(ids[i]));
      }
      // A closing point (the first id repeated, or the same coordinates) is dropped.
      const bool closed = size > 1 &&
        (ids[0] == ids[size - 1] || SamePoint(loop.points.front(), loop.points.back()));
      if (closed)
      {
        loop.points.pop_back();
      }
      else if (polylines)
      {
        chains.push_back({ std::move(loop.points), loop.sourceCell, loop.faceId });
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

} // namespace

int vtkConcavityMarker::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !input->GetPoints() || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input is empty: give faces as closed polylines or polygon cells.");
    return 1;
  }

  ags::ConcavityOptions options;
  options.elementSize = this->ElementSize;
  options.detectionSizeFactor = this->DetectionSizeFactor;
  options.angleTolerance = this->AngleTolerance;
  options.featureAngle = this->FeatureAngle;
  options.maximumNodeCount = static_cast<std::size_t>(this->MaximumNodeCount);
  auto progress = [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->CheckAbort();
  };

  ags::ConcavityResult result;
  std::vector<ags::InputLoop> loops;
  try
  {
    ags::CheckOptions(options);
    vtkDataArray* faceIds = input->GetCellData()->GetArray("FaceId");
    loops = ReadLoops(input, faceIds);
    const std::vector<ags::Face> faces = ags::BuildFaces(
      loops, faceIds != nullptr, [&](double f) { return progress(0.5 * f); });
    result =
      ags::MarkConcavity(faces, options, [&](double f) { return progress(0.5 + 0.5 * f); });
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

  vtkIdType nodeCount = 0;
  vtkIdType markedCount = 0;
  vtkIdType loopCount = 0;
  for (const ags::MarkedFace& face : result.faces)
  {
    for (const ags::MarkedLoop& loop : face.loops)
    {
      nodeCount += static_cast<vtkIdType>(loop.nodes.size());
      markedCount += std::count_if(loop.nodes.begin(), loop.nodes.end(),
        [](const ags::BoundaryNode& node) { return node.kind != ags::VertexKind::Boundary; });
      ++loopCount;
    }
  }

  // Everything is sized up front and filled in place: on large faces, growing arrays
  // step by step costs more than the algorithm.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nodeCount);
  auto kind = agsvtk::NamedArray<vtkUnsignedCharArray>("VertexKind", nodeCount);
  auto angle = agsvtk::NamedArray<vtkDoubleArray>("InteriorAngle", nodeCount);
  auto pointLoopId = agsvtk::NamedArray<vtkIdTypeArray>("LoopId", nodeCount);
  auto pointFaceId = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", nodeCount);
  // Vertex cells (making corners and reflex vertices visible as points) come first in
  // VTK's cell order, then one closed polyline per loop.
  const vtkIdType cellCount = markedCount + loopCount;
  auto cellLoopId = agsvtk::NamedArray<vtkIdTypeArray>("LoopId", cellCount);
  auto cellFaceId = agsvtk::NamedArray<vtkIdTypeArray>("FaceId", cellCount);
  // A `Frozen` cell array on the input loops goes on to the loops of the output, where the
  // notch diagram reads it; vertex cells are 0.
  vtkDataArray* inputFrozen = input->GetCellData()->GetArray("Frozen");
  auto cellFrozen = agsvtk::NamedArray<vtkUnsignedCharArray>("Frozen", inputFrozen ? cellCount : 0);
  cellFrozen->Fill(0);
  vtkNew<vtkIdTypeArray> vertOffsets;
  vtkNew<vtkIdTypeArray> vertConnectivity;
  vertOffsets->SetNumberOfValues(markedCount + 1);
  vertConnectivity->SetNumberOfValues(markedCount);
  vtkNew<vtkIdTypeArray> lineOffsets;
  vtkNew<vtkIdTypeArray> lineConnectivity;
  lineOffsets->SetNumberOfValues(loopCount + 1);
  lineConnectivity->SetNumberOfValues(nodeCount + loopCount);

  vtkIdType id = 0;
  vtkIdType vert = 0;
  vtkIdType line = 0;
  vtkIdType connectivity = 0;
  vertOffsets->SetValue(0, 0);
  lineOffsets->SetValue(0, 0);
  for (const ags::MarkedFace& face : result.faces)
  {
    for (const ags::MarkedLoop& loop : face.loops)
    {
      const vtkIdType first = id;
      const auto loopId = static_cast<vtkIdType>(loop.inputLoop);
      for (const ags::BoundaryNode& node : loop.nodes)
      {
        const ags::Vec3 p = face.frame.ToSpace(node.position);
        points->SetPoint(id, p.x, p.y, p.z);
        kind->SetValue(id, static_cast<unsigned char>(node.kind));
        angle->SetValue(id, node.interiorAngle);
        pointLoopId->SetValue(id, loopId);
        pointFaceId->SetValue(id, face.faceId);
        if (node.kind != ags::VertexKind::Boundary)
        {
          vertConnectivity->SetValue(vert, id);
          cellLoopId->SetValue(vert, loopId);
          cellFaceId->SetValue(vert, face.faceId);
          ++vert;
          vertOffsets->SetValue(vert, vert);
        }
        lineConnectivity->SetValue(connectivity++, id++);
      }
      lineConnectivity->SetValue(connectivity++, first);
      lineOffsets->SetValue(++line, connectivity);
      cellLoopId->SetValue(markedCount + line - 1, loopId);
      cellFaceId->SetValue(markedCount + line - 1, face.faceId);
      if (inputFrozen)
      {
        const double frozen = inputFrozen->GetTuple1(loops[loop.inputLoop].sourceCell);
        cellFrozen->SetValue(markedCount + line - 1, frozen != 0.0 ? 1 : 0);
      }
    }
    this->UpdateProgress(1.0);
  }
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
  output->GetCellData()->AddArray(cellLoopId);
  output->GetCellData()->AddArray(cellFaceId);
  if (inputFrozen)
  {
    output->GetCellData()->AddArray(cellFrozen);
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
  return 1;
}

void vtkConcavityMarker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "DetectionSizeFactor: " << this->DetectionSizeFactor << "\n";
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "MaximumNodeCount: " << this->MaximumNodeCount << "\n";
}
