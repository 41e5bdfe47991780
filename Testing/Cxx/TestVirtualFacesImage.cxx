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

  // Neighbouring ids get distant colours: 8 categories, id modulo 8.
  auto colors = agstest::Categories({ { 0.65, 0.81, 0.89 }, { 0.70, 0.87, 0.54 },
    { 0.98, 0.60, 0.60 }, { 0.99, 0.75, 0.44 }, { 0.79, 0.70, 0.84 }, { 1.0, 1.0, 0.6 },
    { 0.69, 0.35, 0.16 }, { 0.12, 0.47, 0.71 } });
  colors->SetIndexedLookup(false);
  // Faces triangulated (they need not be convex next to a concave bend), their edges apart.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(partition->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(triangles->GetOutputPort());
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(1, 1);
  mapper->SetLookupTable(colors);
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarRange(0, 7);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("VirtualFaceId");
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
