#include "allgrasp/interval/Box.hpp"

#include <algorithm>
#include <cassert>
#include <ostream>

namespace allgrasp {

bool Box::is_empty() const {
  return std::any_of(intervals_.begin(), intervals_.end(),
                     [](const Interval& x) { return x.is_empty(); });
}

void Box::set_empty() {
  if (!intervals_.empty()) intervals_[0] = Interval::empty();
}

double Box::max_width(std::size_t count) const {
  count = std::min(count, size());
  double w = 0.0;
  for (std::size_t i = 0; i < count; ++i) w = std::max(w, intervals_[i].width());
  return w;
}

std::size_t Box::widest(std::size_t count) const {
  count = std::min(count, size());
  std::size_t best = 0;
  double w = -1.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double wi = intervals_[i].width();
    if (wi > w) {
      w = wi;
      best = i;
    }
  }
  return best;
}

std::vector<double> Box::midpoint() const {
  std::vector<double> m(size());
  for (std::size_t i = 0; i < size(); ++i) m[i] = intervals_[i].mid();
  return m;
}

bool Box::contains(const std::vector<double>& point) const {
  if (point.size() != size()) return false;
  for (std::size_t i = 0; i < size(); ++i)
    if (!intervals_[i].contains(point[i])) return false;
  return true;
}

bool Box::contains(const Box& other) const {
  if (other.size() != size()) return false;
  for (std::size_t i = 0; i < size(); ++i)
    if (!intervals_[i].contains(other[i])) return false;
  return true;
}

bool Box::intersects(const Box& other) const {
  if (other.size() != size()) return false;
  for (std::size_t i = 0; i < size(); ++i)
    if (!intervals_[i].intersects(other[i])) return false;
  return true;
}

std::pair<Box, Box> Box::bisect(std::size_t i) const {
  assert(i < size());
  std::pair<Box, Box> halves{*this, *this};
  auto [left, right] = intervals_[i].bisect();
  halves.first[i] = left;
  halves.second[i] = right;
  return halves;
}

Box hull(const Box& a, const Box& b) {
  assert(a.size() == b.size());
  Box h = a;
  for (std::size_t i = 0; i < a.size(); ++i) h[i] = hull(a[i], b[i]);
  return h;
}

Box intersect(const Box& a, const Box& b) {
  assert(a.size() == b.size());
  Box h = a;
  for (std::size_t i = 0; i < a.size(); ++i) h[i] = intersect(a[i], b[i]);
  return h;
}

std::ostream& operator<<(std::ostream& out, const Box& box) {
  out << '(';
  for (std::size_t i = 0; i < box.size(); ++i) out << (i ? ", " : "") << box[i];
  return out << ')';
}

}  // namespace allgrasp
