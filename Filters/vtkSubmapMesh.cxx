// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSubmapMesh.h"

#include "AgsVtkHelpers.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkSubmapTFIMesher.h"
#include "vtkVirtualFacePartitioner.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSubmapMesh);

namespace
{

/// One internal stage: the filter, its ParaView label for messages, and its share of the
/// one-step filter's progress, about its share of the time on large faces (bench/BenchAbort).
struct Stage
{
  vtkPolyDataAlgorithm* filter;
  const char* label;
  double progressShare;
};

/// Keeps the first error a stage reports, without VTK's "ERROR: In file, line" preamble
/// and the stage's own description, for the one-step filter to report once.
class FirstError : public vtkCommand
{
public:
  static FirstError* New() { return new FirstError; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    if (!this->Message.empty() || !callData)
    {
      return;
    }
    std::string message = static_cast<const char*>(callData);
    const std::string prefix = caller->GetObjectDescription() + ": ";
    const std::size_t at = message.find(prefix);
    if (at != std::string::npos)
    {
      message.erase(0, at + prefix.size());
    }
    this->Message = message.substr(0, message.find_last_not_of(" \n") + 1);
  }
  std::string Message;
};

/// Passes a stage's progress, already shifted and scaled into the stage's share, on to the
/// one-step filter, whose progress ParaView shows.
class ProgressRelay : public vtkCommand
{
public:
  static ProgressRelay* New() { return new ProgressRelay; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    this->Target->UpdateProgress(*static_cast<double*>(callData));
  }
  vtkAlgorithm* Target = nullptr;
};

/// Every rank's input, appended in rank order on every rank: a face whose loops a reader or
/// a redistribution split over the ranks comes together again.
vtkSmartPointer<vtkPolyData> GatheredInput(vtkMultiProcessController* controller, vtkPolyData* input)
{
  vtkNew<vtkPolyData> local;
  if (input)
  {
    local->ShallowCopy(input);
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->AllGather(local, pieces);
  vtkNew<vtkAppendPolyData> append;
  append->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  for (const vtkSmartPointer<vtkDataObject>& piece : pieces)
  {
    vtkPolyData* polyData = vtkPolyData::SafeDownCast(piece);
    if (polyData && polyData->GetNumberOfCells() > 0)
    {
      append->AddInputData(polyData);
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  append->Update();
  return append->GetOutput();
}

/// Whether a cell of one rank's input and a cell of another's have bounding boxes that meet
/// (touching counts): only then may a face's loops lie on two ranks (a hole inside an outer
/// loop, or a loop cut into several cells), and only then must the ranks gather them; the
/// boxes are all-gathered, a few numbers a cell.
bool CellsMeetAcrossRanks(vtkMultiProcessController* controller, vtkPolyData* input)
{
  constexpr vtkIdType BoxSize = 6;
  std::vector<double> mine;
  const vtkIdType cells = input ? input->GetNumberOfCells() : 0;
  mine.reserve(static_cast<std::size_t>(BoxSize * cells));
  for (vtkIdType c = 0; c < cells; ++c)
  {
    double bounds[6];
    input->GetCellBounds(c, bounds);
    mine.insert(mine.end(), bounds, bounds + BoxSize);
  }
  const int ranks = controller->GetNumberOfProcesses();
  const vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(ranks));
  controller->AllGather(&length, lengths.data(), 1);
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(ranks), 0);
  for (int r = 1; r < ranks; ++r)
  {
    offsets[static_cast<std::size_t>(r)] = offsets[static_cast<std::size_t>(r - 1)] + lengths[static_cast<std::size_t>(r - 1)];
  }
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + lengths.back()));
  controller->AllGatherV(mine.data(), all.data(), length, lengths.data(), offsets.data());
  struct Box
  {
    const double* bounds;
    int rank;
  };
  std::vector<Box> boxes;
  for (int r = 0; r < ranks; ++r)
  {
    for (vtkIdType k = 0; k < lengths[static_cast<std::size_t>(r)]; k += BoxSize)
    {
      boxes.push_back({ all.data() + offsets[static_cast<std::size_t>(r)] + k, r });
    }
  }
  // By the lower x; each box against those that start before it ends in x.
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.bounds[0] < b.bounds[0]; });
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    for (std::size_t j = i + 1; j < boxes.size() && boxes[j].bounds[0] <= boxes[i].bounds[1]; ++j)
    {
      const double* a = boxes[i].bounds;
      const double* b = boxes[j].bounds;
      if (boxes[i].rank != boxes[j].rank && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] && b[4] <= a[5])
      {
        return true;
      }
    }
  }
  return false;
}

/// The faces of stage 1's output (by the FaceId of each loop's first point) that rank
/// `rank` of `ranks` meshes: the largest first, each to the rank with the fewest loop points
/// so far. Every rank holds the same output, so all agree on the share.
std::set<long long> FacesOfRank(vtkPolyData* marked, int rank, int ranks)
{
  vtkDataArray* faceIds = marked->GetPointData()->GetArray("FaceId");
  std::map<long long, vtkIdType> sizeOf;
  auto it = vtk::TakeSmartPointer(marked->GetLines()->NewIterator());
  for (it->GoToFirstCell(); faceIds && !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    if (size > 0)
    {
      sizeOf[static_cast<long long>(faceIds->GetTuple1(ids[0]))] += size;
    }
  }
  std::vector<std::pair<vtkIdType, long long>> bySize; // (-size, face): the largest first
  for (const auto& [face, size] : sizeOf)
  {
    bySize.emplace_back(-size, face);
  }
  std::sort(bySize.begin(), bySize.end());
  std::vector<vtkIdType> load(static_cast<std::size_t>(ranks), 0);
  std::set<long long> mine;
  for (const auto& [negativeSize, face] : bySize)
  {
    const auto least = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    load[static_cast<std::size_t>(least)] -= negativeSize;
    if (least == rank)
    {
      mine.insert(face);
    }
  }
  return mine;
}

/// Stage 1's output with only the loops of `faces` (its points, point and field data all
/// kept: the later stages read only the loops' points).
vtkSmartPointer<vtkPolyData> LoopsOfFaces(vtkPolyData* marked, const std::set<long long>& faces)
{
  auto selected = vtkSmartPointer<vtkPolyData>::New();
  selected->SetPoints(marked->GetPoints());
  selected->GetPointData()->ShallowCopy(marked->GetPointData());
  selected->GetFieldData()->ShallowCopy(marked->GetFieldData());
  vtkDataArray* faceIds = marked->GetPointData()->GetArray("FaceId");
  vtkNew<vtkCellArray> lines;
  vtkCellData* cellData = selected->GetCellData();
  cellData->CopyAllocate(marked->GetCellData());
  auto it = vtk::TakeSmartPointer(marked->GetLines()->NewIterator());
  for (it->GoToFirstCell(); faceIds && !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    if (size > 0 && faces.count(static_cast<long long>(faceIds->GetTuple1(ids[0]))))
    {
      const vtkIdType cell = lines->InsertNextCell(size, ids);
      cellData->CopyData(marked->GetCellData(), marked->GetNumberOfVerts() + it->GetCurrentCellId(), cell);
    }
  }
  selected->SetLines(lines);
  return selected;
}

} // namespace

vtkSubmapMesh::vtkSubmapMesh()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkSubmapMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* mesh = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* partition = vtkPolyData::GetData(outputVector, 1);
  // In a parallel run whose ranks' cells meet, every rank takes every loop (all ranks must
  // join, even one with an empty piece), stage 1 groups them into faces as one process
  // would, and each rank meshes its share of the faces, each face whole. Ranks whose cells
  // lie apart hold whole faces already, and mesh their own.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool parallel =
    agsvtk::IsRankPieceOfParallelRun(outputVector, controller) && CellsMeetAcrossRanks(controller, input);
  // The stages run on a copy, so that their pipeline does not reach into this one's.
  vtkSmartPointer<vtkPolyData> faces = parallel ? GatheredInput(controller, input) : vtkSmartPointer<vtkPolyData>::New();
  if (!parallel && input)
  {
    faces->ShallowCopy(input);
  }
  if (faces->GetNumberOfCells() == 0 && agsvtk::IsPieceOfParallelRun(outputVector))
  {
    return 1; // nothing to mesh here (on any rank, when gathered)
  }
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(faces);
  marker->SetElementSize(this->ElementSize);
  marker->SetAngleTolerance(this->AngleTolerance);
  marker->SetNumberOfThreads(this->NumberOfThreads);
  vtkNew<vtkNotchDiagramBuilder> diagram;
  diagram->SetInputConnection(marker->GetOutputPort());
  diagram->SetAngleWeight(this->AngleWeight);
  diagram->SetLengthWeight(this->LengthWeight);
  diagram->SetDiagramType(this->DiagramType);
  diagram->SetSmoothHoleSplits(this->SmoothHoleSplits);
  diagram->SetNumberOfThreads(this->NumberOfThreads);
  vtkNew<vtkVirtualFacePartitioner> partitioner;
  partitioner->SetInputConnection(diagram->GetOutputPort());
  partitioner->SetNumberOfThreads(this->NumberOfThreads);
  vtkNew<vtkSubmapTFIMesher> mesher;
  mesher->SetInputConnection(partitioner->GetOutputPort());
  mesher->SetSmoothingThreshold(this->SmoothingThreshold);
  mesher->SetSmoothingIterations(this->SmoothingIterations);
  mesher->SetComputeQuality(this->ComputeQuality);
  mesher->SetOutputBoundaryEdges(this->OutputBoundaryEdges);
  mesher->SetNumberOfThreads(this->NumberOfThreads);
  mesher->VerifyPartitionOff(); // the partitioner has checked it

  const Stage stages[] = { { marker, "Concavity Marker", 0.1 },
    { diagram, "Notch Diagram Builder", 0.2 }, { partitioner, "Virtual Face Partitioner", 0.1 },
    { mesher, "Submap TFI Mesher", 0.6 } };
  vtkNew<ProgressRelay> relay;
  relay->Target = this;
  double progressDone = 0.0;
  for (const Stage& stage : stages)
  {
    vtkNew<FirstError> error;
    stage.filter->AddObserver(vtkCommand::ErrorEvent, error);
    stage.filter->AddObserver(vtkCommand::ProgressEvent, relay);
    // The stage checks this filter's abort flag as well as its own.
    stage.filter->SetContainerAlgorithm(this);
    stage.filter->SetProgressShiftScale(progressDone, stage.progressShare);
    progressDone += stage.progressShare;
    stage.filter->Update();
    if (parallel && stage.filter == marker.GetPointer() && marker->GetOutput()->GetNumberOfLines() > 0)
    {
      const vtkSmartPointer<vtkPolyData> mine = LoopsOfFaces(marker->GetOutput(),
        FacesOfRank(marker->GetOutput(), controller->GetLocalProcessId(), controller->GetNumberOfProcesses()));
      if (mine->GetNumberOfLines() == 0)
      {
        return 1; // more ranks than faces: nothing for this one
      }
      diagram->SetInputData(mine);
    }
    const bool aborted = this->CheckAbort();
    if (aborted || !error->Message.empty())
    {
      // Empty outputs, as the stages leave theirs: not even the input's field data, which
      // the executive passed on.
      mesh->Initialize();
      partition->Initialize();
      if (!aborted)
      {
        vtkErrorMacro("" << stage.label << ": " << error->Message);
      }
      return 1;
    }
  }
  mesh->ShallowCopy(mesher->GetOutput());
  partition->ShallowCopy(partitioner->GetOutput());
  return 1;
}

void vtkSubmapMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
  os << indent << "AngleWeight: " << this->AngleWeight << "\n";
  os << indent << "LengthWeight: " << this->LengthWeight << "\n";
  os << indent << "DiagramType: " << this->DiagramType << "\n";
  os << indent << "SmoothHoleSplits: " << this->SmoothHoleSplits << "\n";
  os << indent << "SmoothingThreshold: " << this->SmoothingThreshold << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ComputeQuality: " << (this->ComputeQuality ? "On" : "Off") << "\n";
  os << indent << "OutputBoundaryEdges: " << (this->OutputBoundaryEdges ? "On" : "Off") << "\n";
}
