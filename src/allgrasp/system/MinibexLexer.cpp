#include "allgrasp/system/MinibexLexer.hpp"

#include <cctype>
#include <cstdio>

#include "allgrasp/system/InputError.hpp"

namespace allgrasp::minibex {

namespace {

bool is_identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::string describe_byte(unsigned char c) {
  char buffer[48];
  if (std::isprint(c))
    std::snprintf(buffer, sizeof buffer, "unexpected character '%c'", c);
  else
    std::snprintf(buffer, sizeof buffer, "unexpected byte 0x%02x (not Minibex text)", c);
  return buffer;
}

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  auto where = [&](int at) { return file + ":" + std::to_string(at); };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      const std::size_t end = text.find('\n', i);
      const std::string_view body =
          text.substr(i + 2, end == std::string_view::npos ? text.size() - i - 2 : end - i - 2);
      if (!body.empty() && body[0] == '@')
        tokens.push_back({TokenKind::kPragma, std::string(body.substr(1)), line});
      i = end == std::string_view::npos ? text.size() : end;
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      const int start = line;
      std::size_t j = i + 2;
      while (j + 1 < text.size() && !(text[j] == '*' && text[j + 1] == '/')) {
        if (text[j] == '\n') ++line;
        ++j;
      }
      if (j + 1 >= text.size()) throw InputError(where(start), "unterminated comment '/*'");
      i = j + 2;
      continue;
    }
    if (is_identifier_start(c)) {
      std::size_t j = i;
      while (j < text.size() && is_identifier_char(text[j])) ++j;
      tokens.push_back({TokenKind::kIdentifier, std::string(text.substr(i, j - i)), line});
      i = j;
      continue;
    }
    if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      std::size_t j = i;
      while (j < text.size() && is_digit(text[j])) ++j;
      if (j < text.size() && text[j] == '.') {
        ++j;
        while (j < text.size() && is_digit(text[j])) ++j;
      }
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && is_digit(text[k])) {
          while (k < text.size() && is_digit(text[k])) ++k;
          j = k;
        }
      }
      if (j < text.size() && is_identifier_char(text[j]))
        throw InputError(where(line),
                         "malformed number '" + std::string(text.substr(i, j - i + 1)) + "'");
      tokens.push_back({TokenKind::kNumber, std::string(text.substr(i, j - i)), line});
      i = j;
      continue;
    }
    if ((c == '<' || c == '>' || c == '=') && i + 1 < text.size() && text[i + 1] == '=') {
      tokens.push_back({TokenKind::kSymbol, std::string(text.substr(i, 2)), line});
      i += 2;
      continue;
    }
    static constexpr std::string_view kSymbols = "()[]{},;=<>+-*/^:";
    if (kSymbols.find(c) != std::string_view::npos) {
      tokens.push_back({TokenKind::kSymbol, std::string(1, c), line});
      ++i;
      continue;
    }
    throw InputError(where(line), describe_byte(static_cast<unsigned char>(c)));
  }
  tokens.push_back({TokenKind::kEnd, "", line});
  return tokens;
}

}  // namespace allgrasp::minibex
