// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Threads.h
 * @brief Work on several threads with results that do not depend on their number: each
 * item's result goes to its own slot, and the error reported is the one a single thread
 * would have met first.
 */
#ifndef ags_Threads_h
#define ags_Threads_h

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace ags
{

/// The threads for `count` items: `requested`, or all cores for 0, but at least `perThread`
/// items each, so that a small job does not wait for threads to start (about 60 µs each on
/// the project's machine).
inline std::size_t ThreadCount(unsigned requested, std::size_t count, std::size_t perThread)
{
  // Asked once: the count comes from a file read (several µs).
  static const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t available = requested > 0 ? requested : cores;
  return std::clamp<std::size_t>(count / perThread, 1, available);
}

/// Runs run(i) for i = 0 .. threads - 1, run(0) on the calling thread and the others on
/// threads of their own (on this one where no thread is to be had), and waits for all.
template <typename Run>
void OnThreads(std::size_t threads, const Run& run)
{
  std::vector<std::thread> workers;
  workers.reserve(threads);
  for (std::size_t t = 1; t < threads; ++t)
  {
    try
    {
      workers.emplace_back(run, t);
    }
    catch (const std::system_error&)
    {
      run(t);
    }
  }
  run(0);
  for (std::thread& worker : workers)
  {
    worker.join();
  }
}

/// Calls work(chunk, first, last) on `threads` contiguous chunks [first, last) of
/// [0, count), chunk 0 on the calling thread, and waits for all. Rethrows the exception of
/// the lowest chunk that threw: a chunk that stops at its first error then reports the
/// error a single thread would have met first.
template <typename Work>
void ForEachChunk(std::size_t count, std::size_t threads, const Work& work)
{
  std::vector<std::exception_ptr> errors(threads);
  OnThreads(threads, [&](std::size_t chunk) {
    try
    {
      work(chunk, count * chunk / threads, count * (chunk + 1) / threads);
    }
    catch (...)
    {
      errors[chunk] = std::current_exception();
    }
  });
  for (const std::exception_ptr& error : errors)
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
}

/// Runs work() on the calling thread and check() beside it on a thread of its own (both on
/// this one, the check first, for fewer than 2 threads or where no thread is to be had),
/// and waits for both. Rethrows the check's exception, else the work's: a check run beside
/// work that needs its verdict reports its error as if it had run before.
template <typename Work, typename Check>
void WorkBesideCheck(std::size_t threads, const Work& work, const Check& check)
{
  if (threads < 2)
  {
    check();
    work();
    return;
  }
  std::exception_ptr errors[2];
  OnThreads(2, [&](std::size_t thread) {
    try
    {
      thread == 0 ? work() : check();
    }
    catch (...)
    {
      errors[thread] = std::current_exception();
    }
  });
  for (const std::exception_ptr& error : { errors[1], errors[0] })
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
}

/// Calls work(thread, item) for every item of [0, count), items taken in turn by whichever
/// of `threads` threads is free (thread 0 is the calling one: the one to report progress
/// from), then finish(thread) on each thread after its last item, and waits for all. Items
/// of very different sizes (the faces of a model) so share the threads evenly. An item that
/// throws ends no other; afterwards the exception of the lowest item that threw is
/// rethrown, as one thread walking them in order would have.
template <typename Work, typename Finish>
void ForEachItem(std::size_t count, std::size_t threads, const Work& work, const Finish& finish)
{
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{ 0 };
  OnThreads(threads, [&](std::size_t thread) {
    for (std::size_t item; (item = next.fetch_add(1)) < count;)
    {
      try
      {
        work(thread, item);
      }
      catch (...)
      {
        errors[item] = std::current_exception();
      }
    }
    finish(thread);
  });
  for (const std::exception_ptr& error : errors)
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
}

/// Calls work(thread, first, last) on the blocks [first, last) of `block` items that make
/// up [0, count), each taken in turn by whichever of `threads` threads is free (thread 0 is
/// the calling one), and waits for all: items of uneven cost (the searches from one face's
/// reflex vertices, denser in some parts of the face) so keep every thread busy to the end,
/// where equal chunks left one waiting for another. Each thread calls report(thread, done)
/// before each of its blocks, with the items of the blocks finished so far, and thread 0
/// goes on calling it every millisecond once it has no block left, until all are finished:
/// a report that throws on thread 0 (ChunkProgress's Aborted) so reaches the others at
/// their next block, and no block starts after a report threw. The error rule is
/// ForEachItem's: a block that stops at its first error reports the error a single thread
/// would have met first; then a report's error.
template <typename Work, typename Report>
void ForEachBlock(
  std::size_t count, std::size_t threads, std::size_t block, const Work& work, const Report& report)
{
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> stopped{ false };
  std::exception_ptr reportError;
  ForEachItem((count + block - 1) / block, threads,
    [&](std::size_t thread, std::size_t b) {
      const std::size_t first = b * block;
      const std::size_t last = std::min(count, first + block);
      // Counted however the block ends (an error throws), for thread 0's wait.
      struct Counted
      {
        std::atomic<std::size_t>& done;
        std::size_t items;
        ~Counted() { this->done += this->items; }
      } counted{ done, last - first };
      if (stopped.load())
      {
        return; // taken after a report threw: later than the block that holds its error
      }
      try
      {
        report(thread, done.load());
      }
      catch (...)
      {
        stopped = true;
        throw;
      }
      work(thread, first, last);
    },
    [&](std::size_t thread) {
      try
      {
        while (thread == 0 && !stopped.load() && done.load() < count)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          report(thread, done.load());
        }
      }
      catch (...)
      {
        reportError = std::current_exception();
      }
    });
  if (reportError)
  {
    std::rethrow_exception(reportError);
  }
}

/// Hands `object` to a thread of its own, to be destroyed there, when the scope this guard
/// is declared in (after the object, so that it runs first) is left by an exception: an abort,
/// mostly. A 10^6-vertex face's topology, edge curves and equalities are millions of small
/// blocks whose free() took 0.3 s, which a Cancel should not wait for; the moved-from object
/// is then destroyed at once. A normal exit of the scope frees in place, as before.
template <typename T>
class DestroyedApartOnThrow
{
public:
  explicit DestroyedApartOnThrow(T& object)
    : Object(object)
    , Exceptions(std::uncaught_exceptions())
  {
  }
  DestroyedApartOnThrow(const DestroyedApartOnThrow&) = delete;
  DestroyedApartOnThrow& operator=(const DestroyedApartOnThrow&) = delete;
  ~DestroyedApartOnThrow()
  {
    if (std::uncaught_exceptions() > this->Exceptions)
    {
      try
      {
        std::thread([doomed = std::move(this->Object)] {}).detach();
      }
      catch (...)
      {
        // No thread to be had: the object was destroyed here after all.
      }
    }
  }

private:
  T& Object;
  int Exceptions;
};

} // namespace ags

#endif
