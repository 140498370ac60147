#pragma once
// Hash keys of int pairs, and hashed indices by parameter coordinates (i, j),
// for the Phase I and II tools:
// they ask "is there a live cell at this slot?" and "which vertex sits at
// these coordinates?" a handful of times per cell, and on a 230k-vertex net
// ordered maps of arrays made the run list take 0.4 s (bench_design_tools).

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace wm {

// Two ints packed into one hash key: an ordered pair (a directed edge, the
// parameter coordinates (i, j) of a slot) …
inline std::uint64_t pairKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
// … or an unordered one (an undirected edge).
inline std::uint64_t undirectedPairKey(int a, int b) { return a < b ? pairKey(a, b) : pairKey(b, a); }
inline std::uint64_t paramKey(const std::array<int, 2>& s) { return pairKey(s[0], s[1]); }

// A set of cell slots, iterable in insertion order.
class SlotSet {
 public:
  static std::uint64_t key(const std::array<int, 2>& s) { return paramKey(s); }
  size_t count(const std::array<int, 2>& s) const { return set_.count(key(s)); }
  void insert(const std::array<int, 2>& s) {
    if (set_.insert(key(s)).second) slots_.push_back(s);
  }
  size_t size() const { return slots_.size(); }
  std::vector<std::array<int, 2>>::const_iterator begin() const { return slots_.begin(); }
  std::vector<std::array<int, 2>>::const_iterator end() const { return slots_.end(); }
  void reserve(size_t n) {
    set_.reserve(n);
    slots_.reserve(n);
  }

 private:
  std::unordered_set<std::uint64_t> set_;
  std::vector<std::array<int, 2>> slots_;
};

// Vertex indices by parameter coordinates.
class VertexIndex {
 public:
  struct Hash {
    size_t operator()(const std::array<int, 2>& s) const {
      return std::hash<std::uint64_t>()(paramKey(s));
    }
  };
  using Map = std::unordered_map<std::array<int, 2>, int, Hash>;
  Map::const_iterator find(const std::array<int, 2>& s) const { return map_.find(s); }
  Map::const_iterator end() const { return map_.end(); }
  int& operator[](const std::array<int, 2>& s) { return map_[s]; }
  void reserve(size_t n) { map_.reserve(n); }

 private:
  Map map_;
};

}  // namespace wm
