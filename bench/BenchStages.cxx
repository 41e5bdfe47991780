// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 1 to 3 on rectilinear skylines: the concavity marker on 10^3 .. 10^6 vertices, the
// notch diagram and the virtual face partitioner on 10^3 .. 10^5; stages 1 and 2 on plates
// with 10^2 .. 10^4 holes; stages 1 to 3 on staircases of 10^3 .. 1.6 10^4 steps, on a
// round plate of 10^5 vertices with 10^2 .. 10^4 holes, and on sawtooths and stars (in the
// notch and the dent diagram) of 10^3 .. 10^5 vertices (slanted edges and lines). Prints
// Markdown tables: the core's steps, the whole VTK filter, time per vertex and the process's
// peak memory.
// Usage: BenchStages [max_vertices_stage_1] [repetitions] [max_vertices_stage_2] [max_holes]
//   [max_staircase_steps] [max_slanted_vertices]
#include "Concavity.h"
#include "Faces.h"
#include "NotchDiagram.h"
#include "BenchTiming.h"
#include "Skyline.h"
#include "Plates.h"
#include "Slanted.h"
#include "Staircase.h"
#include "SkylinePolyData.h"

#include "vtkCellArray.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkVirtualFacePartitioner.h"
#include "vtkFieldData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace
{
using ags::bench::HoleElementSize;
using ags::bench::HolePitch;
using ags::bench::HoleSplits;
using ags::bench::MedianSeconds;
using ags::bench::PlateWithHoles;
using ags::bench::RoundPlateWithHoles;

constexpr double ElementSize = 10.0; // as faces.json gives for skyline_200

double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}
} // namespace

std::vector<ags::InputLoop> InputLoops(const std::vector<std::vector<ags::Point2>>& outlines)
{
  std::vector<ags::InputLoop> loops(outlines.size());
  for (std::size_t i = 0; i < outlines.size(); ++i)
  {
    for (const ags::Point2& p : outlines[i])
    {
      loops[i].points.push_back({ p.x, p.y, 0.0 });
    }
  }
  return loops;
}

void BenchNotchDiagram(std::size_t maxVertices, int repetitions)
{
  std::printf("\nStages 2 and 3 (vtkNotchDiagramBuilder, vtkVirtualFacePartitioner) on the same skylines, median of %d runs; stage 2 on every core but in the 1-thread column, stage 3 on one\n\n",
    repetitions);
  std::printf("| vertices | reflex | split lines | parts | dent parts | core ms, 1 thread | core ms | filter ms | ns/vertex (filter) | stage 3 filter ms | virtual faces | peak MiB |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n = 1000; n <= maxVertices; n *= 10)
  {
    const std::vector<ags::Point2> outline = ags::bench::Skyline(n);
    ags::ConcavityOptions marking;
    marking.elementSize = ElementSize;
    const ags::ConcavityResult marked =
      ags::MarkConcavity(ags::BuildFaces(InputLoops({ outline }), false), marking);
    ags::NotchDiagramOptions options;
    options.elementSize = ElementSize;
    ags::NotchDiagram diagram;
    options.threads = 1;
    const double singleThread = MedianSeconds(
      repetitions, [&] { diagram = ags::BuildNotchDiagram(marked.faces.front(), options); });
    options.threads = 0;
    const double core = MedianSeconds(
      repetitions, [&] { diagram = ags::BuildNotchDiagram(marked.faces.front(), options); });
    options.type = ags::DiagramType::Dent;
    const ags::NotchDiagram dent = ags::BuildNotchDiagram(marked.faces.front(), options);

    vtkNew<vtkConcavityMarker> marker;
    marker->SetInputData(ags::bench::SkylinePolyData(outline));
    marker->SetElementSize(ElementSize);
    marker->Update();
    vtkNew<vtkNotchDiagramBuilder> builder;
    builder->SetInputConnection(marker->GetOutputPort());
    const double filter = MedianSeconds(repetitions, [&] {
      builder->Modified();
      builder->Update();
    });
    vtkNew<vtkVirtualFacePartitioner> partitioner;
    partitioner->SetInputConnection(builder->GetOutputPort());
    const double partition = MedianSeconds(repetitions, [&] {
      partitioner->Modified();
      partitioner->Update();
    });
    const double virtualFaces =
      partitioner->GetOutput()->GetFieldData()->GetArray("VirtualFaceCount")->GetTuple1(0);
    std::printf("| %zu | %zu | %zu | %zu | %zu | %.1f | %.1f | %.1f | %.0f | %.1f | %.0f | %.0f |\n",
      outline.size(), diagram.reflexCount, diagram.splitLines.size(), diagram.partCount,
      dent.partCount, 1e3 * singleThread, 1e3 * core, 1e3 * filter, 1e9 * filter / static_cast<double>(outline.size()),
      1e3 * partition, virtualFaces, PeakMemoryMiB());
    std::fflush(stdout);
  }
}

/// "-", or the growth of `value` from the row of `rows` whose key is a tenth of `key`
/// (linear cost: 1).
std::string GrowthFromATenth(
  const std::vector<std::pair<std::size_t, double>>& rows, std::size_t key, double value)
{
  const auto tenth = std::find_if(rows.begin(), rows.end(),
    [&](const std::pair<std::size_t, double>& row) { return 10 * row.first == key; });
  char growth[32] = "-";
  if (tenth != rows.end())
  {
    std::snprintf(growth, sizeof growth, "%.2f", value / tenth->second);
  }
  return growth;
}

void BenchHoles(std::size_t maxHoles, int repetitions)
{
  std::printf("\nMultiloop plates (the cores of stages 1 and 2), median of %d runs, stage 2 on every core\n\n", repetitions);
  std::printf("| holes | kind | ElementSize | reflex | split lines | bridges | parts | stage 1 ms | stage 2 ms |\n");
  std::printf("|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t k = 10; k * k <= maxHoles; k = k < 30 ? k * 3 + 2 : k * 3 + 4)
  {
    for (const bool round : { false, true })
    {
      const std::vector<ags::InputLoop> loops = InputLoops(PlateWithHoles(k, round));
      const double elementSize = HoleElementSize(round);
      ags::ConcavityOptions marking;
      marking.elementSize = elementSize;
      ags::ConcavityResult marked;
      const double stage1 = MedianSeconds(repetitions,
        [&] { marked = ags::MarkConcavity(ags::BuildFaces(loops, false), marking); });
      ags::NotchDiagramOptions options;
      options.elementSize = elementSize;
      options.smoothHoleSplits = HoleSplits(round);
      ags::NotchDiagram diagram;
      const double stage2 = MedianSeconds(
        repetitions, [&] { diagram = ags::BuildNotchDiagram(marked.faces.front(), options); });
      std::printf("| %zu | %s | %g | %zu | %zu | %zu | %zu | %.1f | %.1f |\n", k * k,
        round ? "round, unsplit" : "square", elementSize, diagram.reflexCount, diagram.splitLines.size(),
        diagram.bridges.size(), diagram.partCount, 1e3 * stage1, 1e3 * stage2);
      std::fflush(stdout);
    }
  }
}

/// Stages 1 to 3 as VTK filters on one input, each stage timed on its own (the median of
/// `repetitions` runs, its input up to date).
struct TimedStages
{
  vtkNew<vtkConcavityMarker> marker;
  vtkNew<vtkNotchDiagramBuilder> builder;
  vtkNew<vtkVirtualFacePartitioner> partitioner;
  double seconds[3] = { 0, 0, 0 };

  TimedStages(vtkPolyData* input, double elementSize, int smoothHoleSplits, int repetitions,
    int diagramType = vtkNotchDiagramBuilder::NOTCH)
  {
    this->marker->SetInputData(input);
    this->marker->SetElementSize(elementSize);
    this->builder->SetInputConnection(this->marker->GetOutputPort());
    this->builder->SetSmoothHoleSplits(smoothHoleSplits);
    this->builder->SetDiagramType(diagramType);
    this->partitioner->SetInputConnection(this->builder->GetOutputPort());
    vtkAlgorithm* stages[3] = { this->marker, this->builder, this->partitioner };
    for (int s = 0; s < 3; ++s)
    {
      this->seconds[s] = MedianSeconds(repetitions, [&] {
        stages[s]->Modified();
        stages[s]->Update();
      });
    }
  }
  double Total() const { return this->seconds[0] + this->seconds[1] + this->seconds[2]; }
  static double Field(vtkAlgorithm* stage, const char* name)
  {
    return vtkPolyData::SafeDownCast(stage->GetOutputDataObject(0))->GetFieldData()->GetArray(name)->GetTuple1(0);
  }
};

/// Stages 1 to 3 (the VTK filters) on staircases, with the growth of the time per vertex
/// from a tenth of the size, where the table has it (linear cost: 1).
void BenchStaircases(std::size_t maxSteps, int repetitions)
{
  std::printf("\nStages 1 to 3 (the filters) on staircases of steps of 20, ElementSize %g, median of %d runs; stage 2 on every core\n\n",
    ElementSize, repetitions);
  std::printf("| steps | vertices | reflex | split lines | stage 1 ms | stage 2 ms | stage 3 ms | stages 1-3 ms | ns/vertex | growth from a tenth |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<std::pair<std::size_t, double>> perVertex; // steps, ns per vertex
  for (std::size_t steps : { 1000, 1600, 2000, 4000, 8000, 10000, 16000 })
  {
    if (steps > maxSteps)
    {
      break;
    }
    const std::vector<ags::Point2> outline = ags::bench::Staircase(steps);
    const TimedStages run(ags::bench::SkylinePolyData(outline), ElementSize, 4, repetitions);
    const double ns = 1e9 * run.Total() / static_cast<double>(outline.size());
    const std::string growth = GrowthFromATenth(perVertex, steps, ns);
    perVertex.emplace_back(steps, ns);
    std::printf("| %zu | %zu | %.0f | %.0f | %.1f | %.1f | %.1f | %.1f | %.0f | %s |\n", steps,
      outline.size(), TimedStages::Field(run.marker, "ReflexCount"),
      TimedStages::Field(run.builder, "SplitLineCount"), 1e3 * run.seconds[0], 1e3 * run.seconds[1],
      1e3 * run.seconds[2], 1e3 * run.Total(), ns, growth.c_str());
    std::fflush(stdout);
  }
}

/// Stages 1 to 3 (the VTK filters) on faces whose edges and lines are slanted: sawtooths of
/// 10^3 .. `maxVertices` vertices and stars of up to a tenth of that, in the notch diagram
/// and in the dent diagram, with the growth of the time per vertex. A star's notch lines run
/// across its core and cross each other: its output grows with the square of the spikes (a
/// star of 10^4 vertices takes 18-38 s); its dent lines stop at earlier ones.
void BenchSlanted(std::size_t maxVertices, int repetitions)
{
  std::printf("\nStages 1 to 3 (the filters) on sawtooths and stars, teeth and spikes 20 wide, ElementSize %g, median of %d runs; stage 2 on every core\n\n",
    ElementSize, repetitions);
  std::printf("| face | vertices | reflex | split lines | stage 3 points | stage 1 ms | stage 2 ms | stage 3 ms | stages 1-3 ms | ns/vertex | growth from a tenth |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  struct Family
  {
    const char* name;
    bool star;
    int diagramType;
  };
  for (const Family family : { Family{ "sawtooth", false, vtkNotchDiagramBuilder::NOTCH },
         Family{ "star", true, vtkNotchDiagramBuilder::NOTCH },
         Family{ "star, dent", true, vtkNotchDiagramBuilder::DENT } })
  {
    const bool star = family.star;
    std::vector<std::pair<std::size_t, double>> perVertex; // vertices, ns per vertex
    for (std::size_t n = 1000; n <= (star ? maxVertices / 10 : maxVertices); n *= 10)
    {
      const std::vector<ags::Point2> outline = star ? ags::bench::Star(n / 2) : ags::bench::Sawtooth(n / 2);
      const TimedStages run(ags::bench::SkylinePolyData(outline), ElementSize, 4, repetitions, family.diagramType);
      const double ns = 1e9 * run.Total() / static_cast<double>(outline.size());
      const std::string growth = GrowthFromATenth(perVertex, n, ns);
      perVertex.emplace_back(n, ns);
      const auto partition = vtkPolyData::SafeDownCast(run.partitioner->GetOutputDataObject(0));
      std::printf("| %s | %zu | %.0f | %.0f | %lld | %.1f | %.1f | %.1f | %.1f | %.0f | %s |\n",
        family.name, outline.size(), TimedStages::Field(run.marker, "ReflexCount"),
        TimedStages::Field(run.builder, "SplitLineCount"),
        static_cast<long long>(partition->GetNumberOfPoints()), 1e3 * run.seconds[0], 1e3 * run.seconds[1],
        1e3 * run.seconds[2], 1e3 * run.Total(), ns, growth.c_str());
      std::fflush(stdout);
    }
  }
}

/// Stages 1 to 3 (the VTK filters) on a round plate of 10^5 vertices with 10^2 .. 10^4
/// holes: the containment of holes must not cost holes x vertices. BuildFaces (the core's
/// grouping of loops into faces, where containment is decided) is timed on its own too.
void BenchHolesInALargeLoop(std::size_t maxHoles, int repetitions)
{
  constexpr std::size_t OuterVertices = 100000;
  std::printf("\nStages 1 to 3 (the filters) on a round plate of %zu vertices with holes HolePitch %g apart, median of %d runs; stage 2 on every core\n\n",
    OuterVertices, HolePitch, repetitions);
  std::printf("| holes | kind | ElementSize | vertices | reflex | split lines | bridges | BuildFaces ms | stage 1 ms | stage 2 ms | stage 3 ms | stages 1-3 ms | ns/vertex | growth from a tenth |\n");
  std::printf("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const bool round : { false, true })
  {
    std::vector<std::pair<std::size_t, double>> perVertex; // holes, ns per vertex
    for (std::size_t holes : { 100, 1000, 4000, 10000 })
    {
      if (holes > maxHoles)
      {
        break;
      }
      const std::vector<std::vector<ags::Point2>> outlines =
        RoundPlateWithHoles(OuterVertices, holes, round);
      std::size_t vertices = 0;
      for (const std::vector<ags::Point2>& outline : outlines)
      {
        vertices += outline.size();
      }
      const std::vector<ags::InputLoop> loops = InputLoops(outlines);
      const double buildFaces =
        MedianSeconds(repetitions, [&] { (void)ags::BuildFaces(loops, false); });
      const TimedStages run(ags::bench::LoopsPolyData(outlines), HoleElementSize(round),
        HoleSplits(round), repetitions);
      const double ns = 1e9 * run.Total() / static_cast<double>(vertices);
      const std::string growth = GrowthFromATenth(perVertex, holes, ns);
      perVertex.emplace_back(holes, ns);
      std::printf("| %zu | %s | %g | %zu | %.0f | %.0f | %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f | %s |\n",
        holes, round ? "round, unsplit" : "square", HoleElementSize(round), vertices,
        TimedStages::Field(run.marker, "ReflexCount"), TimedStages::Field(run.builder, "SplitLineCount"),
        TimedStages::Field(run.builder, "BridgeCount"), 1e3 * buildFaces, 1e3 * run.seconds[0],
        1e3 * run.seconds[1], 1e3 * run.seconds[2], 1e3 * run.Total(), ns, growth.c_str());
      std::fflush(stdout);
    }
  }
}

int main(int argc, char* argv[])
{
  const std::size_t maxVertices = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::size_t maxVerticesStage2 = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 100000;
  const std::size_t maxHoles = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 10000;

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
    const std::vector<ags::InputLoop> loops = InputLoops({ outline });
    const double build = MedianSeconds(repetitions, [&] { faces = ags::BuildFaces(loops, false); });
    const double mark =
      MedianSeconds(repetitions, [&] { result = ags::MarkConcavity(faces, options); });
    std::size_t nodes = 0;
    for (const ags::MarkedLoop& marked : result.faces.front().loops)
    {
      nodes += marked.nodes.size();
    }

    vtkNew<vtkConcavityMarker> marker;
    marker->SetInputData(ags::bench::SkylinePolyData(outline));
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
  BenchHoles(maxHoles, repetitions);
  BenchHolesInALargeLoop(maxHoles, repetitions);
  BenchStaircases(argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 16000, repetitions);
  BenchSlanted(argc > 6 ? std::strtoull(argv[6], nullptr, 10) : 100000, repetitions);
  return 0;
}
