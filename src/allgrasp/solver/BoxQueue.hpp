// The open boxes of a search. Taking the oldest box (breadth-first) hands workers and ranks
// wide, independent subtrees; taking the newest (depth-first) keeps the number of open boxes
// proportional to the depth of the search rather than its width, so the search takes the
// newest once the queue is long (SolverOptions::max_open_boxes).
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

class BoxQueue {
 public:
  void push(Box box) { boxes_.push_back(std::move(box)); }
  std::optional<Box> pop_newest() {
    if (boxes_.empty()) return std::nullopt;
    Box box = std::move(boxes_.back());
    boxes_.pop_back();
    return box;
  }
  std::optional<Box> pop_oldest() {
    if (boxes_.empty()) return std::nullopt;
    Box box = std::move(boxes_.front());
    boxes_.pop_front();
    return box;
  }
  bool empty() const { return boxes_.empty(); }
  std::size_t size() const { return boxes_.size(); }
  // Every open box, oldest first (for a stopped search's report or a checkpoint).
  const std::deque<Box>& contents() const { return boxes_; }

 private:
  std::deque<Box> boxes_;
};

}  // namespace allgrasp
