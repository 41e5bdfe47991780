// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file InputError.h
 * @brief The one exception the core throws for bad input; its message names the problem
 * and where it is, and the vtk adapters turn it into a vtkErrorMacro.
 */
#ifndef ags_InputError_h
#define ags_InputError_h

#include <cstddef>
#include <functional>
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

/// Names item i of an input in messages, e.g. "input cell 12": called only when a message
/// needs the name, so that large inputs do not pay for a string per item.
using ItemNamer = std::function<std::string(std::size_t)>;

/// The name `namer` gives item i, or "<kind> i" without a namer.
inline std::string NameOf(const ItemNamer& namer, const std::string& kind, std::size_t i)
{
  return namer ? namer(i) : kind + " " + std::to_string(i);
}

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
