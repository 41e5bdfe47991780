// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression of vtkNotchDiagramBuilder: boundary in grey, split lines in violet
// (candidates, when shown, in light grey), vertices coloured by VertexKind.
// Usage: TestNotchDiagramImage <face.vtp> <element size> <notch|dent> -T <dir> -V <baseline.png>
#include "AgsRenderTest.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: " << argv[0] << " face.vtp element_size notch|dent -T dir -V baseline.png\n";
    return EXIT_FAILURE;
  }
  auto diagram = agstest::DiagramPipeline(argv[1], std::atof(argv[2]),
    std::strcmp(argv[3], "dent") == 0 ? vtkNotchDiagramBuilder::DENT : vtkNotchDiagramBuilder::NOTCH);
  diagram->Update();
  vtkPolyData* output = diagram->GetOutput();

  // Lines coloured by EdgeKind, vertices (the vertex cells) by VertexKind.
  // The line cells alone, with their EdgeKind (cell data lists the vertex cells first).
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(output->GetPoints());
  lines->SetLines(output->GetLines());
  vtkNew<vtkUnsignedCharArray> edgeKind;
  edgeKind->SetName("EdgeKind");
  vtkDataArray* allKinds = output->GetCellData()->GetArray("EdgeKind");
  for (vtkIdType c = output->GetNumberOfVerts(); c < output->GetNumberOfCells(); ++c)
  {
    edgeKind->InsertNextValue(static_cast<unsigned char>(allKinds->GetTuple1(c)));
  }
  lines->GetCellData()->AddArray(edgeKind);
  vtkNew<vtkPolyDataMapper> lineMapper;
  lineMapper->SetInputData(lines);
  lineMapper->SetLookupTable(agstest::Categories(
    { { 0.55, 0.55, 0.55 }, { 0.55, 0.2, 0.75 }, { 0.5, 0.3, 0.1 }, { 0.85, 0.85, 0.85 } }));
  lineMapper->SetColorModeToMapScalars();
  lineMapper->SetScalarRange(0, 3);
  lineMapper->SetScalarModeToUseCellFieldData();
  lineMapper->SelectColorArray("EdgeKind");
  vtkNew<vtkActor> lineActor;
  lineActor->SetMapper(lineMapper);
  lineActor->GetProperty()->SetLineWidth(2);

  vtkNew<vtkPolyData> vertices;
  vertices->SetPoints(output->GetPoints());
  vertices->SetVerts(output->GetVerts());
  vertices->GetPointData()->ShallowCopy(output->GetPointData());
  vtkNew<vtkPolyDataMapper> vertexMapper;
  vertexMapper->SetInputData(vertices);
  vertexMapper->SetLookupTable(agstest::VertexKindColors());
  vertexMapper->SetColorModeToMapScalars();
  vertexMapper->SetScalarRange(0, 6);
  vertexMapper->SetScalarModeToUsePointFieldData();
  vertexMapper->SelectColorArray("VertexKind");
  vtkNew<vtkActor> vertexActor;
  vertexActor->SetMapper(vertexMapper);
  vertexActor->GetProperty()->SetPointSize(9);
  vertexActor->GetProperty()->SetRenderPointsAsSpheres(true);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(lineActor);
  renderer->AddActor(vertexActor);
  return agstest::RenderAndCompare(renderer, argc, argv);
}
