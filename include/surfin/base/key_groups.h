#pragma once

#include <numeric>
#include <vector>

namespace surfin
{
  namespace base
  {
    /**
     * Items (unsigned ints) grouped by a key in 0 ... n_keys-1, in
     * compressed form: the items of key k are
     * items[start[k]] ... items[start[k + 1] - 1], in the order they were
     * given.
     */
    struct KeyGroups
    {
      std::vector<unsigned int> start;
      std::vector<unsigned int> items;
    };

    /**
     * Group items by key with a counting sort (no hashing, no sorting of
     * items). @p visit(emit) must call emit(key, item) for every item, with
     * the same sequence each time: it is called twice, to count and to
     * fill.
     */
    template <typename Visit>
    KeyGroups
    group_by_key(const unsigned int n_keys, const Visit &visit)
    {
      KeyGroups groups;
      groups.start.assign(n_keys + 1, 0);
      visit(
        [&](const unsigned int key, unsigned int) { ++groups.start[key + 1]; });
      std::partial_sum(groups.start.begin(),
                       groups.start.end(),
                       groups.start.begin());
      groups.items.resize(groups.start.back());
      std::vector<unsigned int> next(groups.start.begin(),
                                     groups.start.end() - 1);
      visit([&](const unsigned int key, const unsigned int item) {
        groups.items[next[key]++] = item;
      });
      return groups;
    }
  } // namespace base
} // namespace surfin
