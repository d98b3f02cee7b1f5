#pragma once
/// Case parameters: every key is declared once (name, default, unit, description, valid range)
/// and that one declaration feeds the TOML parser, `--set key=value`, `--help` and the error
/// messages. Keys are dotted paths: `body.density` is `density` in the TOML table `[body]`.
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace sph::app {

/// Bad input (file, key, type or value). The message names the file, the key and the value;
/// apps print it and exit with code 2 before doing any work.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A number as a message shows it (shortest stream form: 0.5, 1e-05).
std::string number_text(double v);

/// A named measuring point (case key of type probes): `at` is the point (D numbers), `normal` an
/// optional unit vector pointing into the fluid (empty when not given).
struct Probe {
  std::string name;
  std::vector<double> at;
  std::vector<double> normal;
  double size = 0;  ///< length of the sensor's face along the wall [m] (0: a point)
};

enum class ParamType { real, integer, boolean, string, choice, vector, probes };

using ParamValue = std::variant<double, long long, bool, std::string, std::vector<double>, std::vector<Probe>>;

struct ParamSpec {
  std::string key;
  ParamType type;
  ParamValue default_value;
  std::string unit;         ///< "" for dimensionless / not applicable
  std::string description;
  double min = -1e300;      ///< inclusive bounds for real/integer (and every vector component)
  double max = 1e300;
  std::vector<std::string> choices;  ///< for choice
  std::size_t vector_size = 0;       ///< for vector: required length (0 = any)
};

class ParameterSet {
 public:
  // Declarations (each key once; declaring a key twice is a programming error: std::logic_error).
  void declare_real(const std::string& key, double def, const std::string& unit,
                    const std::string& description, double min = -1e300, double max = 1e300);
  void declare_integer(const std::string& key, long long def, const std::string& unit,
                       const std::string& description, long long min = -(1LL << 62),
                       long long max = (1LL << 62));
  void declare_bool(const std::string& key, bool def, const std::string& description);
  void declare_string(const std::string& key, const std::string& def, const std::string& description);
  void declare_choice(const std::string& key, const std::string& def,
                      const std::vector<std::string>& choices, const std::string& description);
  void declare_vector(const std::string& key, const std::vector<double>& def, const std::string& unit,
                      const std::string& description, std::size_t size = 0, double min = -1e300,
                      double max = 1e300);
  void declare_probes(const std::string& key, const std::vector<Probe>& def, const std::string& unit,
                      const std::string& description);

  /// Reads a TOML case file. Throws CaseError for a missing/unreadable file, TOML syntax error
  /// (with line), an unknown key, a wrong type or an out-of-range value.
  void load_file(const std::filesystem::path& file);
  /// Parses a TOML document from a string (same checks as load_file; `origin` names it in messages,
  /// verbatim: "unknown key 'x' in <origin> (line 3)", "<origin>: key 'dx' = ...").
  void load_string(const std::string& toml_text, const std::string& origin);
  /// Applies one `key=value` override; value is read as a TOML value (`dx=0.02`, `kernel=wendland_c2`
  /// and `kernel="wendland_c2"` both work for strings; vectors as `[1, 2]`). Throws CaseError.
  void set_override(const std::string& assignment);

  double real(const std::string& key) const;
  long long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  const std::string& string(const std::string& key) const;  ///< for string and choice
  const std::vector<double>& vector(const std::string& key) const;
  const std::vector<Probe>& probes(const std::string& key) const;
  /// True when the value came from a file or an override rather than the default.
  bool is_set(const std::string& key) const;
  /// Where the value of `key` came from: "case file 'x.toml' (line 3)", "--set" or "the default".
  std::string origin_of(const std::string& key) const;
  /// `message` (a case's own check, e.g. "column.length = 5 m exceeds tank.length = 3.22 m") with
  /// the origin of every declared key it names appended, so that the user learns which file,
  /// line or override to edit: "... [column.length: case file 'x.toml' (line 2); tank.length: the
  /// default]". Unchanged when it names no key.
  std::string with_origins(const std::string& message) const;
  /// A default that follows other keys (e.g. probes on a wall at x = tank.length): replaces the
  /// value of `key` when no file or override set it, checked as any value, and leaves is_set()
  /// false. Does nothing when the key was set.
  void derive_default(const std::string& key, ParamValue value);

  /// Every declared key with type, default, unit, range/choices and description (for --help).
  std::string help() const;
  /// The effective case as a TOML document (every key, current values, a comment per key with
  /// unit and description), which load_string() reads back to the same values.
  std::string to_toml() const;

  const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  const ParamSpec& spec(const std::string& key) const;
  /// Checks `value` against the spec (range, choices, probe rules) and stores it; `line` (1-based,
  /// 0 = unknown) is appended to the error message.
  void set_value(const ParamSpec& spec, ParamValue value, const std::string& origin,
                 std::size_t line = 0);
  void declare(ParamSpec spec);
  /// `origin` is the full description used in messages ("case file 'x.toml'", "--set", ...).
  void load_document(const std::string& toml_text, const std::string& origin);
  std::string suggestion(const std::string& unknown_key) const;
  std::vector<ParamSpec> specs_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, bool> set_;
  std::map<std::string, std::string> origin_;  // origin of each value set from a file or --set
};

}  // namespace sph::app
