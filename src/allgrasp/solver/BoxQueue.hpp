// The open boxes of a search. Taking the oldest box (breadth-first) hands workers and ranks
// wide, independent subtrees; taking the newest (depth-first) keeps the number of open boxes
// proportional to the depth of the search rather than its width, so the search takes the
// newest once the queue is long (SolverOptions::Search::max_open_boxes).
//
// A box split from another may carry the LP bases its parent's objectives ended in, shared by
// the two halves: whichever worker takes it starts its LPs from there (SharedSearch).
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <utility>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/solver/LinearRelaxation.hpp"

namespace allgrasp {

struct OpenBox {
  Box box;
  std::shared_ptr<const ObjectiveBases> bases;  // the parent's; null when none
};

class BoxQueue {
 public:
  void push(OpenBox entry) { entries_.push_back(std::move(entry)); }
  void push(Box box) { entries_.push_back({std::move(box), nullptr}); }
  std::optional<OpenBox> pop_newest() {
    if (entries_.empty()) return std::nullopt;
    OpenBox entry = std::move(entries_.back());
    entries_.pop_back();
    return entry;
  }
  std::optional<OpenBox> pop_oldest() {
    if (entries_.empty()) return std::nullopt;
    OpenBox entry = std::move(entries_.front());
    entries_.pop_front();
    return entry;
  }
  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  // Every open box, oldest first (for a stopped search's report or a checkpoint).
  const std::deque<OpenBox>& contents() const { return entries_; }

 private:
  std::deque<OpenBox> entries_;
};

}  // namespace allgrasp
