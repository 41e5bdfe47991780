// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file DentDiagram.h
 * @brief Stage 2's dent diagram of Reckhow and Culberson (a private header of the core):
 * both edges at each reflex vertex extended into the face until they meet the boundary or
 * an earlier extension. A reference for the notch diagram.
 */
#ifndef ags_DentDiagram_h
#define ags_DentDiagram_h

#include "DiagramBuilder.h"

namespace ags
{
namespace diagram
{

NotchDiagram BuildDent(DiagramBuilder& builder);

} // namespace diagram
} // namespace ags

#endif
