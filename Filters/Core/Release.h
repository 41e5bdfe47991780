// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Release.h
 * @brief Frees a container's memory before its scope ends. `v = {}` does not: it assigns
 * an empty initializer list, which keeps the capacity.
 */
#ifndef ags_Release_h
#define ags_Release_h

namespace ags
{

template <typename Container>
void Release(Container& container)
{
  Container().swap(container);
}

} // namespace ags

#endif
