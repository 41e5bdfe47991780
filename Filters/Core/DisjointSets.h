// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file DisjointSets.h
 * @brief Union-find with path halving; the smaller index becomes the root, so roots do not
 * depend on the order of the joins.
 */
#ifndef ags_DisjointSets_h
#define ags_DisjointSets_h

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace ags
{

class DisjointSets
{
public:
  explicit DisjointSets(std::size_t count)
    : Parent(count)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), std::size_t{ 0 });
  }

  std::size_t Find(std::size_t item)
  {
    while (this->Parent[item] != item)
    {
      this->Parent[item] = this->Parent[this->Parent[item]];
      item = this->Parent[item];
    }
    return item;
  }

  void Join(std::size_t a, std::size_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }

private:
  std::vector<std::size_t> Parent;
};

} // namespace ags

#endif
