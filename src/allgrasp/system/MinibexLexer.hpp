// Tokens of the Minibex language (the IBEX interval library's input format).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace allgrasp::minibex {

enum class TokenKind { kIdentifier, kNumber, kSymbol, kPragma, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;  // identifier, number text, symbol ("<=", ";" ...) or pragma body
  int line = 0;
};

// Splits `text` into tokens; comments (// ... and /* ... */) are dropped except pragmas,
// comments of the form "//@...", which allgrasp's writer uses to keep what Minibex cannot
// say (IBEX reads them as comments). Throws InputError naming `file` and the line for bytes
// that are not Minibex text and for an unterminated comment.
std::vector<Token> tokenize(std::string_view text, const std::string& file);

}  // namespace allgrasp::minibex
