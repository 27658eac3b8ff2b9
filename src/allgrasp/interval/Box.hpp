// A box: one interval per variable, the unit of work of branch-and-prune.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <utility>
#include <vector>

#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

class Box {
 public:
  Box() = default;
  explicit Box(std::size_t size, Interval value = Interval::entire()) : intervals_(size, value) {}
  explicit Box(std::vector<Interval> intervals) : intervals_(std::move(intervals)) {}

  std::size_t size() const { return intervals_.size(); }
  Interval& operator[](std::size_t i) { return intervals_[i]; }
  const Interval& operator[](std::size_t i) const { return intervals_[i]; }
  const std::vector<Interval>& intervals() const { return intervals_; }
  void push_back(Interval value) { intervals_.push_back(value); }
  auto begin() const { return intervals_.begin(); }
  auto end() const { return intervals_.end(); }

  // Empty as soon as one interval is.
  bool is_empty() const;
  void set_empty();
  // Largest width over the first `count` variables (all by default).
  double max_width(std::size_t count = static_cast<std::size_t>(-1)) const;
  // Index of the widest of the first `count` variables.
  std::size_t widest(std::size_t count = static_cast<std::size_t>(-1)) const;
  std::vector<double> midpoint() const;
  bool contains(const std::vector<double>& point) const;
  bool contains(const Box& other) const;
  bool intersects(const Box& other) const;
  // The two halves of variable i at its midpoint.
  std::pair<Box, Box> bisect(std::size_t i) const;
  bool operator==(const Box& other) const = default;

 private:
  std::vector<Interval> intervals_;
};

Box hull(const Box& a, const Box& b);
Box intersect(const Box& a, const Box& b);
std::ostream& operator<<(std::ostream& out, const Box& box);

}  // namespace allgrasp
