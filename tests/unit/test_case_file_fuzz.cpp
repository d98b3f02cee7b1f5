// Random mutations of the shipped case files fed to the case parser (issue 17, item 2): each one
// is either a valid case or a CaseError that names the file; never another exception, never a
// crash (the sanitized run in .ci/run runs this too). Deterministic: a fixed seed per file.
#include <catch2/catch.hpp>

#include "cases/dam_break_case.hpp"
#include "cases/dam_break_obstacle_case.hpp"
#include "cases/water_entry_case.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One random edit of `text`: delete, insert or replace a character (printable, a TOML
/// metacharacter, or any byte), duplicate or drop a line, or put a token in place of a number.
std::string mutate(std::string text, std::mt19937_64& rng) {
  if (text.empty()) return text;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  static const std::string meta = "[]{}=,.\"'#\n-+eE0123456789_ \t\\";
  static const std::vector<std::string> tokens = {"nan",  "inf", "-inf", "1e308", "-1", "0",  "1e-300",
                                                  "true", "\"\"", "[]",  "{}",    "0x10", "9999999999999999999"};
  const std::size_t at = pick(text.size());
  switch (pick(7)) {
    case 0: text.erase(at, 1); break;
    case 1: text.insert(at, 1, meta[pick(meta.size())]); break;
    case 2: text[at] = static_cast<char>(pick(256)); break;
    case 3: text[at] = meta[pick(meta.size())]; break;
    case 4: {  // duplicate the line that holds `at`
      const std::size_t b = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
      const std::size_t e = text.find('\n', at);
      const std::string line = text.substr(b, e == std::string::npos ? std::string::npos : e - b + 1);
      text.insert(b, line);
      break;
    }
    case 5: {  // drop the line that holds `at`
      const std::size_t b = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
      const std::size_t e = text.find('\n', at);
      text.erase(b, e == std::string::npos ? std::string::npos : e - b + 1);
      break;
    }
    default: {  // a token in place of the number at or after `at`
      const std::size_t b = text.find_first_of("0123456789", at);
      if (b == std::string::npos) break;
      const std::size_t e = text.find_first_not_of("0123456789.eE-+", b);
      text.replace(b, (e == std::string::npos ? text.size() : e) - b, tokens[pick(tokens.size())]);
    }
  }
  return text;
}

template <class Def>
void fuzz(const std::string& file, const Def& def, int mutations) {
  const std::string original = read(fs::path(SPH_TEST_DATA_DIR) / "cases" / file);
  REQUIRE_FALSE(original.empty());
  std::mt19937_64 rng(std::hash<std::string>{}(file));
  int valid = 0, refused = 0;
  for (int k = 0; k < mutations; ++k) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) text = mutate(text, rng);
    auto params = app::case_parameters(def);
    try {
      params.load_string(text, "fuzz_" + file);
      if (def.derive) def.derive(params);
      ++valid;
      // What was accepted is what the run keeps: case.toml (to_toml) read back gives the same
      // case, key for key, so a restart continues the case that was checked.
      auto again = app::case_parameters(def);
      again.load_string(params.to_toml(), "case.toml of fuzz_" + file);
      if (def.derive) def.derive(again);
      if (again.to_toml() != params.to_toml()) {
        INFO("mutation " << k << ":\n" << text << "\nwritten:\n" << params.to_toml() << "\nread back:\n"
                          << again.to_toml());
        FAIL_CHECK("the accepted case does not read back as itself");
      }
    } catch (const app::CaseError& e) {
      ++refused;
      // A refusal names the file, and where in it: the key, or the line of a syntax error.
      const std::string what = e.what();
      const bool names_file = what.find("fuzz_" + file) != std::string::npos;
      const bool names_place = what.find("key '") != std::string::npos || what.find("line ") != std::string::npos;
      if (!names_file || !names_place) {
        INFO("mutation " << k << ":\n" << text << "\nmessage: " << what);
        FAIL_CHECK("the message does not name the file and the key or line");
      }
    }
    // Anything else escaping (std::exception or worse) fails the test case by itself.
  }
  INFO(file << ": " << valid << " valid, " << refused << " refused");
  CHECK(valid > 0);    // the mutations also reach cases that are accepted
  CHECK(refused > 0);  // the mutations do reach the checks
}

}  // namespace

TEST_CASE("fuzz: mutated case files are a valid case or a CaseError naming the file", "[fuzz][parameters]") {
  fuzz("dam_break.toml", app::dam_break_case(), 1500);
  fuzz("dam_break_obstacle.toml", app::dam_break_obstacle_case(), 1000);
  fuzz("water_entry_paper.toml", app::water_entry_case(), 1000);
  fuzz("dam_break_trixiparticles.toml", app::dam_break_case(), 500);
}
