// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 benchmark: the concavity marker on rectilinear skylines of 10^3 .. 10^6 vertices.
// Prints a Markdown table: the core's two steps, the whole VTK filter, time per vertex and
// the process's peak memory. Usage: BenchConcavity [max_vertices] [repetitions]
#include "Concavity.h"
#include "Faces.h"
#include "Skyline.h"

#include "vtkCellArray.h"
#include "vtkConcavityMarker.h"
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

int main(int argc, char* argv[])
{
  const std::size_t maxVertices = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 3;

  std::printf("Stage 1 (vtkConcavityMarker) on skylines, ElementSize %g, median of %d runs, one core\n\n",
    ElementSize, repetitions);
  std::printf("| vertices | reflex | nodes | BuildFaces ms | MarkConcavity ms | core ms | filter ms | ns/vertex (filter) | peak MiB |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n = 1000; n <= maxVertices; n *= 10)
  {
    const std::vector<ags::Point2> outline = ags::bench::Skyline(n);
    ags::InputLoop loop;
    for (const ags::Point2& p : outline)
    {
      loop.points.push_back({ p.x, p.y, 0.0 });
    }
    const std::vector<ags::InputLoop> loops{ loop };
    ags::ConcavityOptions options;
    options.elementSize = ElementSize;

    std::vector<ags::Face> faces;
    ags::ConcavityResult result;
    const double build = MedianSeconds(repetitions, [&] { faces = ags::BuildFaces(loops, false); });
    const double mark =
      MedianSeconds(repetitions, [&] { result = ags::MarkConcavity(faces, options); });
    std::size_t nodes = 0;
    for (const ags::MarkedLoop& marked : result.faces.front().loops)
    {
      nodes += marked.nodes.size();
    }

    vtkNew<vtkPolyData> input;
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
    vtkNew<vtkConcavityMarker> marker;
    marker->SetInputData(input);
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
  return 0;
}
