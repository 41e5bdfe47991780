// SPDX-License-Identifier: GPL-3.0-or-later
// Progress reporting, and stopping when the callback asks to: the helpers, stage 1, and
// stage 2's search on several threads and its set-up.
#include "CoreTestShapes.h"

#include "InputError.h"
#include "NotchDiagram.h"
#include "Progress.h"
#include "Skyline.h"
#include "Threads.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace
{
using namespace agstest;

TEST(Progress, CallbackReturningFalseMakesMarkConcavityThrowAborted)
{
  const std::vector<ags::Face> faces = ags::BuildFaces(Loops(PlateWithSlots()), false);
  const ags::ProgressCallback stop = [](double) { return false; };
  EXPECT_THROW(ags::MarkConcavity(faces, WithElementSize(5.0), stop), ags::Aborted);
}

TEST(Progress, CallbackReturningFalseMakesBuildFacesThrowAborted)
{
  const ags::ProgressCallback stop = [](double) { return false; };
  EXPECT_THROW(ags::BuildFaces(Loops(PlateWithSlots()), false, stop), ags::Aborted);
}

TEST(Progress, MarkConcavityReportsNonDecreasingFractionsUpToOne)
{
  const std::vector<ags::Face> faces = ags::BuildFaces(Loops(PlateWithSlots()), false);
  std::vector<double> reported;
  const ags::ProgressCallback record = [&reported](double fraction) {
    reported.push_back(fraction);
    return true;
  };
  ags::MarkConcavity(faces, WithElementSize(5.0), record);
  ASSERT_FALSE(reported.empty());
  for (std::size_t i = 0; i < reported.size(); ++i)
  {
    EXPECT_GE(reported[i], 0.0);
    EXPECT_LE(reported[i], 1.0);
    if (i > 0)
    {
      EXPECT_GE(reported[i], reported[i - 1]);
    }
  }
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
}

/// A callback that records every fraction and asks to stop once one exceeds `stopAbove`.
struct Recorder
{
  explicit Recorder(double stopAbove = 2.0)
    : StopAbove(stopAbove)
  {
  }
  ags::ProgressCallback Callback()
  {
    return [this](double fraction) {
      this->Reported.push_back(fraction);
      return fraction <= this->StopAbove;
    };
  }
  double StopAbove;
  std::vector<double> Reported;
};

TEST(Progress, LoopProgressReportsEveryStrideAndAtTheEnd)
{
  Recorder recorder;
  const ags::ProgressCallback callback = recorder.Callback();
  const ags::LoopProgress progress(callback, 10, 0.5, 1.0, 4);
  for (std::size_t done = 0; done <= 10; ++done)
  {
    progress(done);
  }
  EXPECT_EQ(recorder.Reported, (std::vector<double>{ 0.5, 0.7, 0.9, 1.0 }));
}

TEST(Progress, PartOfMapsIntoItsRange)
{
  Recorder recorder;
  const ags::ProgressCallback callback = recorder.Callback();
  ags::ReportProgress(ags::PartOf(callback, 0.2, 0.4), 0.5);
  ASSERT_EQ(recorder.Reported.size(), 1u);
  EXPECT_DOUBLE_EQ(recorder.Reported[0], 0.3);
  EXPECT_FALSE(ags::PartOf({}, 0.2, 0.4));
}

TEST(Progress, OtherChunksStopOnceTheFirstWasAskedToStop)
{
  Recorder recorder(0.0);
  const ags::ProgressCallback callback = recorder.Callback();
  ags::ChunkProgress progress(callback, 0.0, 1.0, 1);
  EXPECT_NO_THROW(progress.Step(1, 0, 10)); // not asked yet
  EXPECT_THROW(progress.Step(0, 1, 10), ags::Aborted);
  EXPECT_THROW(progress.Step(1, 1, 10), ags::Aborted);
  EXPECT_THROW(progress.Step(2, 5, 10), ags::Aborted);
}

TEST(Progress, BlocksOnSeveralThreadsTakeEveryItemOnceAndReportTheFirstBlocksError)
{
  constexpr std::size_t Count = 1000;
  constexpr std::size_t Block = 64;
  for (const std::size_t threads : { 1, 2, 3, 7 })
  {
    std::vector<int> taken(Count, 0);
    std::vector<std::size_t> blockStarts;
    std::mutex mutex;
    std::vector<std::size_t> reported; // on thread 0
    ags::ForEachBlock(Count, threads, Block, [&](std::size_t, std::size_t first, std::size_t last) {
      EXPECT_EQ(first % Block, 0u);
      EXPECT_EQ(last, std::min(Count, first + Block));
      for (std::size_t i = first; i < last; ++i)
      {
        ++taken[i]; // each item in one block only: no two threads write one
      }
      const std::lock_guard<std::mutex> lock(mutex);
      blockStarts.push_back(first);
    }, [&](std::size_t thread, std::size_t done) {
      if (thread == 0)
      {
        reported.push_back(done);
      }
    });
    EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end())) << threads;
    EXPECT_EQ(std::count(taken.begin(), taken.end(), 1), static_cast<long>(Count)) << threads;
    EXPECT_EQ(blockStarts.size(), (Count + Block - 1) / Block) << threads;
    // Items 300 and 700 fail: the first is reported, as one thread meets it first.
    try
    {
      ags::ForEachBlock(Count, threads, Block, [](std::size_t, std::size_t first, std::size_t last) {
        for (std::size_t i = first; i < last; ++i)
        {
          if (i == 300 || i == 700)
          {
            throw ags::InputError("item " + std::to_string(i));
          }
        }
      }, [](std::size_t, std::size_t) {});
      ADD_FAILURE() << "no error on " << threads << " threads";
    }
    catch (const ags::InputError& error)
    {
      EXPECT_STREQ(error.what(), "item 300") << threads;
    }
  }
}

/// Tells, on destruction, the thread it was destroyed on.
struct ReportsItsDestroyingThread
{
  std::shared_ptr<std::promise<std::thread::id>> destroyedOn;
  ~ReportsItsDestroyingThread()
  {
    if (this->destroyedOn)
    {
      this->destroyedOn->set_value(std::this_thread::get_id());
    }
  }
};

TEST(Progress, AnAbortLeavesLargeStructuresToBeDestroyedOnAnotherThread)
{
  auto destroyedOn = std::make_shared<std::promise<std::thread::id>>();
  std::future<std::thread::id> destroyed = destroyedOn->get_future();
  std::vector<ReportsItsDestroyingThread> structure(1);
  structure[0].destroyedOn = destroyedOn;
  destroyedOn.reset();
  try
  {
    const ags::DestroyedApartOnThrow<std::vector<ReportsItsDestroyingThread>> onAbort(structure);
    throw ags::Aborted();
  }
  catch (const ags::Aborted&)
  {
  }
  EXPECT_TRUE(structure.empty()); // moved away
  ASSERT_EQ(destroyed.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_NE(destroyed.get(), std::this_thread::get_id());
}

TEST(Progress, ANormalExitDestroysInPlace)
{
  std::vector<int> structure(3, 1);
  {
    const ags::DestroyedApartOnThrow<std::vector<int>> onAbort(structure);
  }
  EXPECT_EQ(structure.size(), 3u);
}

TEST(Progress, NotchDiagramOnSeveralThreadsStopsInsideItsSearch)
{
  // Blocks of reflex vertices go to whichever thread is free, the calling thread reporting:
  // enough of them (100) that it takes some past the stop however the threads are scheduled.
  const auto marked = Mark({ Loop(ags::bench::Skyline(100000)) }, 5.0);
  for (const unsigned threads : { 1u, 2u, 7u })
  {
    ags::NotchDiagramOptions options;
    options.elementSize = 5.0;
    options.threads = threads;
    Recorder all;
    ags::BuildNotchDiagram(marked.faces.at(0), options, {}, {}, all.Callback());
    ASSERT_GT(all.Reported.size(), 4u) << threads << " threads";
    for (std::size_t i = 1; i < all.Reported.size(); ++i)
    {
      EXPECT_GE(all.Reported[i], all.Reported[i - 1]);
    }
    EXPECT_DOUBLE_EQ(all.Reported.back(), 1.0);
    // Stopped half-way through the search from the reflex vertices (0.1 .. 0.7).
    Recorder stopping(0.4);
    EXPECT_THROW(ags::BuildNotchDiagram(marked.faces.at(0), options, {}, {}, stopping.Callback()), ags::Aborted)
      << threads << " threads";
    EXPECT_LT(stopping.Reported.back(), 0.7) << threads << " threads";
  }
}

TEST(Progress, NotchDiagramStopsInsideTheSetUpOfItsSearch)
{
  // Subtrees of more than 2^15 segments: the segment tree reports while it is built, before
  // any search.
  const auto marked = Mark({ Loop(ags::bench::Skyline(100000)) }, 5.0);
  ags::NotchDiagramOptions options;
  options.elementSize = 5.0;
  Recorder all;
  ags::BuildNotchDiagram(marked.faces.at(0), options, {}, {}, all.Callback());
  const auto inSetUp = [](double fraction) { return fraction > 0.02 && fraction < 0.07; };
  EXPECT_GE(std::count_if(all.Reported.begin(), all.Reported.end(), inSetUp), 2);
  Recorder stopping(0.021);
  EXPECT_THROW(ags::BuildNotchDiagram(marked.faces.at(0), options, {}, {}, stopping.Callback()), ags::Aborted);
  EXPECT_TRUE(inSetUp(stopping.Reported.back()));
}

} // namespace
