// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Progress.h
 * @brief Progress reporting from the core to its caller, who may ask it to stop.
 */
#ifndef ags_Progress_h
#define ags_Progress_h

#include "InputError.h"

#include <atomic>
#include <cstddef>
#include <functional>

namespace ags
{

/// Called with the fraction done (0..1); returns false to abort the computation.
using ProgressCallback = std::function<bool(double)>;

/// Called by a long build (a search structure, a boundary's arrays) with the fraction of
/// it done, every few ms, so that its caller can report progress and stop it by throwing.
using Checkpoint = std::function<void(double)>;

/// Reports progress; throws Aborted when the callback asks to stop.
inline void ReportProgress(const ProgressCallback& callback, double fraction)
{
  if (callback && !callback(fraction))
  {
    throw Aborted();
  }
}

/// The callback for a part of a computation, from `from` to `to` of the whole (empty
/// when `callback` is).
inline ProgressCallback PartOf(const ProgressCallback& callback, double from, double to)
{
  if (!callback)
  {
    return {};
  }
  return [&callback, from, to](double fraction) { return callback(from + (to - from) * fraction); };
}

/// Progress through a loop over `count` items, from `from` to `to`, reported every
/// `stride` items (a report costs far more than one item of the fastest loops, and a few per
/// cent of the bar are enough to see it move).
class LoopProgress
{
public:
  LoopProgress(const ProgressCallback& callback, std::size_t count, double from = 0.0,
    double to = 1.0, std::size_t stride = 1)
    : Callback(callback)
    , Count(count)
    , From(from)
    , To(to)
    , Stride(stride)
  {
  }
  /// After `done` items: reports every stride items and at the end; throws Aborted when the
  /// callback asks to stop.
  void operator()(std::size_t done) const
  {
    if (this->Callback && this->Count > 0 && (done % this->Stride == 0 || done == this->Count))
    {
      ReportProgress(this->Callback,
        this->From + (this->To - this->From) * static_cast<double>(done) / static_cast<double>(this->Count));
    }
  }

private:
  const ProgressCallback& Callback;
  std::size_t Count;
  double From;
  double To;
  std::size_t Stride;
};

/// Progress through a loop split into equal chunks, chunk 0 on the calling thread and the
/// others on threads of their own: chunk 0 reports (a callback into VTK must run on the
/// calling thread) for all, and every chunk stops, throwing Aborted, once it was asked to.
/// For blocks taken by whichever thread is free (ForEachBlock), `chunk` is the thread and
/// the step the items of the blocks finished, of all the items.
class ChunkProgress
{
public:
  ChunkProgress(const ProgressCallback& callback, double from, double to, std::size_t stride)
    : Callback(callback)
    , From(from)
    , To(to)
    , Stride(stride)
  {
  }
  /// After item `done` of the `size` items of chunk `chunk`.
  void Step(std::size_t chunk, std::size_t done, std::size_t size)
  {
    if (chunk == 0)
    {
      try
      {
        LoopProgress(this->Callback, size, this->From, this->To, this->Stride)(done);
      }
      catch (const Aborted&)
      {
        this->Stop.store(true, std::memory_order_relaxed);
        throw;
      }
    }
    else if (this->Stop.load(std::memory_order_relaxed))
    {
      throw Aborted();
    }
  }

private:
  const ProgressCallback& Callback;
  double From;
  double To;
  std::size_t Stride;
  std::atomic<bool> Stop{ false };
};

} // namespace ags

#endif
