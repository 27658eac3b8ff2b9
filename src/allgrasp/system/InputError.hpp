// The one error type for bad input: it names where (file, line or field) and what is wrong.
#pragma once

#include <stdexcept>
#include <string>

namespace allgrasp {

class InputError : public std::runtime_error {
 public:
  // "where: what", e.g. "robot.mbx:12: unknown variable 'z'".
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what),
        where_(where),
        what_(what) {}
  const std::string& where() const { return where_; }
  const std::string& problem() const { return what_; }

 private:
  std::string where_;
  std::string what_;
};

}  // namespace allgrasp
