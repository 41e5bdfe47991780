// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression of vtkConcavityMarker: loops in grey, corners blue, reflex vertices red,
// virtual reflex vertices orange.
// Usage: TestConcavityMarkerImage <face.vtp> <element size> -T <temp dir> -V <baseline.png>
#include "AgsTestUtilities.h"
#include "vtkConcavityMarker.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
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

  vtkNew<vtkLookupTable> kinds;
  kinds->SetNumberOfTableValues(4);
  kinds->SetTableRange(0, 3);
  kinds->SetTableValue(0, 0.55, 0.55, 0.55);
  kinds->SetTableValue(1, 0.15, 0.35, 0.85);
  kinds->SetTableValue(2, 0.85, 0.1, 0.1);
  kinds->SetTableValue(3, 1.0, 0.6, 0.0);
  kinds->Build();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(marker->GetOutputPort());
  mapper->SetLookupTable(kinds);
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarRange(0, 3);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("VertexKind");
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(9);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->SetLineWidth(2);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
