// SPDX-License-Identifier: GPL-3.0-or-later
// Data regression of vtkConcavityMarker against a baseline .vtp (points, cells, and the
// baseline's point, cell and field arrays, with a tolerance; arrays added since are not
// compared). Without a baseline, the output is written to the
// temporary directory for inspection and the test fails.
// Usage: TestConcavityMarkerBaseline <face.vtp> <element size> <baseline.vtp> <temp dir>
#include "AgsTestUtilities.h"
#include "vtkConcavityMarker.h"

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
    std::cerr << "usage: " << argv[0] << " face.vtp element_size baseline.vtp temp_dir\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(agstest::ReadPolyData(argv[1]));
  marker->SetElementSize(std::atof(argv[2]));
  marker->Update();
  vtkPolyData* output = marker->GetOutput();
  if (output->GetNumberOfPoints() == 0)
  {
    std::cerr << "the marker produced no output for " << argv[1] << "\n";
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
