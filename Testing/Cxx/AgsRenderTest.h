// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsRenderTest.h
 * @brief The image-regression part shared by the C++ image tests: lookup tables for the
 * project's categorical arrays and a render-and-compare against the `-V` baseline.
 */
#ifndef AgsRenderTest_h
#define AgsRenderTest_h

#include "AgsTestUtilities.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"

#include "vtkCamera.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cstdlib>
#include <string>
#include <vector>

namespace agstest
{

/// A lookup table giving value i the colour colors[i].
inline vtkSmartPointer<vtkLookupTable> Categories(const std::vector<std::array<double, 3>>& colors)
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(static_cast<vtkIdType>(colors.size()));
  table->SetTableRange(0, static_cast<double>(colors.size() - 1));
  for (std::size_t i = 0; i < colors.size(); ++i)
  {
    table->SetTableValue(static_cast<vtkIdType>(i), colors[i][0], colors[i][1], colors[i][2]);
  }
  table->Build();
  return table;
}

/// VertexKind 0..6: boundary grey, corner blue, reflex red, virtual reflex orange, pair
/// violet, interior green, bridge brown.
inline vtkSmartPointer<vtkLookupTable> VertexKindColors()
{
  return Categories({ { 0.55, 0.55, 0.55 }, { 0.15, 0.35, 0.85 }, { 0.85, 0.1, 0.1 },
    { 1.0, 0.6, 0.0 }, { 0.55, 0.2, 0.75 }, { 0.1, 0.6, 0.2 }, { 0.5, 0.3, 0.1 } });
}

/// VirtualFaceColor colours: 8 categories for its values 0..7 (it takes at most 6), distant
/// from each other (for a mapper with the scalar range 0..7).
inline vtkSmartPointer<vtkLookupTable> VirtualFaceColors()
{
  auto colors = Categories({ { 0.65, 0.81, 0.89 }, { 0.70, 0.87, 0.54 }, { 0.98, 0.60, 0.60 },
    { 0.99, 0.75, 0.44 }, { 0.79, 0.70, 0.84 }, { 1.0, 1.0, 0.6 }, { 0.69, 0.35, 0.16 },
    { 0.12, 0.47, 0.71 } });
  colors->SetIndexedLookup(false);
  return colors;
}

/// A mapper colouring the polygons of `output` by their VirtualFaceColor cell data, as
/// ParaView shows stages 3 and 4 by default, with VirtualFaceColors.
inline vtkSmartPointer<vtkPolyDataMapper> VirtualFaceMapper(vtkAlgorithmOutput* output)
{
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(output);
  mapper->SetLookupTable(VirtualFaceColors());
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarRange(0, 7);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("VirtualFaceColor");
  return mapper;
}

/// Stages 1 and 2 on the face file at the element size, not yet updated.
inline vtkSmartPointer<vtkNotchDiagramBuilder> DiagramPipeline(
  const std::string& face, double elementSize, int diagramType = vtkNotchDiagramBuilder::NOTCH)
{
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(ReadPolyData(face));
  marker->SetElementSize(elementSize);
  auto diagram = vtkSmartPointer<vtkNotchDiagramBuilder>::New();
  diagram->SetInputConnection(marker->GetOutputPort()); // keeps the marker alive
  diagram->SetDiagramType(diagramType);
  return diagram;
}

/// Renders on white with a parallel camera and compares with the baseline named by -V.
inline int RenderAndCompare(vtkRenderer* renderer, int argc, char* argv[])
{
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

} // namespace agstest

#endif
