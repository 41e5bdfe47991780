// SPDX-License-Identifier: GPL-3.0-or-later
// Data regression of a stage's output against a baseline .vtp (points, cells, point, cell
// and field arrays, with a tolerance): the stages with their defaults up to stage 1
// (vtkConcavityMarker, the default), "diagram" (vtkNotchDiagramBuilder), "partition"
// (vtkVirtualFacePartitioner) or "mesh" (vtkSubmapTFIMesher). Without a baseline, the
// output is written to the temporary directory for inspection and the test fails.
// Usage: TestStageBaseline <face.vtp> <element size> <baseline.vtp> <temp dir>
//        [diagram|partition|mesh]
#include "AgsTestUtilities.h"

#include "vtkNew.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::cerr << "usage: " << argv[0]
              << " face.vtp element_size baseline.vtp temp_dir [diagram|partition|mesh]\n";
    return EXIT_FAILURE;
  }
  const vtkSmartPointer<vtkSubmapTFIMesher> mesher =
    agstest::MeshPipeline(agstest::ReadPolyData(argv[1]), std::atof(argv[2]));
  const std::string stage = argc > 5 ? argv[5] : "marker";
  vtkAlgorithm* last = nullptr;
  if (stage == "marker")
  {
    last = agstest::StageOf<vtkConcavityMarker>(mesher);
  }
  else if (stage == "diagram")
  {
    last = agstest::StageOf<vtkNotchDiagramBuilder>(mesher);
  }
  else if (stage == "partition")
  {
    last = agstest::StageOf<vtkVirtualFacePartitioner>(mesher);
  }
  else if (stage == "mesh")
  {
    last = mesher;
  }
  else
  {
    std::cerr << "no stage " << stage << ": give diagram, partition or mesh\n";
    return EXIT_FAILURE;
  }
  last->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
  if (output->GetNumberOfPoints() == 0)
  {
    std::cerr << "the stages produced no output for " << argv[1] << "\n";
    return EXIT_FAILURE;
  }

  const std::string baselinePath = argv[3];
  if (!std::ifstream(baselinePath).good())
  {
    const std::string candidate = std::string(argv[4]) + "/" +
      baselinePath.substr(baselinePath.find_last_of('/') + 1);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(candidate.c_str());
    writer->SetInputData(output);
    writer->SetDataModeToAscii();
    writer->Write();
    std::cerr << "no baseline " << baselinePath << "; wrote the output to " << candidate
              << ": inspect it, then copy it to Data/Baseline/\n";
    return EXIT_FAILURE;
  }
  std::string why;
  if (!agstest::SamePolyData(output, agstest::ReadPolyData(baselinePath), 1e-9, why))
  {
    std::cerr << argv[1] << " differs from " << baselinePath << ": " << why << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
