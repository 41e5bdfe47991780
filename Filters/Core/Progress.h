// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Progress.h
 * @brief Progress reporting from the core to its caller, who may ask it to stop.
 */
#ifndef ags_Progress_h
#define ags_Progress_h

#include "InputError.h"

#include <functional>

namespace ags
{

/// Called with the fraction done (0..1); returns false to abort the computation.
using ProgressCallback = std::function<bool(double)>;

/// Reports progress; throws Aborted when the callback asks to stop.
inline void ReportProgress(const ProgressCallback& callback, double fraction)
{
  if (callback && !callback(fraction))
  {
    throw Aborted();
  }
}

} // namespace ags

#endif
