// SPDX-License-Identifier: GPL-3.0-or-later
// agsvtk::ForEachItemReporting: once the calling thread, the only one that sends progress
// events and reads the abort flag, is out of items, it goes on sending events while another
// thread finishes its item (a GUI sees Cancel during an event). Here the other thread's item
// waits until the calling thread has sent three events after it ran out of items, so the
// test passes exactly when it keeps reporting; it fails, rather than hangs, after 10 s.
#include "AgsVtkHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyDataAlgorithm.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

namespace
{
std::atomic<int> eventsWhileWaiting{ 0 };
std::atomic<bool> callerOutOfItems{ false };

void CountEvent(vtkObject*, unsigned long, void*, void*)
{
  if (callerOutOfItems.load())
  {
    ++eventsWhileWaiting;
  }
}

/// Waits until `condition` holds, for up to 10 s; whether it held.
template <typename Condition>
bool WaitFor(const Condition& condition)
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition())
  {
    if (std::chrono::steady_clock::now() > deadline)
    {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}
} // namespace

int main()
{
  vtkNew<vtkPolyDataAlgorithm> algorithm;
  vtkNew<vtkCallbackCommand> count;
  count->SetCallback(CountEvent);
  algorithm->AddObserver(vtkCommand::ProgressEvent, count);
  std::atomic<bool> otherStarted{ false };
  std::atomic<bool> otherSawEvents{ false };
  // Two items on two threads, whichever takes which: the calling thread's returns once the
  // other thread has begun its own, which returns once the calling thread has reported
  // three times since its last item.
  agsvtk::ForEachItemReporting(algorithm, 2, 2,
    [&](std::size_t thread, std::size_t, const ags::ProgressCallback&) {
      if (thread == 0)
      {
        WaitFor([&] { return otherStarted.load(); });
        callerOutOfItems = true;
        return;
      }
      otherStarted = true;
      otherSawEvents = WaitFor([&] { return eventsWhileWaiting.load() >= 3; });
    },
    [](std::size_t) {});
  if (!otherStarted.load() || !otherSawEvents.load())
  {
    std::cerr << "the calling thread sent " << eventsWhileWaiting.load()
              << " progress events while the other thread worked (3 expected)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
