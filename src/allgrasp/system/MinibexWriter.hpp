// Writes a PolynomialSystem as Minibex text that read_minibex turns back into the same system
// (same variables, domains, constraints and coefficients, bit for bit).
#pragma once

#include <iosfwd>
#include <string>

#include "allgrasp/system/PolynomialSystem.hpp"

namespace allgrasp {

void write_minibex(std::ostream& out, const PolynomialSystem& system,
                   const std::string& title = "");
std::string to_minibex(const PolynomialSystem& system, const std::string& title = "");

}  // namespace allgrasp
