// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file InputError.h
 * @brief The one exception the core throws for bad input; its message names the problem
 * and where it is, and the vtk adapters turn it into a vtkErrorMacro.
 */
#ifndef ags_InputError_h
#define ags_InputError_h

#include "Geometry.h"

#include <cstddef>
#include <functional>
#include <sstream>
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

/// Names a place of a face's plane in messages, in the input's own coordinates, e.g.
/// "(20, 15, 3)": the core works in the plane, users read their (x, y, z).
using PlaceNamer = std::function<std::string(Point2)>;

/// The name `namer` gives place p, or without a namer its plane coordinates, said to be such.
inline std::string PlaceOf(const PlaceNamer& namer, Point2 p)
{
  if (namer)
  {
    return namer(p);
  }
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ") in the face's plane";
  return s.str();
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
