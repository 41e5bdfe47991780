// SPDX-License-Identifier: GPL-3.0-or-later
// How soon vtkSubmapMesh returns after an abort request, on a rectilinear skyline: runs
// aborted from another thread at given moments, as ParaView's Cancel would, each timed from
// the request to the return of Update, with the longest wait between two progress events of
// the run (how long a request may wait to be seen there); last, an abort from the first
// progress event. Prints a Markdown table. With --beside-a-small-one the input is two
// faces, a skyline of a twentieth of the vertices first, then the skyline, on 2 threads: the
// calling thread takes the small one (the other thread starts after it), and once done must
// go on seeing requests while the other thread meshes the large one.
// Usage: BenchAbort [--beside-a-small-one] [vertices] [element size] [request seconds ...]
#include "SkylinePolyData.h"
#include "Skyline.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSubmapMesh.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to)
{
  return std::chrono::duration<double>(to - from).count();
}

/// The progress at which each stage starts: the shares vtkSubmapMesh gives them.
constexpr double StageStarts[] = { 0.0, 0.1, 0.3, 0.4 };
const char* const StageNames[] = { "1 marker", "2 diagram", "3 partition", "4 mesher" };

const char* StageAt(double progress)
{
  int stage = 0;
  while (stage < 3 && progress >= StageStarts[stage + 1])
  {
    ++stage;
  }
  return StageNames[stage];
}

/// Records the latest progress and the longest wait between two progress events (the
/// longest an abort request can wait to be seen); with AbortOnFirst, asks the filter to
/// stop at the first event.
class ProgressLog : public vtkCommand
{
public:
  static ProgressLog* New() { return new ProgressLog; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    const double progress = *static_cast<double*>(callData);
    const auto now = Clock::now();
    if (this->Events > 0 && Seconds(this->Last, now) > this->LongestGap)
    {
      this->LongestGap = Seconds(this->Last, now);
      this->GapFrom = this->Progress;
      this->GapTo = progress;
    }
    ++this->Events;
    this->Last = now;
    this->Progress = progress;
    if (this->AbortOnFirst && this->Events == 1)
    {
      this->RequestTime = now;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  std::atomic<double> Progress{ 0.0 };
  long Events = 0;
  Clock::time_point Last;
  double LongestGap = 0.0;
  double GapFrom = 0.0;
  double GapTo = 0.0;
  bool AbortOnFirst = false;
  Clock::time_point RequestTime;
};

/// Counts errors, which an abort must not give.
class ErrorCount : public vtkCommand
{
public:
  static ErrorCount* New() { return new ErrorCount; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

vtkSmartPointer<vtkSubmapMesh> Filter(vtkPolyData* input, double elementSize, int threads)
{
  auto filter = vtkSmartPointer<vtkSubmapMesh>::New();
  filter->SetInputData(input);
  filter->SetElementSize(elementSize);
  filter->SetNumberOfThreads(threads);
  return filter;
}
} // namespace

int main(int argc, char* argv[])
{
  const bool besideASmallOne = argc > 1 && std::string(argv[1]) == "--beside-a-small-one";
  const int sizeArgument = besideASmallOne ? 2 : 1;
  const std::size_t vertices = argc > sizeArgument ? std::strtoul(argv[sizeArgument], nullptr, 10) : 1000000;
  const double elementSize = argc > sizeArgument + 1 ? std::atof(argv[sizeArgument + 1]) : 10.0;
  std::vector<double> requests;
  for (int a = sizeArgument + 2; a < argc; ++a)
  {
    requests.push_back(std::atof(argv[a]));
  }
  if (requests.empty())
  {
    requests = { 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0 };
  }
  std::vector<ags::Point2> small = ags::bench::Skyline(vertices / 20);
  for (ags::Point2& p : small)
  {
    p.y -= 20.0; // below the large one
  }
  const vtkSmartPointer<vtkPolyData> input = besideASmallOne
    ? ags::bench::LoopsPolyData({ small, ags::bench::Skyline(vertices) })
    : ags::bench::SkylinePolyData(ags::bench::Skyline(vertices));
  const int threads = besideASmallOne ? 2 : 0;

  std::printf("vtkSubmapMesh on a skyline of %zu vertices%s, ElementSize %g, aborted from another "
              "thread (as a GUI's Cancel) at the given time after Update starts\n\n",
    vertices, besideASmallOne ? " beside one of a twentieth (two faces, 2 threads)" : "", elementSize);
  std::printf("| requested at s | stage running | returned after s | output points | errors | "
              "progress events | longest gap between events s (progress from .. to) |\n");
  std::printf("|---:|---|---:|---:|---:|---:|---|\n");
  for (const double at : requests)
  {
    vtkSmartPointer<vtkSubmapMesh> filter = Filter(input, elementSize, threads);
    vtkNew<ProgressLog> progress;
    vtkNew<ErrorCount> errors;
    filter->AddObserver(vtkCommand::ProgressEvent, progress);
    filter->AddObserver(vtkCommand::ErrorEvent, errors);
    Clock::time_point requested;
    double progressAtRequest = 0.0;
    const auto start = Clock::now();
    std::thread cancel([&] {
      std::this_thread::sleep_until(start + std::chrono::duration<double>(at));
      requested = Clock::now();
      progressAtRequest = progress->Progress;
      filter->SetAbortExecute(1);
    });
    filter->Update();
    const auto returned = Clock::now();
    cancel.join();
    const bool finished = returned < requested;
    std::printf("| %.2f | %s | %s | %lld | %d | %ld | %.3f (%.3f .. %.3f) |\n", at,
      finished ? "(finished)" : StageAt(progressAtRequest),
      finished ? "-" : std::to_string(Seconds(requested, returned)).c_str(),
      static_cast<long long>(filter->GetOutput()->GetNumberOfPoints()), errors->Count,
      progress->Events, progress->LongestGap, progress->GapFrom, progress->GapTo);
  }

  vtkSmartPointer<vtkSubmapMesh> firstRun = Filter(input, elementSize, threads);
  vtkNew<ProgressLog> firstLog;
  firstLog->AbortOnFirst = true;
  firstRun->AddObserver(vtkCommand::ProgressEvent, firstLog);
  firstRun->Update();
  std::printf("\nAborted at the first progress event: returned after %.4f s, output points %lld\n",
    Seconds(firstLog->RequestTime, Clock::now()),
    static_cast<long long>(firstRun->GetOutput()->GetNumberOfPoints()));
  return 0;
}
