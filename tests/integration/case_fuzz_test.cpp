// Seeded mutation fuzzing of the shipped case files through the real command handlers of
// `pkmfem pose`, `pkmfem analytic` and `pkmfem compare --fe beam --no-chain`, in process (the
// same CLI11 apps and apps::run_app exit-code mapping as the programs, without their start-up
// cost). Each mutant is one small change to one case: a value replaced by a hostile one (0,
// negatives, 1e-300, 1e300, nan, inf, strings, arrays, booleans, huge integers), a line
// deleted or duplicated, a key misspelt, a table header damaged, the file truncated.
// The contract (docs/user-guide.md, "Exit status"):
//   - every run exits 0, 1 or 2 (never 3, "internal error", and never a crash);
//   - exit 1 names its source: the case file's path (then the key and value);
//   - exit 0 prints only finite numbers (no nan or inf on stdout).
// The counts are printed; PKM_FUZZ_MUTANTS sets the number of mutants (default 3000).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "apps/command_line.hpp"
#include "apps/run_app.hpp"
#include "tests/support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + '\n';
  return out;
}

bool is_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Lines of the form `key = value` (not comments, not headers). Hand-parsed: std::regex trips
// GCC 12's -Wmaybe-uninitialized in the sanitizer build.
std::vector<std::size_t> assignment_lines(const std::vector<std::string>& lines) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    std::size_t k = l.find_first_not_of(" \t");
    if (k == std::string::npos || !(std::isalpha(static_cast<unsigned char>(l[k])) != 0 || l[k] == '_')) continue;
    while (k < l.size() && is_key_char(l[k])) ++k;
    k = l.find_first_not_of(" \t", k);
    if (k != std::string::npos && l[k] == '=') out.push_back(i);
  }
  return out;
}

const std::vector<std::string> kHostileValues = {"0",       "-1",    "-0.0",       "1e-300",
                                                 "1e300",   "nan",   "inf",        "-inf",
                                                 "\"abc\"", "true",  "[1.0, 2.0]", "[]",
                                                 "{}",      "1e9",   "-1e9",       "99999999999999999999",
                                                 "\"\"",    "0.5",   "1e-12",      "[0.0, 0.0, 0.0]",
                                                 "-180.0",  "181.0", "1e-6",       "\"home\""};

// One mutant of `text` (a TOML case file) from `rng`; `what` describes it.
std::string mutate(const std::string& text, std::mt19937_64& rng, std::string& what) {
  auto lines = split_lines(text);
  const auto assigns = assignment_lines(lines);
  auto pick = [&rng](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const std::size_t op = pick(12);
  if ((op <= 4 || op >= 10) && !assigns.empty()) {  // a value replaced: the most common mutation
    const std::size_t i = assigns[pick(assigns.size())];
    const std::string key = lines[i].substr(0, lines[i].find('='));
    std::string value = kHostileValues[pick(kHostileValues.size())];
    if (op == 4 || op >= 10) {  // a number scaled instead: often plausible, so the FE runs
      const std::string rhs = lines[i].substr(lines[i].find('=') + 1);
      char* end = nullptr;
      const double v = std::strtod(rhs.c_str(), &end);
      if (end != rhs.c_str()) {
        const double f = std::array<double, 8>{0.5, 0.9, 1.1, 2.0, 1e-3, 10.0, -1.0, 1e6}[pick(8)];
        value = std::to_string(v * f);
      }
    }
    lines[i] = key + "= " + value;
    what = "value " + lines[i];
  } else if (op == 5 && !assigns.empty()) {
    const std::size_t i = assigns[pick(assigns.size())];
    what = "deleted " + lines[i];
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
  } else if (op == 6 && !assigns.empty()) {
    const std::size_t i = assigns[pick(assigns.size())];
    what = "duplicated " + lines[i];
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
  } else if (op == 7 && !assigns.empty()) {
    const std::size_t i = assigns[pick(assigns.size())];
    lines[i].insert(lines[i].find_first_not_of(' '), "x");
    what = "misspelt " + lines[i];
  } else if (op == 8) {
    std::vector<std::size_t> headers;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (!lines[i].empty() && lines[i][0] == '[') headers.push_back(i);
    }
    if (headers.empty()) return text;
    const std::size_t i = headers[pick(headers.size())];
    lines[i] = pick(2) == 0 ? "[nonsense]" : lines[i].substr(0, lines[i].size() / 2);
    what = "header " + lines[i];
  } else {
    const std::string t = join_lines(lines);
    const std::size_t cut = pick(t.size());
    what = "truncated at byte " + std::to_string(cut);
    return t.substr(0, cut);
  }
  return join_lines(lines);
}

struct CommandRun {
  int code = -1;
  std::string out, err;
};

// One command line through the same apps as pkmfem and pkmfem-fe, output captured.
CommandRun run_command(std::vector<std::string> args) {
  CLI::App app;
  pkm::apps::configure_app(app);
  pkm::apps::register_pose_command(app);
  pkm::apps::register_analytic_command(app);
  pkm::apps::register_compare_command(app);
  std::vector<char*> argv;
  args.insert(args.begin(), "pkmfem");
  for (auto& a : args) argv.push_back(a.data());
  std::stringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  CommandRun r;
  r.code = pkm::apps::run_app(app, static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// An exit 1 must name the mutant's file: every message about a case starts from its path
// (keys and values follow it), so a bare word of the case ("pose", "model") does not count.
bool names_a_source(const std::string& message, const std::string& path) {
  return message.find(path) != std::string::npos;
}

// "nan" or "inf" as a printed number (not inside a word such as "info" or "infinite").
bool prints_non_finite(const std::string& out) {
  std::string lower(out.size(), ' ');
  std::transform(out.begin(), out.end(), lower.begin(),
                 [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  for (const std::string word : {"nan", "inf"}) {
    for (std::size_t p = lower.find(word); p != std::string::npos; p = lower.find(word, p + 1)) {
      const bool before = p > 0 && (std::isalpha(static_cast<unsigned char>(lower[p - 1])) != 0 || lower[p - 1] == '_');
      const std::size_t q = p + word.size();
      const bool after =
          q < lower.size() && (std::isalpha(static_cast<unsigned char>(lower[q])) != 0 || lower[q] == '_');
      if (!before && !after) return true;
    }
  }
  return false;
}

TEST(CaseFuzz, MutantsOfTheShippedCasesExitCleanlyAndNameTheirSource) {
  const fs::path src(PKM_SOURCE_DIR);
  const std::vector<fs::path> cases = {src / "cases/default.toml", src / "cases/config1_home.toml",
                                       src / "cases/config3_home.toml"};
  std::size_t mutants = 3000;
  if (const char* e = std::getenv("PKM_FUZZ_MUTANTS")) mutants = std::strtoull(e, nullptr, 10);
  const fs::path dir = pkm::testing::fresh_temp_folder("case-fuzz");
  std::mt19937_64 rng(20261218);
  std::map<std::string, std::array<std::size_t, 3>> counts;  // command -> exits 0, 1, 2
  std::size_t failures = 0;
  for (std::size_t n = 0; n < mutants; ++n) {
    const fs::path& base = cases[n % cases.size()];
    std::string what;
    const std::string text = mutate(read_text(base), rng, what);
    const std::string path = (dir / ("mutant_" + std::to_string(n) + ".toml")).string();
    std::ofstream(path) << text;
    for (const std::vector<std::string>& cmd :
         {std::vector<std::string>{"pose", path}, std::vector<std::string>{"analytic", path},
          std::vector<std::string>{"compare", path, "--fe", "beam", "--no-chain"}}) {
      const CommandRun r = run_command(cmd);
      const std::string label = cmd[0];
      const std::string context = label + " on " + base.filename().string() + " with " + what;
      if (r.code < 0 || r.code > 2) {
        ADD_FAILURE() << context << ": exit " << r.code << "\n" << r.err;
        ++failures;
        continue;
      }
      ++counts[label][static_cast<std::size_t>(r.code)];
      if (std::getenv("PKM_FUZZ_VERBOSE") != nullptr)
        std::cout << context << ": exit " << r.code << ": " << r.err.substr(0, 300) << '\n';
      if (r.code == 1 && !names_a_source(r.err, path)) {
        ADD_FAILURE() << context << ": exit 1 without naming the file: " << r.err;
        ++failures;
      }
      if (r.code == 0 && prints_non_finite(r.out)) {
        ADD_FAILURE() << context << ": exit 0 with a non-finite number in:\n" << r.out.substr(0, 2000);
        ++failures;
      }
    }
    if (failures > 400) break;  // enough to read
  }
  std::cout << "case fuzz: " << mutants << " mutants (seed 20261218) of " << cases.size() << " shipped cases\n";
  for (const auto& [cmd, c] : counts) {
    std::cout << "  " << cmd << ": exit 0 " << c[0] << ", exit 1 " << c[1] << ", exit 2 " << c[2] << '\n';
  }
  fs::remove_all(dir);
}

}  // namespace
