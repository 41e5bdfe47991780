// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression of vtkVirtualFacePartitioner: the virtual faces coloured by their id,
// with their edges.
// Usage: TestVirtualFacesImage <face.vtp> <element size> -T <dir> -V <baseline.png>
#include "AgsRenderTest.h"
#include "vtkVirtualFacePartitioner.h"

#include "vtkActor.h"
#include "vtkExtractEdges.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTriangleFilter.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " face.vtp element_size -T dir -V baseline.png\n";
    return EXIT_FAILURE;
  }
  auto diagram = agstest::DiagramPipeline(argv[1], std::atof(argv[2]));
  vtkNew<vtkVirtualFacePartitioner> partition;
  partition->SetInputConnection(diagram->GetOutputPort());
  partition->Update();

  // Faces triangulated (they need not be convex next to a concave bend), their edges apart.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(partition->GetOutputPort());
  const auto mapper = agstest::VirtualFaceMapper(triangles->GetOutputPort());
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(1, 1);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkExtractEdges> edges;
  edges->SetInputConnection(partition->GetOutputPort());
  vtkNew<vtkPolyDataMapper> edgeMapper;
  edgeMapper->SetInputConnection(edges->GetOutputPort());
  edgeMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> edgeActor;
  edgeActor->SetMapper(edgeMapper);
  edgeActor->GetProperty()->SetColor(0.2, 0.2, 0.2);
  edgeActor->GetProperty()->SetLineWidth(1.5);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddActor(edgeActor);
  return agstest::RenderAndCompare(renderer, argc, argv);
}
