// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 1 and 2 on rectilinear skylines: the concavity marker on 10^3 .. 10^6 vertices and
// the notch diagram on 10^3 .. 10^5. Prints Markdown tables: the core's steps, the whole VTK
// filter, time per vertex and the process's peak memory.
// Usage: BenchStages [max_vertices_stage_1] [repetitions] [max_vertices_stage_2]
#include "Concavity.h"
#include "Faces.h"
#include "NotchDiagram.h"
#include "Skyline.h"

#include "vtkCellArray.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkFieldData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

namespace
{
constexpr double ElementSize = 10.0; // as faces.json gives for skyline_200

double MedianSeconds(int repetitions, const std::function<void()>& work)
{
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}
} // namespace

/// A skyline as the filters' input: one closed polyline.
vtkSmartPointer<vtkPolyData> SkylinePolyData(const std::vector<ags::Point2>& outline)
{
  auto input = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (const ags::Point2& p : outline)
  {
    ids.push_back(points->InsertNextPoint(p.x, p.y, 0.0));
  }
  ids.push_back(0);
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  input->SetPoints(points);
  input->SetLines(lines);
  return input;
}

std::vector<ags::InputLoop> SkylineLoops(const std::vector<ags::Point2>& outline)
{
  ags::InputLoop loop;
  for (const ags::Point2& p : outline)
  {
    loop.points.push_back({ p.x, p.y, 0.0 });
  }
  return { loop };
}

void BenchNotchDiagram(std::size_t maxVertices, int repetitions)
{
  std::printf("\nStage 2 (vtkNotchDiagramBuilder) on the same skylines, median of %d runs, one core\n\n",
    repetitions);
  std::printf("| vertices | reflex | split lines | parts | dent parts | core ms | filter ms | ns/vertex (filter) | peak MiB |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n = 1000; n <= maxVertices; n *= 10)
  {
    const std::vector<ags::Point2> outline = ags::bench::Skyline(n);
    ags::ConcavityOptions marking;
    marking.elementSize = ElementSize;
    const ags::ConcavityResult marked =
      ags::MarkConcavity(ags::BuildFaces(SkylineLoops(outline), false), marking);
    ags::NotchDiagramOptions options;
    options.elementSize = ElementSize;
    ags::NotchDiagram diagram;
    const double core = MedianSeconds(
      repetitions, [&] { diagram = ags::BuildNotchDiagram(marked.faces.front(), options); });
    options.type = ags::DiagramType::Dent;
    const ags::NotchDiagram dent = ags::BuildNotchDiagram(marked.faces.front(), options);

    vtkNew<vtkConcavityMarker> marker;
    marker->SetInputData(SkylinePolyData(outline));
    marker->SetElementSize(ElementSize);
    marker->Update();
    vtkNew<vtkNotchDiagramBuilder> builder;
    builder->SetInputConnection(marker->GetOutputPort());
    const double filter = MedianSeconds(repetitions, [&] {
      builder->Modified();
      builder->Update();
    });
    std::printf("| %zu | %zu | %zu | %zu | %zu | %.1f | %.1f | %.0f | %.0f |\n", outline.size(),
      diagram.reflexCount, diagram.splitLines.size(), diagram.partCount, dent.partCount,
      1e3 * core, 1e3 * filter, 1e9 * filter / static_cast<double>(outline.size()),
      PeakMemoryMiB());
    std::fflush(stdout);
  }
}

int main(int argc, char* argv[])
{
  const std::size_t maxVertices = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::size_t maxVerticesStage2 = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 100000;

  std::printf("Stage 1 (vtkConcavityMarker) on skylines, ElementSize %g, median of %d runs, one core\n\n",
    ElementSize, repetitions);
  std::printf("| vertices | reflex | nodes | BuildFaces ms | MarkConcavity ms | core ms | filter ms | ns/vertex (filter) | peak MiB |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n = 1000; n <= maxVertices; n *= 10)
  {
    const std::vector<ags::Point2> outline = ags::bench::Skyline(n);
    ags::ConcavityOptions options;
    options.elementSize = ElementSize;

    std::vector<ags::Face> faces;
    ags::ConcavityResult result;
    const std::vector<ags::InputLoop> loops = SkylineLoops(outline);
    const double build = MedianSeconds(repetitions, [&] { faces = ags::BuildFaces(loops, false); });
    const double mark =
      MedianSeconds(repetitions, [&] { result = ags::MarkConcavity(faces, options); });
    std::size_t nodes = 0;
    for (const ags::MarkedLoop& marked : result.faces.front().loops)
    {
      nodes += marked.nodes.size();
    }

    vtkNew<vtkConcavityMarker> marker;
    marker->SetInputData(SkylinePolyData(outline));
    marker->SetElementSize(ElementSize);
    const double filter = MedianSeconds(repetitions, [&] {
      marker->Modified();
      marker->Update();
    });
    const double reflex = marker->GetOutput()->GetFieldData()->GetArray("ReflexCount")->GetTuple1(0);

    std::printf("| %zu | %.0f | %zu | %.1f | %.1f | %.1f | %.1f | %.0f | %.0f |\n", outline.size(),
      reflex, nodes, 1e3 * build, 1e3 * mark, 1e3 * (build + mark), 1e3 * filter,
      1e9 * filter / static_cast<double>(outline.size()), PeakMemoryMiB());
    std::fflush(stdout);
  }
  BenchNotchDiagram(maxVerticesStage2, repetitions);
  return 0;
}
