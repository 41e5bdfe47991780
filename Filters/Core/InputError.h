// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file InputError.h
 * @brief The one exception the core throws for bad input; its message names the problem
 * and where it is, and the vtk adapters turn it into a vtkErrorMacro.
 */
#ifndef ags_InputError_h
#define ags_InputError_h

#include <stdexcept>
#include <string>

namespace ags
{

class InputError : public std::runtime_error
{
public:
  explicit InputError(const std::string& message)
    : std::runtime_error(message)
  {
  }
};

/// Thrown when a progress callback asks the core to stop.
class Aborted : public std::runtime_error
{
public:
  Aborted()
    : std::runtime_error("aborted")
  {
  }
};

} // namespace ags

#endif
