// A test assertion for contractors: the box still holds a point (a planted solution), or which
// variable lost it.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "allgrasp/interval/Box.hpp"

namespace allgrasp::test {

inline ::testing::AssertionResult holds(const Box& box, const std::vector<double>& point) {
  if (box.is_empty()) return ::testing::AssertionFailure() << "the box is empty";
  for (std::size_t i = 0; i < point.size(); ++i)
    if (!box[i].contains(point[i]))
      return ::testing::AssertionFailure()
             << "variable " << i << " = " << point[i] << " is outside [" << box[i].lo() << ", "
             << box[i].hi() << "]";
  return ::testing::AssertionSuccess();
}

}  // namespace allgrasp::test
