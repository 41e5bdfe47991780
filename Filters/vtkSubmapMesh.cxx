// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSubmapMesh.h"

#include "AgsVtkHelpers.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkSubmapTFIMesher.h"
#include "vtkVirtualFacePartitioner.h"

#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <string>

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
  if ((!input || input->GetNumberOfCells() == 0) && agsvtk::IsPieceOfParallelRun(outputVector))
  {
    return 1; // a rank with nothing to mesh
  }

  // The stages run on a copy, so that their pipeline does not reach into this one's.
  vtkNew<vtkPolyData> faces;
  if (input)
  {
    faces->ShallowCopy(input);
  }
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(faces);
  marker->SetElementSize(this->ElementSize);
  marker->SetAngleTolerance(this->AngleTolerance);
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
