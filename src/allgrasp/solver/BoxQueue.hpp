// The open boxes of a search. Depth-first (last in, first out) keeps the number of open boxes
// proportional to the depth of the search rather than its width. Workers take boxes with
// pop() and give halves back with push(); a shared, locked or work-stealing version can
// replace this one behind the same calls.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

class BoxQueue {
 public:
  void push(Box box) { boxes_.push_back(std::move(box)); }
  std::optional<Box> pop() {
    if (boxes_.empty()) return std::nullopt;
    Box box = std::move(boxes_.back());
    boxes_.pop_back();
    return box;
  }
  bool empty() const { return boxes_.empty(); }
  std::size_t size() const { return boxes_.size(); }
  // Every open box, oldest first (for a stopped search's report or a checkpoint).
  const std::vector<Box>& contents() const { return boxes_; }

 private:
  std::vector<Box> boxes_;
};

}  // namespace allgrasp
