// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression of vtkSubmapTFIMesher after the three other stages: the quads coloured
// by their virtual face, with their edges. With target sizes, the face's loop is first cut
// into one input cell per segment, and the segments named get a TargetSize (anisotropy).
// Usage: TestSubmapMeshImage <face.vtp> <element size> [segment=size,...] -T <dir> -V <baseline.png>
#include "AgsRenderTest.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{

/// "3=0.5,7=2" as segment index to size.
std::map<vtkIdType, double> ParseSizes(const std::string& text)
{
  std::map<vtkIdType, double> sizes;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    const std::size_t equals = item.find('=');
    sizes[std::stoll(item.substr(0, equals))] = std::stod(item.substr(equals + 1));
  }
  return sizes;
}

/// The face's first loop as one two-point line cell per segment, with a TargetSize.
vtkSmartPointer<vtkPolyData> WithTargetSizes(vtkPolyData* face, const std::map<vtkIdType, double>& sizes)
{
  vtkNew<vtkIdList> loop;
  face->GetLines()->GetCellAtId(0, loop);
  auto cut = vtkSmartPointer<vtkPolyData>::New();
  cut->SetPoints(face->GetPoints());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> targetSize;
  targetSize->SetName("TargetSize");
  const vtkIdType segments = loop->GetNumberOfIds() - 1; // the last id closes the loop
  for (vtkIdType k = 0; k < segments; ++k)
  {
    const vtkIdType ids[] = { loop->GetId(k), loop->GetId(k + 1) };
    lines->InsertNextCell(2, ids);
    const auto size = sizes.find(k);
    targetSize->InsertNextValue(size == sizes.end() ? 0.0 : size->second);
  }
  cut->SetLines(lines);
  cut->GetCellData()->AddArray(targetSize);
  return cut;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " face.vtp element_size [segment=size,...] -T dir -V baseline.png\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> face = agstest::ReadPolyData(argv[1]);
  if (argc > 3 && argv[3][0] != '-')
  {
    face = WithTargetSizes(face, ParseSizes(argv[3]));
  }
  const vtkSmartPointer<vtkSubmapTFIMesher> mesher = agstest::MeshPipeline(face, std::atof(argv[2]));
  mesher->Update();

  const auto mapper = agstest::VirtualFaceMapper(mesher->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.2, 0.2, 0.2);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  return agstest::RenderAndCompare(renderer, argc, argv);
}
