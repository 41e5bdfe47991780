// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file RectangleDiagram.h
 * @brief Stage 2's minimum partition of a rectilinear face into rectangles (a private
 * header of the core): a largest set of chords between aligned reflex vertices that do not
 * meet, then one cut from each reflex vertex left. A reference for the notch diagram; other
 * faces are refused.
 */
#ifndef ags_RectangleDiagram_h
#define ags_RectangleDiagram_h

#include "DiagramBuilder.h"

namespace ags
{
namespace diagram
{

NotchDiagram BuildMinimumRectangles(DiagramBuilder& builder);

} // namespace diagram
} // namespace ags

#endif
