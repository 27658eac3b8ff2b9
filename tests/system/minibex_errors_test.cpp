// Bad Minibex input: every refusal is an InputError naming the file, the line and the problem,
// and no input, however broken, crashes or hangs the reader.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/MinibexWriter.hpp"
#include "system_test_support.hpp"

namespace allgrasp {
namespace {

using test::refuses;
using test::Rng;

TEST(MinibexErrors, UnknownVariable) {
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  x + z = 1;\nend\n", 4,
                      "unknown variable or constant 'z'"));
  EXPECT_TRUE(refuses("Variables\n  x in [0, w];\nend\n", 2, "unknown variable or constant 'w'"));
  // A constant may not use a variable.
  EXPECT_TRUE(refuses("Constants\n  a = 2;\n  b = a + x;\nVariables x;\nend\n", 3,
                      "unknown variable or constant 'x'"));
}

TEST(MinibexErrors, MissingSemicolon) {
  // The line of the statement that lacks it, not the next one.
  EXPECT_TRUE(refuses("Variables\n  x in [0, 1]\n  y in [0, 1];\nConstraints\n  x = y;\nend\n", 2,
                      "expected ';'"));
  EXPECT_TRUE(
      refuses("Variables\n  x;\nConstraints\n  x = 1\n\n  x = 2;\nend\n", 4, "expected ';'"));
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  x = 1\nend\n", 4, "expected ';'"));
  EXPECT_TRUE(refuses("Constants\n  a = 1\nVariables\n  x;\nend\n", 2, "expected ';'"));
}

TEST(MinibexErrors, BadDomains) {
  EXPECT_TRUE(refuses("Variables\n  x in [0, 1];\n  y in [2, 1];\nend\n", 3, "empty domain"));
  EXPECT_TRUE(refuses("Variables\n  y in [oo, oo];\nend\n", 2, "empty domain"));
  EXPECT_TRUE(refuses("Variables\n  y in [-oo, -oo];\nend\n", 2, "empty domain"));
  EXPECT_TRUE(refuses("Variables\n  y in [0 1];\nend\n", 2, "expected ','"));
  EXPECT_TRUE(refuses("Variables\n  y in [0, x];\nend\n", 2, "unknown variable"));
  EXPECT_TRUE(refuses("Constants\n  c in [3, 2];\nVariables y;\nend\n", 2, "empty domain"));
  EXPECT_TRUE(refuses("Variables\n  x;\n  y in [0, x];\nend\n", 3, "must be a constant"));
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  [2, 1]*x = 0;\nend\n", 4, "empty interval"));
}

TEST(MinibexErrors, EmptyAndWhitespaceFiles) {
  EXPECT_TRUE(refuses("", 0, "empty file"));
  EXPECT_TRUE(refuses("   \n\t\n  \r\n\n", 0, "empty file"));
  EXPECT_TRUE(refuses("// only a comment\n/* and another */\n", 0, "empty file"));
  EXPECT_TRUE(refuses("Variables\nend\n", 1, "declares no variable"));
  EXPECT_TRUE(refuses("Constraints x = 0; end", 1, "expected 'Variables'"));
}

TEST(MinibexErrors, BinaryGarbage) {
  EXPECT_TRUE(
      refuses(std::string("Variables\n  x;\n\0\x01\x02 end\n", 18), 3, "unexpected byte 0x00"));
  EXPECT_TRUE(refuses("Variables\n  x in [0, 1];\n  y\x7f;\nend\n", 3, "unexpected byte 0x7f"));
  EXPECT_TRUE(refuses("\x89PNG\r\n\x1a\n", 1, "unexpected byte 0x89"));
  EXPECT_TRUE(refuses("Variables x; Constraints x = 1 $ 2; end", 1, "unexpected character '$'"));
  EXPECT_TRUE(refuses("Variables\n\n  x\xc3\xa9 in [0, 1];\nend\n", 3, "unexpected byte 0xc3"));
  EXPECT_TRUE(refuses("Variables x; Constraints x = 1.2.3; end", 1, "expected ';'"));
  EXPECT_TRUE(refuses("Variables x; Constraints x = 12abc; end", 1, "malformed number"));
}

TEST(MinibexErrors, UnsupportedConstructs) {
  const std::string vars = "Variables\n  x in [0, 1];\n  t in [0, 1];\nConstraints\n";
  EXPECT_TRUE(refuses(vars + "  sin(2*t) = 0;\nend\n", 5, "sin of an expression"));
  EXPECT_TRUE(refuses(vars + "  x + cos(t + 1) = 0;\nend\n", 5, "cos of an expression"));
  EXPECT_TRUE(refuses(vars + "  x = 0;\n  exp(x) = 1;\nend\n", 6, "unsupported function 'exp'"));
  EXPECT_TRUE(refuses(vars + "  sqrt(x) = 1;\nend\n", 5, "unsupported function 'sqrt'"));
  EXPECT_TRUE(refuses(vars + "  tan(t) = 1;\nend\n", 5, "unsupported function 'tan'"));
  EXPECT_TRUE(refuses(vars + "  foo(x) = 1;\nend\n", 5, "unknown function 'foo'"));
  EXPECT_TRUE(refuses(vars + "  1/x = 2;\nend\n", 5, "division by an expression of the variables"));
  EXPECT_TRUE(
      refuses(vars + "  x/(t + 1) = 2;\nend\n", 5, "division by an expression of the variables"));
  EXPECT_TRUE(refuses(vars + "  x/0 = 2;\nend\n", 5, "division by zero"));
  EXPECT_TRUE(refuses(vars + "  x^0.5 = 2;\nend\n", 5, "exponent must be an integer"));
  EXPECT_TRUE(refuses(vars + "  x^t = 2;\nend\n", 5, "exponent must be a constant integer"));
  EXPECT_TRUE(refuses(vars + "  x^-1 = 2;\nend\n", 5, "negative power"));
  EXPECT_TRUE(refuses(vars + "  (x + 1)^(-2) = 2;\nend\n", 5, "negative power"));
  EXPECT_TRUE(refuses(vars + "  x^100000 = 2;\nend\n", 5, "too large"));
  EXPECT_TRUE(refuses(vars + "  cos(t) + t = 1;\nend\n", 5, "both inside cos/sin and outside"));
  EXPECT_TRUE(
      refuses(vars + "  cos(t) = 1;\n  x*t = 1;\nend\n", 6, "both inside cos/sin and outside"));
  EXPECT_TRUE(refuses(vars + "  cos(cos(t)) = 1;\nend\n", 5, "cosine/sine variable"));
  EXPECT_TRUE(refuses(vars + "  x = oo;\nend\n", 5, "only allowed as a domain bound"));
  EXPECT_TRUE(refuses("Variables\n  x[3];\nConstraints\n  x = 0;\nend\n", 4, "whole vector"));
  EXPECT_TRUE(refuses("Variables\n  x[3];\nConstraints\n  x[1][2] = 0;\nend\n", 4, "dimension"));
  EXPECT_TRUE(refuses("Variables\n  x[2][2][2];\nend\n", 2, "more than two dimensions"));
  EXPECT_TRUE(refuses("Constants\n  v[2] = 1;\nVariables x;\nend\n", 2, "vector constant"));
  EXPECT_TRUE(refuses("Variables\n  x[1.5];\nend\n", 2, "must be an integer"));
  EXPECT_TRUE(refuses("Variables\n  x[0];\nend\n", 2, "positive size"));
}

TEST(MinibexErrors, UnsupportedKeywords) {
  EXPECT_TRUE(refuses("function f(x)\n  return x^2;\nend\nVariables\n  x;\nend\n", 1,
                      "unsupported construct 'function'"));
  EXPECT_TRUE(refuses("Variables\n  x;\nfunction f(y)\n  return y;\nend\n", 3,
                      "unsupported construct 'function'"));
  EXPECT_TRUE(refuses("Variables\n  x[3];\nConstraints\n  for i=1:3;\n    x(i) = 0;\n  end;\nend\n",
                      4, "unsupported construct 'for'"));
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  x = 0;\n  minimize x;\nend\n", 5,
                      "unsupported construct 'minimize'"));
}

TEST(MinibexErrors, StructureOfTheFile) {
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  x = 0;\n", 4, "missing 'end'"));
  EXPECT_TRUE(refuses("Variables\n  x;\n\n", 2, "missing 'end'"));
  EXPECT_TRUE(
      refuses("Variables\n  x;\nConstraints\n  x = 0;\nend\nx = 1;\n", 6, "text after 'end'"));
  EXPECT_TRUE(refuses("Variables\n  x;\nend\nend\n", 4, "text after 'end'"));
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  /* x = 0;\n\n  x = 1;\nend\n", 4,
                      "unterminated comment"));
  EXPECT_TRUE(refuses("Variables\n  x; /*/\nend\n", 2, "unterminated comment"));
  EXPECT_TRUE(
      refuses("Variables\n  x;\nConstraints\n  x + 1;\nend\n", 4, "expected '=', '<=' or '>='"));
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  (x + 1 = 0;\nend\n", 4, "expected ')'"));
  EXPECT_TRUE(
      refuses("Variables\n  x;\nConstraints\n  x + = 0;\nend\n", 4, "expected an expression"));
  EXPECT_TRUE(
      refuses("Variables\n  x;\nConstraints\n  x = 0;\nVariables y;\nend\n", 5, "expected 'end'"));
  EXPECT_TRUE(refuses("Variables\n  3;\nend\n", 2, "expected a variable name"));
}

TEST(MinibexErrors, DuplicateAndReservedNames) {
  EXPECT_TRUE(refuses("Variables\n  x;\n  y;\n  x in [0, 1];\nend\n", 4, "'x' is declared twice"));
  EXPECT_TRUE(refuses("Constants\n  a = 1;\nVariables\n  a;\nend\n", 4, "'a' is declared twice"));
  EXPECT_TRUE(
      refuses("Constants\n  a = 1;\n  a = 2;\nVariables\n  x;\nend\n", 3, "'a' is declared twice"));
  EXPECT_TRUE(refuses("Variables\n  v[2];\n  v;\nend\n", 3, "'v' is declared twice"));
  EXPECT_TRUE(refuses("Variables\n  pi;\nend\n", 2, "reserved word"));
  EXPECT_TRUE(refuses("Variables\n  cos in [0, 1];\nend\n", 2, "reserved word"));
  EXPECT_TRUE(refuses("Variables\n  exp;\nend\n", 2, "reserved word"));
}

TEST(MinibexErrors, IndexOutOfRange) {
  const std::string vars = "Variables\n  x[3];\n  A[2][2];\nConstraints\n";
  EXPECT_TRUE(refuses(vars + "  x[3] = 0;\nend\n", 5, "index out of range"));
  EXPECT_TRUE(refuses(vars + "  x(0) = 0;\nend\n", 5, "index out of range"));
  EXPECT_TRUE(refuses(vars + "  x(4) = 0;\nend\n", 5, "index out of range"));
  EXPECT_TRUE(refuses(vars + "  x[-1] = 0;\nend\n", 5, "index out of range"));
  EXPECT_TRUE(refuses(vars + "  A[1][2] = 0;\nend\n", 5, "index out of range"));
  EXPECT_TRUE(refuses(vars + "  A(3,1) = 0;\nend\n", 5, "index out of range"));
  EXPECT_TRUE(refuses(vars + "  x[0.5] = 0;\nend\n", 5, "must be an integer"));
}

TEST(MinibexErrors, HugeVectorsAreRefused) {
  EXPECT_TRUE(refuses("Variables\n  x[2000000];\nend\n", 2, "too large"));
  // The product of the dimensions would overflow an int.
  EXPECT_TRUE(
      refuses("Variables\n  x[65536][65536];\nConstraints\n  x[1][1] = 0;\nend\n", 2, "too large"));
  EXPECT_TRUE(refuses("Variables\n  x[100000][100000];\nend\n", 2, "too large"));
  EXPECT_TRUE(refuses("Variables\n  x[1000000000][1000000000];\nend\n", 2, "too large"));
}

TEST(MinibexErrors, TooLargeExpansion) {
  MinibexOptions options;
  options.max_terms = 1000;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(
      refuses("Variables\n  x; y; z; w;\nConstraints\n  x = 0;\n  (x+y+z+w)^200 = 0;\nend\n", 5,
              "exceeds 1000 terms", options));
  EXPECT_TRUE(
      refuses("Variables\n  x; y; z; w;\nConstraints\n  (x+y+z+w+1)^3 * (x+y+z+w+1)^3 *\n"
              "  (x+y+z+w+1)^3 = 0;\nend\n",
              4, "exceeds 1000 terms", options));
  EXPECT_TRUE(
      refuses("Variables\n  x; y;\nConstraints\n  sqr(sqr(sqr(sqr(sqr(x + y + 1))))) = 0;\nend\n",
              4, "exceeds 1000 terms", options));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  // Below the limit it works.
  EXPECT_NO_THROW(
      read_minibex("Variables x; y; z; w; Constraints (x+y+z+w)^5 = 0; end", "ok.mbx", options));
  // The exponent limit.
  options.max_exponent = 50;
  EXPECT_TRUE(refuses("Variables\n  x;\nConstraints\n  x^51 = 0;\nend\n", 4, "too large", options));
  EXPECT_NO_THROW(read_minibex("Variables x; Constraints x^50 = 0; end", "ok.mbx", options));
}

TEST(MinibexErrors, DeepNestingIsRefusedNotACrash) {
  const std::string open(100000, '('), close(100000, ')');
  try {
    read_minibex("Variables x; Constraints " + open + "x" + close + " = 0; end", "deep.mbx");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.mbx:1"), std::string::npos) << e.what();
  }
  const std::string minus(100000, '-');
  try {
    read_minibex("Variables x; Constraints " + minus + "x = 0; end", "deep.mbx");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.mbx:1"), std::string::npos) << e.what();
  }
  std::string powers = "x";
  for (int k = 0; k < 100000; ++k) powers += "^1";
  try {
    read_minibex("Variables x; Constraints " + powers + " = 0; end", "deep.mbx");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.mbx:1"), std::string::npos) << e.what();
  }
  // Moderate nesting is fine.
  const PolynomialSystem s = read_minibex("Variables x; Constraints " + std::string(200, '(') +
                                          "x" + std::string(200, ')') + " = 0; end");
  EXPECT_EQ(s.constraints().size(), 1u);
}

TEST(MinibexErrors, BadPragmas) {
  EXPECT_TRUE(refuses("Variables\n  x;\n//@angle t c s 0 1\nend\n", 3, "malformed '//@angle'"));
  EXPECT_TRUE(refuses("Variables\n  x; y;\n//@angle t x y 0 q\nend\n", 3, "malformed '//@angle'"));
  EXPECT_TRUE(refuses("Variables\n  x[2];\n//@domain x[5] 0 1\nend\n", 3, "malformed '//@domain'"));
  EXPECT_TRUE(refuses("Variables\n  x[2];\n//@domain x[1] 2 1\nend\n", 3, "malformed '//@domain'"));
  // Naming a variable that the reader replaces by its cosine and sine.
  EXPECT_TRUE(
      refuses("Variables\n  t in [0, 1]; u;\n//@angle a t u 0 1\nConstraints\n  cos(t) = u;\nend\n",
              3, "//@angle"));
  EXPECT_TRUE(refuses("Variables\n  x; y;\n//@name z q[1]\nend\n", 3, "malformed '//@name'"));
  EXPECT_TRUE(refuses("Variables\n  x; y;\n//@name x y\nend\n", 3, "malformed '//@name'"));
  EXPECT_TRUE(refuses("Variables\n  x; y;\n//@name x\nend\n", 3, "malformed '//@name'"));
  // Other pragmas are comments, also before the first section.
  EXPECT_NO_THROW(read_minibex("Variables x;\n//@whatever 1 2 3\nend\n"));
  EXPECT_NO_THROW(read_minibex("//@generated by a tool\nVariables x;\nend\n"));
}

// --- fuzzing -----------------------------------------------------------------------------

enum class Outcome { kParsed, kRefused };

// Reads `text`; anything but success or an InputError naming the file fails the test.
Outcome read_or_refuse(const std::string& text) {
  try {
    const PolynomialSystem s = read_minibex(text, "fuzz.mbx");
    // What was read can be written (and the writer does not crash either).
    const std::string written = to_minibex(s);
    EXPECT_FALSE(written.empty());
    return Outcome::kParsed;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fuzz.mbx"), std::string::npos) << e.what();
    return Outcome::kRefused;
  }
}

const char* const kValid =
    "// a valid file\n"
    "Constants\n"
    "  a = 2; b in [1, 2]; c = cos(0.5);\n"
    "Variables\n"
    "  x in [-1, 1];\n"
    "  v[3] in [0, 10];\n"
    "  A[2][2];\n"
    "  t in [0, 1.5];\n"
    "Constraints\n"
    "  x^2 + v[0]*v(2) - a = 0;\n"
    "  /* block */ b*A[1][0] <= sqr(x - 1)^2;\n"
    "  cos(t)*x + sin(t) >= -1;\n"
    "  -x^3 + 0.1*pi = A(1,1);\n"
    "end\n";

TEST(MinibexFuzz, TheSeedFileParses) { EXPECT_EQ(read_or_refuse(kValid), Outcome::kParsed); }

TEST(MinibexFuzz, RandomBytes) {
  Rng rng(1234);
  const auto start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text(static_cast<std::size_t>(test::uniform_int(rng, 0, 200)), '\0');
    for (char& c : text) c = static_cast<char>(test::uniform_int(rng, 0, 255));
    read_or_refuse(text);
    if (HasFailure()) return;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3.0);
}

TEST(MinibexFuzz, RandomTokenSoup) {
  // Strings of Minibex words and symbols: these get past the lexer and exercise the parser.
  static const char* const kPieces[] = {"Variables ",
                                        "Constraints ",
                                        "Constants ",
                                        "end ",
                                        "x ",
                                        "y ",
                                        "v ",
                                        "t ",
                                        "in ",
                                        "[",
                                        "]",
                                        "(",
                                        ")",
                                        ",",
                                        ";",
                                        "=",
                                        "<=",
                                        ">=",
                                        "+",
                                        "-",
                                        "*",
                                        "/",
                                        "^",
                                        "2",
                                        "0.5",
                                        "1e3",
                                        "oo",
                                        "pi ",
                                        "cos",
                                        "sin",
                                        "sqr",
                                        "\n",
                                        "//@angle t x y 0 1\n",
                                        "//@domain v[0] 0 1\n",
                                        "/* c */",
                                        "// c\n",
                                        "x[1]",
                                        "v(2)",
                                        "-1",
                                        "1000"};
  Rng rng(99);
  int parsed = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text = trial % 2 ? "Variables x in [0, 1]; y; v[3]; t in [0, 1]; Constraints " : "";
    const int n = test::uniform_int(rng, 0, 30);
    for (int k = 0; k < n; ++k)
      text += kPieces[test::uniform_int(rng, 0, static_cast<int>(std::size(kPieces)) - 1)];
    if (trial % 4 == 1) text += "; end";
    if (read_or_refuse(text) == Outcome::kParsed) ++parsed;
    if (HasFailure()) return;
  }
  EXPECT_GT(parsed, 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(MinibexFuzz, MutationsOfAValidFile) {
  Rng rng(4321);
  const std::string valid = kValid;
  int parsed = 0, refused = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 5000; ++trial) {
    std::string text = valid;
    const int mutations = test::uniform_int(rng, 1, 4);
    for (int m = 0; m < mutations; ++m) {
      const std::size_t at =
          static_cast<std::size_t>(test::uniform_int(rng, 0, static_cast<int>(text.size())));
      switch (test::uniform_int(rng, 0, 4)) {
        case 0:  // replace a byte by any byte
          if (at < text.size()) text[at] = static_cast<char>(test::uniform_int(rng, 0, 255));
          break;
        case 1:  // replace a byte by a printable one
          if (at < text.size()) text[at] = static_cast<char>(test::uniform_int(rng, 32, 126));
          break;
        case 2:  // delete a run
          text.erase(at, static_cast<std::size_t>(test::uniform_int(rng, 1, 8)));
          break;
        case 3:  // duplicate a run
          text.insert(at, text.substr(at, static_cast<std::size_t>(test::uniform_int(rng, 1, 12))));
          break;
        default:  // truncate
          text.resize(at);
          break;
      }
    }
    (read_or_refuse(text) == Outcome::kParsed ? parsed : refused)++;
    if (HasFailure()) return;
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(refused, 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

}  // namespace
}  // namespace allgrasp
