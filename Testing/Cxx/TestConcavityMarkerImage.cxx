// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression of vtkConcavityMarker: loops in grey, corners blue, reflex vertices red,
// virtual reflex vertices orange.
// Usage: TestConcavityMarkerImage <face.vtp> <element size> -T <temp dir> -V <baseline.png>
#include "AgsRenderTest.h"
#include "AgsTestUtilities.h"
#include "vtkConcavityMarker.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " face.vtp element_size -T dir -V baseline.png\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> face = agstest::ReadPolyData(argv[1]);
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(face);
  marker->SetElementSize(std::atof(argv[2]));
  marker->Update();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(marker->GetOutputPort());
  mapper->SetLookupTable(agstest::VertexKindColors());
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarRange(0, 6);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("VertexKind");
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(9);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->SetLineWidth(2);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  return agstest::RenderAndCompare(renderer, argc, argv);
}
