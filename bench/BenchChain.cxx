// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 1 to 3 as VTK filters, run once each on one face (a cold run: the process's first),
// wall time per stage and the process's peak memory after each: the measure of issue 11's
// targets at 10^6 vertices (run it under /usr/bin/time -v, perf or callgrind), with the CPU
// time of the calling thread (on two free cores, about the wall time; on a loaded machine,
// the measure to compare builds by, as it leaves out waits for a core). With
// BENCH_TRACE set, each progress event more than 15 ms after the last is printed with the
// wall and calling-thread CPU time between them (what of a stage runs on one thread); with
// BENCH_WRITE=<folder>, the three outputs are written there as ASCII .vtp, to compare builds.
// Usage: BenchChain skyline <vertices> [dent] | BenchChain holes <holes> [round] |
// BenchChain star <vertices> [notch] (bench/Slanted.h's star, by default in the dent diagram) |
// BenchChain staircase <vertices> [dent]
#include "Plates.h"
#include "Skyline.h"
#include "SkylinePolyData.h"
#include "Slanted.h"
#include "Staircase.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkConcavityMarker.h"
#include "vtkNew.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkVirtualFacePartitioner.h"
#include "vtkXMLPolyDataWriter.h"

#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// The heap in use now (what the outputs kept so far hold, and the input).
double HeapInUseMiB()
{
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
}

/// CPU time of the calling thread: what a stage spends on it, not on its workers.
double ThreadSeconds()
{
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double WallSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The clocks at the last progress event printed.
struct TraceMark
{
  double wall;
  double cpu;
};

/// BENCH_TRACE's observer of a stage's ProgressEvent; the client data is a TraceMark.
void PrintProgress(vtkObject* caller, unsigned long, void* client, void* data)
{
  auto* last = static_cast<TraceMark*>(client);
  const double wall = WallSeconds();
  const double cpu = ThreadSeconds();
  if (wall - last->wall > 0.015)
  {
    std::printf("  %-28s %.3f  +%.1f ms wall  +%.1f ms cpu  heap %.0f MiB\n", caller->GetClassName(),
      *static_cast<double*>(data), 1e3 * (wall - last->wall), 1e3 * (cpu - last->cpu), HeapInUseMiB());
    *last = { wall, cpu };
  }
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr,
      "Usage: BenchChain skyline <vertices> [dent] | BenchChain holes <holes> [round] | BenchChain star <vertices> [notch] | "
      "BenchChain staircase <vertices> [dent]\n");
    return 2;
  }
  const std::size_t count = std::strtoull(argv[2], nullptr, 10);
  const bool holes = std::strcmp(argv[1], "holes") == 0;
  const bool round = holes && argc > 3 && std::strcmp(argv[3], "round") == 0;
  const bool star = std::strcmp(argv[1], "star") == 0;
  const char* const option = argc > 3 ? argv[3] : "";
  const bool dent = star ? std::strcmp(option, "notch") != 0 : std::strcmp(option, "dent") == 0;
  std::printf("heap in use before: %.0f MiB\n", HeapInUseMiB());
  vtkSmartPointer<vtkPolyData> input = holes
    ? ags::bench::LoopsPolyData(ags::bench::RoundPlateWithHoles(100000, count, round))
    : ags::bench::SkylinePolyData(star ? ags::bench::Star(count / 2)
        : std::strcmp(argv[1], "staircase") == 0 ? ags::bench::Staircase(count / 2)
                                                  : ags::bench::Skyline(count));
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(input);
  marker->SetElementSize(holes ? ags::bench::HoleElementSize(round) : 10.0);
  vtkNew<vtkNotchDiagramBuilder> builder;
  builder->SetInputConnection(marker->GetOutputPort());
  builder->SetSmoothHoleSplits(holes ? ags::bench::HoleSplits(round) : 4);
  builder->SetDiagramType(dent ? vtkNotchDiagramBuilder::DENT : vtkNotchDiagramBuilder::NOTCH);
  vtkNew<vtkVirtualFacePartitioner> partitioner;
  partitioner->SetInputConnection(builder->GetOutputPort());
  vtkAlgorithm* stages[3] = { marker, builder, partitioner };
  double total = 0.0;
  TraceMark last{ WallSeconds(), ThreadSeconds() };
  if (std::getenv("BENCH_TRACE"))
  {
    for (vtkAlgorithm* stage : stages)
    {
      vtkNew<vtkCallbackCommand> command;
      command->SetCallback(PrintProgress);
      command->SetClientData(&last);
      stage->AddObserver(vtkCommand::ProgressEvent, command);
    }
  }
  for (int s = 0; s < 3; ++s)
  {
    last = { WallSeconds(), ThreadSeconds() };
    const TraceMark start = last;
    stages[s]->Update();
    const double seconds = WallSeconds() - start.wall;
    total += seconds;
    std::printf("stage %d: %.1f ms, calling thread %.1f ms CPU, peak %.0f MiB, "
                "heap in use after it %.0f MiB\n",
      s + 1, 1e3 * seconds, 1e3 * (ThreadSeconds() - start.cpu), PeakMemoryMiB(), HeapInUseMiB());
  }
  std::printf("stages 1-3: %.1f ms\n", 1e3 * total);
  if (const char* folder = std::getenv("BENCH_WRITE"))
  {
    for (int s = 0; s < 3; ++s)
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputConnection(stages[s]->GetOutputPort());
      writer->SetDataModeToAscii();
      writer->SetFileName((std::string(folder) + "/stage" + std::to_string(s + 1) + ".vtp").c_str());
      writer->Write();
    }
  }
  return 0;
}
