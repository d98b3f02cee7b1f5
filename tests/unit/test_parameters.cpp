#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "framework/command_line.hpp"
#include "framework/parameters.hpp"

namespace fs = std::filesystem;
using sph::app::CaseError;
using sph::app::CommandLine;
using sph::app::ParameterSet;
using sph::app::Probe;
using Catch::Matchers::Contains;

namespace {

/// A fresh directory per test, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = fs::temp_directory_path() /
           ("sph_test_parameters_" + std::to_string(stamp) + "_" + std::to_string(counter++));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = path / name;
    std::ofstream(file) << text;
    return file;
  }
};

/// A set of keys of every type, as an app would declare them.
ParameterSet make_params() {
  ParameterSet p;
  p.declare_real("dx", 0.02, "m", "Initial particle spacing", 1e-5, 1.0);
  p.declare_integer("steps", 100, "", "Number of time steps", 1, 1000000);
  p.declare_bool("verbose", false, "Print progress");
  p.declare_string("title", "dam break", "Title of the run");
  p.declare_choice("kernel", "cubic", {"cubic", "wendland_c2", "quintic"}, "Smoothing kernel");
  p.declare_real("body.density", 1000.0, "kg/m^3", "Density of the floating body", 1.0, 1e5);
  p.declare_vector("body.size", {0.5, 0.25}, "m", "Width and height of the body", 2, 0.0, 10.0);
  p.declare_real("fluid.viscosity.alpha", 0.01, "", "Artificial viscosity coefficient", 0.0, 1.0);
  p.declare_vector("gravity", {0.0, -9.81}, "m/s^2", "Gravity vector", 2);
  p.declare_probes("gauges", {}, "m", "Pressure probes");
  return p;
}

/// Runs `f`, requires a CaseError and returns its message.
template <class F>
std::string case_error(F&& f) {
  try {
    f();
  } catch (const CaseError& e) {
    return e.what();
  }
  FAIL("no CaseError thrown");
  return "";
}

/// argv for CommandLine::parse from a list of words (the strings outlive the call).
struct Argv {
  std::vector<std::string> words;
  std::vector<char*> pointers;
  explicit Argv(std::vector<std::string> w) : words(std::move(w)) {
    for (std::string& s : words) pointers.push_back(s.data());
    pointers.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(words.size()); }
  char** argv() { return pointers.data(); }
};

/// Runs `f` with std::cout and std::cerr redirected into `out` and `err`. Catch2 reports on
/// std::cout, so no CHECK may run while the streams are redirected.
template <class F>
auto captured(std::string& out, std::string& err, F&& f) {
  std::ostringstream o, e;
  std::streambuf* old_out = std::cout.rdbuf(o.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(e.rdbuf());
  struct Restore {
    std::streambuf* out;
    std::streambuf* err;
    ~Restore() {
      std::cout.rdbuf(out);
      std::cerr.rdbuf(err);
    }
  } restore{old_out, old_err};
  auto result = f();
  out = o.str();
  err = e.str();
  return result;
}

/// CommandLine::parse on `words`, with its output captured.
std::optional<int> parse(CommandLine& cl, ParameterSet& p, std::vector<std::string> words, std::string& out,
                         std::string& err) {
  Argv a(std::move(words));
  return captured(out, err, [&] { return cl.parse(a.argc(), a.argv(), p); });
}

}  // namespace

TEST_CASE("parameters: defaults, file and --set in order") {
  TempDir dir;
  ParameterSet p = make_params();
  CHECK(p.real("dx") == 0.02);
  CHECK(p.integer("steps") == 100);
  CHECK_FALSE(p.boolean("verbose"));
  CHECK(p.string("kernel") == "cubic");
  CHECK(p.vector("gravity") == std::vector<double>{0.0, -9.81});
  CHECK(p.probes("gauges").empty());
  CHECK_FALSE(p.is_set("dx"));

  const fs::path file = dir.write("case.toml",
                                  "dx = 0.01\n"
                                  "kernel = \"quintic\"\n"
                                  "[body]\n"
                                  "density = 500\n"  // an integer literal for a real key
                                  "size = [1, 0.5]\n"
                                  "[fluid.viscosity]\n"
                                  "alpha = 0.02\n");
  p.load_file(file);
  CHECK(p.real("dx") == 0.01);
  CHECK(p.is_set("dx"));
  CHECK_FALSE(p.is_set("steps"));
  CHECK(p.string("kernel") == "quintic");
  CHECK(p.real("body.density") == 500.0);
  CHECK(p.vector("body.size") == std::vector<double>{1.0, 0.5});
  CHECK(p.real("fluid.viscosity.alpha") == 0.02);

  p.set_override("dx=0.005");
  p.set_override("kernel=wendland_c2");  // a bare word, not TOML
  p.set_override("title = \"second run\"");
  p.set_override("body.size=[2, 1]");
  p.set_override("verbose=true");
  p.set_override("dx=0.004");  // later wins
  CHECK(p.real("dx") == 0.004);
  CHECK(p.string("kernel") == "wendland_c2");
  CHECK(p.string("title") == "second run");
  CHECK(p.vector("body.size") == std::vector<double>{2.0, 1.0});
  CHECK(p.boolean("verbose"));
  CHECK(p.real("body.density") == 500.0);  // untouched by --set
}

TEST_CASE("parameters: dotted keys and a table for a vector key") {
  ParameterSet p = make_params();
  p.load_string("body.density = 700.0\nfluid.viscosity.alpha = 0.1\n", "inline");
  CHECK(p.real("body.density") == 700.0);
  CHECK(p.real("fluid.viscosity.alpha") == 0.1);
  // A declared key of vector type is a value: writing it as a table is a type error, not a sub-table.
  const std::string msg = case_error([&] { p.load_string("[gravity]\nx = 1\n", "inline"); });
  CHECK_THAT(msg, Contains("inline") && Contains("'gravity'") && Contains("wrong type"));
}

TEST_CASE("parameters: missing file") {
  TempDir dir;
  ParameterSet p = make_params();
  const std::string msg = case_error([&] { p.load_file(dir.path / "nofile.toml"); });
  CHECK_THAT(msg, Contains("cannot open case file") && Contains("nofile.toml"));
}

TEST_CASE("parameters: malformed TOML names file, line and column") {
  TempDir dir;
  ParameterSet p = make_params();
  const fs::path file = dir.write("broken.toml", "dx = 0.01\nsteps = = 3\n");
  const std::string msg = case_error([&] { p.load_file(file); });
  CHECK_THAT(msg, Contains("broken.toml") && Contains("line 2") && Contains("column"));
  CHECK(p.real("dx") == 0.02);  // nothing applied from a broken file
}

TEST_CASE("parameters: unknown key with a suggestion") {
  TempDir dir;
  ParameterSet p = make_params();
  SECTION("top level") {
    const fs::path file = dir.write("case.toml", "steps = 10\ndz = 0.01\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("unknown key 'dz'") && Contains("case.toml") && Contains("line 2") &&
                        Contains("0.01") && Contains("did you mean 'dx'?"));
    CHECK(p.integer("steps") == 100);  // all or nothing
  }
  SECTION("in a table") {
    const fs::path file = dir.write("case.toml", "[body]\ndensty = 500\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("unknown key 'body.densty'") && Contains("case.toml") && Contains("500") &&
                        Contains("did you mean 'body.density'?"));
  }
  SECTION("far from every key") {
    const fs::path file = dir.write("case.toml", "[foo]\nbar = 3\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("unknown key 'foo.bar'") && Contains("case.toml") && Contains("line 2"));
    CHECK_THAT(msg, !Contains("did you mean"));
  }
  SECTION("outside its table") {
    const fs::path file = dir.write("case.toml", "density = 500\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("did you mean 'body.density'?"));
  }
}

TEST_CASE("parameters: wrong types") {
  TempDir dir;
  ParameterSet p = make_params();
  SECTION("string for a real") {
    const fs::path file = dir.write("case.toml", "dx = \"small\"\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("case.toml") && Contains("'dx'") && Contains("small") && Contains("wrong type"));
  }
  SECTION("float for an integer") {
    const fs::path file = dir.write("case.toml", "steps = 2.5\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("case.toml") && Contains("'steps'") && Contains("2.5") && Contains("integer"));
  }
  SECTION("vector of the wrong length") {
    const fs::path file = dir.write("case.toml", "gravity = [0, -9.81, 0]\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("case.toml") && Contains("'gravity'") && Contains("-9.81") && Contains("2"));
  }
}

TEST_CASE("parameters: out of range") {
  TempDir dir;
  ParameterSet p = make_params();
  const fs::path file = dir.write("x.toml", "dx = -0.01\n");
  const std::string msg = case_error([&] { p.load_file(file); });
  CHECK_THAT(msg, Contains("x.toml") && Contains("key 'dx' = -0.01 is out of range [1e-05, 1] (m)"));
  const std::string vmsg = case_error([&] { p.load_string("[body]\nsize = [1, 11]\n", "vec.toml"); });
  CHECK_THAT(vmsg, Contains("vec.toml") && Contains("'body.size'") && Contains("11") && Contains("range"));
}

TEST_CASE("parameters: bad choice lists the choices") {
  ParameterSet p = make_params();
  const std::string msg = case_error([&] { p.load_string("kernel = \"gauss\"\n", "choice.toml"); });
  CHECK_THAT(msg, Contains("choice.toml") && Contains("'kernel'") && Contains("gauss") &&
                      Contains("cubic|wendland_c2|quintic"));
}

TEST_CASE("parameters: probes keep file order and are checked") {
  TempDir dir;
  ParameterSet p = make_params();
  SECTION("order and optional normal") {
    const fs::path file = dir.write("case.toml",
                                    "gauges = [\n"
                                    "  { name = \"Z\", at = [3.22, 0.16], normal = [-1.0, 0.0] },\n"
                                    "  { name = \"A\", at = [1, 2] },\n"
                                    "  { name = \"M\", at = [0.5, 0.5], normal = [0, 1] },\n"
                                    "]\n");
    p.load_file(file);
    const std::vector<Probe>& g = p.probes("gauges");
    REQUIRE(g.size() == 3);
    CHECK(g[0].name == "Z");
    CHECK(g[1].name == "A");
    CHECK(g[2].name == "M");
    CHECK(g[0].at == std::vector<double>{3.22, 0.16});
    CHECK(g[0].normal == std::vector<double>{-1.0, 0.0});
    CHECK(g[1].normal.empty());
  }
  SECTION("missing at") {
    const fs::path file = dir.write("case.toml", "gauges = [ { name = \"P1\", normal = [1, 0] } ]\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("case.toml") && Contains("'gauges'") && Contains("P1") && Contains("'at'"));
  }
  SECTION("duplicate name") {
    const fs::path file = dir.write("case.toml",
                                    "gauges = [ { name = \"P1\", at = [1, 0] }, { name = \"P1\", at = [2, 0] } ]\n");
    const std::string msg = case_error([&] { p.load_file(file); });
    CHECK_THAT(msg, Contains("case.toml") && Contains("'gauges'") && Contains("P1") && Contains("duplicate"));
  }
  SECTION("unknown field") {
    const std::string msg =
        case_error([&] { p.load_string("gauges = [ { name = \"P1\", at = [1, 0], nromal = [1, 0] } ]", "s"); });
    CHECK_THAT(msg, Contains("'gauges'") && Contains("nromal"));
  }
  SECTION("sensor face size") {
    p.load_string("gauges = [ { name = \"P1\", at = [3.22, 0.16], normal = [-1, 0], size = 0.09 }, "
                  "{ name = \"P2\", at = [1, 0] } ]",
                  "s");
    CHECK(p.probes("gauges")[0].size == 0.09);
    CHECK(p.probes("gauges")[1].size == 0);
    const std::string msg =
        case_error([&] { p.load_string("gauges = [ { name = \"P1\", at = [1, 0], size = -1 } ]", "s.toml"); });
    CHECK_THAT(msg, Contains("s.toml") && Contains("'gauges'") && Contains("P1") && Contains("'size'"));
  }
}

TEST_CASE("parameters: bad --set") {
  ParameterSet p = make_params();
  SECTION("no '='") {
    const std::string msg = case_error([&] { p.set_override("dx0.01"); });
    CHECK_THAT(msg, Contains("--set") && Contains("dx0.01"));
  }
  SECTION("unknown key") {
    const std::string msg = case_error([&] { p.set_override("kernal=cubic"); });
    CHECK_THAT(msg, Contains("--set") && Contains("unknown key 'kernal'") && Contains("cubic") &&
                        Contains("did you mean 'kernel'?"));
  }
  SECTION("out of range") {
    const std::string msg = case_error([&] { p.set_override("dx=2"); });
    CHECK_THAT(msg, Contains("--set") && Contains("'dx' = 2 is out of range"));
  }
  SECTION("not a number") {
    const std::string msg = case_error([&] { p.set_override("dx=abc"); });
    CHECK_THAT(msg, Contains("--set") && Contains("'dx'") && Contains("abc"));
  }
  SECTION("bad choice") {
    const std::string msg = case_error([&] { p.set_override("kernel=gauss"); });
    CHECK_THAT(msg, Contains("--set") && Contains("gauss") && Contains("wendland_c2"));
  }
  CHECK(p.real("dx") == 0.02);
}

TEST_CASE("parameters: to_toml round trip") {
  ParameterSet p = make_params();
  p.set_override("dx=0.1");
  p.set_override("body.density=" + std::string("333.33333333333331"));
  p.set_override("steps=123456");
  p.set_override("verbose=true");
  p.set_override("title=\"quote \\\" backslash \\\\ tab \\t end\"");
  p.set_override("kernel=quintic");
  p.set_override("gravity=[1e-300, -9.81]");
  p.set_override("gauges=[{name=\"P2\", at=[3.22, 0.16], normal=[-1.0, 0.0]}, {name=\"P1\", at=[0.1, 0.2]}]");
  p.load_string("[body]\nsize = [0.1, 3.0]\n", "setup");
  // 1/3 is not representable in a short decimal; it must survive anyway.
  p.load_string("fluid.viscosity.alpha = " + std::string("0.33333333333333331"), "setup");
  REQUIRE(p.real("fluid.viscosity.alpha") == 1.0 / 3.0);

  const std::string doc = p.to_toml();
  INFO(doc);
  CHECK_THAT(doc, Contains("[body]") && Contains("# Initial particle spacing [m]"));

  ParameterSet q = make_params();
  q.load_string(doc, "round trip");
  for (const auto& spec : p.specs()) {
    const std::string& k = spec.key;
    INFO(k);
    switch (spec.type) {
      case sph::app::ParamType::real: CHECK(q.real(k) == p.real(k)); break;
      case sph::app::ParamType::integer: CHECK(q.integer(k) == p.integer(k)); break;
      case sph::app::ParamType::boolean: CHECK(q.boolean(k) == p.boolean(k)); break;
      case sph::app::ParamType::string:
      case sph::app::ParamType::choice: CHECK(q.string(k) == p.string(k)); break;
      case sph::app::ParamType::vector: CHECK(q.vector(k) == p.vector(k)); break;
      case sph::app::ParamType::probes: {
        const auto& a = p.probes(k);
        const auto& b = q.probes(k);
        REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
          CHECK(a[i].name == b[i].name);
          CHECK(a[i].at == b[i].at);
          CHECK(a[i].normal == b[i].normal);
          CHECK(a[i].size == b[i].size);
        }
        break;
      }
    }
    CHECK(q.is_set(k));  // every key is written
  }
  CHECK(q.real("dx") == 0.1);
  CHECK(q.probes("gauges").front().name == "P2");
  CHECK(q.string("title") == "quote \" backslash \\ tab \t end");
  // Defaults round-trip too (an empty probe list included).
  ParameterSet d = make_params();
  ParameterSet e = make_params();
  e.load_string(d.to_toml(), "defaults");
  CHECK(e.probes("gauges").empty());
  CHECK(e.vector("gravity") == d.vector("gravity"));
}

TEST_CASE("parameters: help lists every key") {
  const ParameterSet p = make_params();
  const std::string h = p.help();
  CHECK_THAT(h, Contains("  dx (real, default: 0.02, unit: m, range [1e-05, 1])\n      Initial particle spacing"));
  CHECK_THAT(h, Contains("choices: cubic|wendland_c2|quintic"));
  CHECK_THAT(h, Contains("gauges (probes"));
  CHECK(h.find("  dx ") < h.find("  gauges "));  // declaration order
}

TEST_CASE("parameters: accessors reject programming errors") {
  ParameterSet p = make_params();
  CHECK_THROWS_AS(p.real("nope"), std::logic_error);
  CHECK_THROWS_AS(p.integer("dx"), std::logic_error);
  CHECK_THROWS_AS(p.string("dx"), std::logic_error);
  CHECK_THROWS_AS(p.declare_real("dx", 1.0, "", "again"), std::logic_error);
  CHECK_THROWS_AS(p.declare_real("body", 1.0, "", "clashes with the table"), std::logic_error);
  CHECK_THROWS_AS(p.declare_real("bad_default", 5.0, "", "", 0.0, 1.0), std::logic_error);
  CHECK_THROWS_AS(p.real("bad_default"), std::logic_error);  // the failed declaration left nothing
}

TEST_CASE("parameters: CommandLine parse") {
  TempDir dir;
  ParameterSet p = make_params();
  CommandLine cl("dam_break", "Dam break test case");
  cl.options.out_dir = "out/default";
  std::string out, err;

  SECTION("good input") {
    const fs::path file = dir.write("case.toml", "dx = 0.01\n");
    const auto rc = parse(cl, p,
                          {"dam_break", "--set", "dx=0.005", file.string(), "--threads", "3", "--set",
                           "kernel=quintic", "--overwrite"},
                          out, err);
    INFO(err);
    CHECK_FALSE(rc.has_value());
    CHECK(cl.options.case_file == file);
    CHECK(cl.options.out_dir == fs::path("out/default"));
    CHECK(cl.options.threads == 3);
    CHECK(cl.options.overwrite);
    CHECK_FALSE(cl.options.restart.has_value());
    CHECK(cl.options.sets == std::vector<std::string>{"dx=0.005", "kernel=quintic"});
    CHECK(p.real("dx") == 0.005);  // --set wins over the file whatever the argv order
    CHECK(p.string("kernel") == "quintic");
  }
  SECTION("no case file, --out and --restart") {
    const auto rc = parse(cl, p, {"dam_break", "--out", "elsewhere", "--restart", "old_run"}, out, err);
    INFO(err);
    CHECK_FALSE(rc.has_value());
    CHECK_FALSE(cl.options.case_file.has_value());
    CHECK(cl.options.out_dir == fs::path("elsewhere"));
    CHECK(cl.options.restart == fs::path("old_run"));
  }
  SECTION("unknown key in the case file") {
    const fs::path file = dir.write("case.toml", "dz = 0.01\n");
    CHECK(parse(cl, p, {"dam_break", file.string()}, out, err) == 2);
    CHECK_THAT(err, Contains("error: unknown key 'dz'") && Contains("case.toml"));
  }
  SECTION("bad --set") {
    CHECK(parse(cl, p, {"dam_break", "--set", "dx=-1"}, out, err) == 2);
    CHECK_THAT(err, Contains("error: --set") && Contains("'dx'"));
  }
  SECTION("CLI11 error") {
    CHECK(parse(cl, p, {"dam_break", "--threads", "many"}, out, err) == 2);
    CHECK_THAT(err, Contains("error: "));
  }
  SECTION("--help") {
    CHECK(parse(cl, p, {"dam_break", "--help"}, out, err) == 0);
    CHECK_THAT(out, Contains("--set") && Contains("out/default") &&
                        Contains("Case keys (TOML file or --set key=value):") && Contains("body.density"));
  }
}

TEST_CASE("parameters: run_guarded exit codes") {
  std::string out, err;
  const auto codes = captured(out, err, [] {
    return std::vector<int>{sph::app::run_guarded([] { return 0; }),
                            sph::app::run_guarded([]() -> int { throw CaseError("bad case"); }),
                            sph::app::run_guarded([]() -> int { throw std::runtime_error("disk full"); })};
  });
  CHECK(codes == std::vector<int>{0, 2, 1});
  CHECK_THAT(err, Contains("error: bad case") && Contains("error: disk full"));
}

TEST_CASE("parameters: NaN and infinite values are refused, named as such where no range is declared") {
  ParameterSet p = make_params();
  // A bounded real: NaN fails the range check (written so that NaN cannot pass), inf too.
  for (const char* v : {"nan", "inf", "-inf"}) {
    const std::string msg = case_error([&] { p.load_string(std::string("dx = ") + v + "\n", "nan.toml"); });
    CHECK_THAT(msg, Contains("nan.toml") && Contains("key 'dx'") && Contains("out of range"));
  }
  // An unbounded vector: no range to quote, so the message says what is wrong.
  const std::string vmsg = case_error([&] { p.load_string("gravity = [0.0, inf]\n", "inf.toml"); });
  CHECK_THAT(vmsg, Contains("inf.toml") && Contains("key 'gravity'") && Contains("has a component that is not finite"));
  const std::string nmsg = case_error([&] { p.load_string("gravity = [nan, -9.81]\n", "nan2.toml"); });
  CHECK_THAT(nmsg, Contains("nan2.toml") && Contains("not finite"));
}
