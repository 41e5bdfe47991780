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
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <unordered_map>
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

/// The share of pixels an image's colours may move from its baseline's (edges drawn a pixel
/// over; a face recoloured is a few percent of the image at least), as compare_images.py's.
constexpr double MaxColourShareDifference = 0.005;

/// Each colour's share of the image's pixels, by colour at 5 bits a channel.
inline std::unordered_map<int, double> ColourShares(vtkImageData* image)
{
  std::unordered_map<int, double> shares;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType pixels = scalars->GetNumberOfTuples();
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    int colour = 0;
    for (int channel = 0; channel < 3; ++channel)
    {
      colour = (colour << 5) | (static_cast<int>(scalars->GetComponent(i, channel)) >> 3);
    }
    shares[colour] += 1.0 / static_cast<double>(pixels);
  }
  return shares;
}

/// The share of pixels whose colour must change for the two images' colour counts to agree:
/// 0 for the same colours in the same amounts, 1 for no colour in common. vtkImageDifference
/// forgives any pixel a colour change below its threshold (105, summed over the channels),
/// so a whole face redrawn in a neighbouring VirtualFaceColor passed vtkRegressionTestImage.
inline double ColourShareDifference(vtkImageData* image, vtkImageData* baseline)
{
  std::unordered_map<int, double> shares = ColourShares(image);
  for (const auto& [colour, share] : ColourShares(baseline))
  {
    shares[colour] -= share;
  }
  double moved = 0.0;
  for (const auto& entry : shares)
  {
    moved += std::abs(entry.second);
  }
  return 0.5 * moved;
}

/// The baseline file named by -V.
inline const char* BaselineArgument(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-V") == 0)
    {
      return argv[i + 1];
    }
  }
  return nullptr;
}

/// Renders on white with a parallel camera and compares with the baseline named by -V: by
/// vtkRegressionTestImage, then by the colours' shares.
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
  if (vtkRegressionTestImage(window) != vtkRegressionTester::PASSED)
  {
    return EXIT_FAILURE;
  }
  const char* baseline = BaselineArgument(argc, argv);
  vtkNew<vtkWindowToImageFilter> screenshot;
  screenshot->SetInput(window);
  screenshot->Update();
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline);
  reader->Update();
  const double moved = ColourShareDifference(screenshot->GetOutput(), reader->GetOutput());
  std::cout << "colours' shares moved from " << baseline << "'s: " << 100.0 * moved << " %\n";
  if (moved > MaxColourShareDifference)
  {
    std::cerr << "ERROR: " << 100.0 * moved << " % of the pixels are in other colours than " << baseline
              << "'s (at most " << 100.0 * MaxColourShareDifference << " %)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

} // namespace agstest

#endif
