// docs/cli.md against the program, so that the reference cannot drift from it: the subcommands
// `allgrasp --help` lists are exactly the level-two headings of docs/cli.md ("## solve"), and
// under each heading the options of its table (rows "| `--option ...` | ...") are exactly those
// the subcommand's `--help` prints (-h, --help aside).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/program_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using Names = std::set<std::string>;

const fs::path kReference = fs::path(ALLGRASP_SOURCE_DIR) / "docs" / "cli.md";

// Standard output and error of `allgrasp <arguments>`, which must exit 0.
std::string help_text(const std::string& arguments) {
  const std::string command = "'" + std::string(ALLGRASP_BINARY) + "' " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return "";
  }
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n" << text;
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The entries of a help section ("Options:", "Subcommands:"): the first word of each line
// that starts with two spaces and then `first` (a description continued on the next line starts
// with more spaces and then text, which `first` excludes).
std::vector<std::string> help_entries(const std::string& text, const std::string& section,
                                      const std::regex& first) {
  std::vector<std::string> entries;
  bool inside = false;
  for (const std::string& line : lines_of(text)) {
    if (!line.empty() && line[0] != ' ') {
      inside = lower(line) == lower(section);
      continue;
    }
    std::smatch m;
    if (inside && std::regex_search(line, m, first)) entries.push_back(m[1]);
  }
  return entries;
}

// The options `allgrasp <subcommand> --help` prints: "-o,--output TEXT ..." gives -o, --output.
Names help_options(const std::string& subcommand) {
  Names names;
  for (const std::string& entry :
       help_entries(help_text(subcommand + " --help"), "Options:", std::regex(R"(^  (-\S+))")))
    for (std::size_t start = 0; start < entry.size();) {
      const std::size_t comma = std::min(entry.find(',', start), entry.size());
      const std::string name = entry.substr(start, comma - start);
      if (name != "-h" && name != "--help") names.insert(name);
      start = comma + 1;
    }
  return names;
}

// docs/cli.md: per level-two heading, the option names in the first cell of its table rows.
std::map<std::string, Names> reference_options() {
  std::map<std::string, Names> sections;
  const std::string text = allgrasp::test::read_text(kReference);
  EXPECT_FALSE(text.empty()) << "cannot read " << kReference;
  const std::regex heading(R"(^## +`?([A-Za-z0-9-]+)`? *$)");
  const std::regex option(R"(-{1,2}[A-Za-z][A-Za-z0-9-]*)");
  std::string current;
  for (const std::string& line : lines_of(text)) {
    std::smatch m;
    if (line.rfind("## ", 0) == 0) {
      current = std::regex_match(line, m, heading) ? std::string(m[1]) : line;
      sections[current];
      continue;
    }
    if (current.empty() || line.rfind("| `-", 0) != 0) continue;
    const std::size_t end = line.find('|', 1);
    const std::string cell = line.substr(1, end == std::string::npos ? end : end - 1);
    for (auto it = std::sregex_iterator(cell.begin(), cell.end(), option);
         it != std::sregex_iterator(); ++it)
      sections[current].insert(it->str());
  }
  return sections;
}

std::string listed(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

Names minus(const Names& a, const Names& b) {
  Names out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(out, out.end()));
  return out;
}

class CliHelp : public allgrasp::test::ProgramTest {};

TEST_F(CliHelp, EverySubcommandHasItsSectionAndNoOther) {
  Names program;
  for (const std::string& s :
       help_entries(help_text("--help"), "Subcommands:", std::regex(R"(^  ([a-z][a-z0-9-]*))")))
    program.insert(s);
  ASSERT_FALSE(program.empty()) << "no subcommands in `allgrasp --help`";
  Names documented;
  for (const auto& [heading, options] : reference_options()) documented.insert(heading);
  EXPECT_EQ(program, documented) << "subcommands without a section in " << kReference << ": "
                                 << listed(minus(program, documented))
                                 << "\nsections that are no subcommand: "
                                 << listed(minus(documented, program));
}

TEST_F(CliHelp, EachSectionListsExactlyTheOptionsOfItsHelp) {
  const auto reference = reference_options();
  ASSERT_FALSE(reference.empty());
  for (const auto& [subcommand, documented] : reference) {
    const Names program = help_options(subcommand);
    EXPECT_EQ(program, documented)
        << "allgrasp " << subcommand << " --help against the section '## " << subcommand << "' of "
        << kReference << "\nnot documented: " << listed(minus(program, documented))
        << "\ndocumented but not in --help: " << listed(minus(documented, program));
  }
}

// The parsing itself, on text of the shapes above (so that a test that compares nothing
// cannot pass silently).
TEST_F(CliHelp, ReadsOptionsFromTheHelpOfSolve) {
  const Names solve = help_options("solve");
  EXPECT_TRUE(solve.count("--sigma")) << listed(solve);
  EXPECT_TRUE(solve.count("--checkpoint-interval")) << listed(solve);
  EXPECT_FALSE(solve.count("--help"));
  const Names view = help_options("view");
  EXPECT_TRUE(view.count("-o") && view.count("--output")) << listed(view);
}

}  // namespace
