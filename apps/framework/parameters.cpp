#include "framework/parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <toml++/toml.h>

namespace sph::app {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
namespace {

// Integer keys store their bounds as doubles; these are the sentinels of "no bound" for both kinds.
constexpr double kRealUnbounded = 1e300;
constexpr double kIntegerUnbounded = static_cast<double>(1LL << 62);

const char* type_name(ParamType type) {
  switch (type) {
    case ParamType::real: return "real";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::string: return "string";
    case ParamType::choice: return "choice";
    case ParamType::vector: return "vector";
    case ParamType::probes: return "probes";
  }
  return "?";
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

/// Shortest text that reads back to exactly the same double. With `toml_float`, a ".0" keeps an
/// integral value a TOML float (so the document says what the key is).
std::string format_real(double v, bool toml_float = false) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, result.ptr);
  if (toml_float && s.find_first_of(".en") == std::string::npos) s += ".0";  // 'n': inf and nan
  return s;
}

/// A TOML basic string (also used in messages, where the quotes show where the value ends).
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += hex;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string format_numbers(const std::vector<double>& v, bool toml) {
  std::vector<std::string> parts;
  for (const double x : v) parts.push_back(format_real(x, toml));
  return "[" + join(parts, ", ") + "]";
}

std::string format_probe(const Probe& p, bool toml) {
  std::string s = "{ name = " + quote(p.name) + ", at = " + format_numbers(p.at, toml);
  if (!p.normal.empty()) s += ", normal = " + format_numbers(p.normal, toml);
  if (p.size > 0) s += ", size = " + format_real(p.size, toml);
  return s + " }";
}

/// One line for messages and help, valid TOML when `toml` is set.
std::string format_value(const ParamValue& value, bool toml) {
  return std::visit(
      [toml](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) {
          return format_real(v, toml);
        } else if constexpr (std::is_same_v<T, long long>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return quote(v);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          return format_numbers(v, toml);
        } else {
          std::vector<std::string> parts;
          for (const Probe& p : v) parts.push_back(format_probe(p, toml));
          return "[" + join(parts, ", ") + "]";
        }
      },
      value);
}

/// A TOML node as the user wrote it (roughly), on one line and short enough for a message.
std::string node_text(const toml::node& node) {
  std::ostringstream os;
  if (const auto* table = node.as_table()) {
    // A [table] section would print as bare `key = value` lines; braces show it is a table.
    toml::table copy = *table;
    copy.is_inline(true);
    os << copy;
  } else {
    node.visit([&os](const auto& n) { os << n; });
  }
  std::string s;
  bool space = false;
  for (const char c : os.str()) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !s.empty();
    } else {
      if (space) s += ' ';
      space = false;
      s += c;
    }
  }
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

std::string line_note(std::size_t line) { return line ? " (line " + std::to_string(line) + ")" : ""; }

bool has_min(const ParamSpec& s) {
  return s.min > -(s.type == ParamType::integer ? kIntegerUnbounded : kRealUnbounded);
}
bool has_max(const ParamSpec& s) {
  return s.max < (s.type == ParamType::integer ? kIntegerUnbounded : kRealUnbounded);
}

std::string format_bound(const ParamSpec& s, double b) {
  return s.type == ParamType::integer ? std::to_string(static_cast<long long>(b)) : format_real(b);
}

/// "[a, b]", "[a, inf)", "(-inf, b]" or "" when the key takes any number.
std::string range_text(const ParamSpec& s) {
  if (!has_min(s) && !has_max(s)) return "";
  return (has_min(s) ? "[" + format_bound(s, s.min) : "(-inf") + ", " +
         (has_max(s) ? format_bound(s, s.max) + "]" : "inf)");
}

std::string expected_text(const ParamSpec& s) {
  switch (s.type) {
    case ParamType::real: return "a real number";
    case ParamType::integer: return "an integer";
    case ParamType::boolean: return "true or false";
    case ParamType::string: return "a string";
    case ParamType::choice: return "one of " + join(s.choices, "|");
    case ParamType::vector:
      return s.vector_size ? "an array of " + std::to_string(s.vector_size) + " numbers"
                           : "an array of numbers";
    case ParamType::probes:
      return "an array of inline tables like { name = \"P1\", at = [x, y], normal = [nx, ny] }";
  }
  return "?";
}

std::string key_prefix(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}
std::string key_leaf(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::optional<double> as_number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

std::optional<std::vector<double>> as_numbers(const toml::node& n) {
  const auto* array = n.as_array();
  if (!array) return std::nullopt;
  std::vector<double> out;
  for (const toml::node& element : *array) {
    const auto x = as_number(element);
    if (!x) return std::nullopt;
    out.push_back(*x);
  }
  return out;
}

/// Where a TOML value came from, for messages.
struct Place {
  const std::string& origin;
  std::size_t line;
};

[[noreturn]] void wrong_type(const ParamSpec& s, const toml::node& node, const Place& at) {
  throw CaseError(at.origin + ": key '" + s.key + "' = " + node_text(node) +
                  " has the wrong type, expected " + expected_text(s) + line_note(at.line));
}

Probe convert_probe(const ParamSpec& s, const toml::node& element, std::size_t number, const Place& at) {
  const std::string where = at.origin + ": key '" + s.key + "', probe #" + std::to_string(number) + " " +
                            node_text(element) + ": ";
  const auto* table = element.as_table();
  if (!table) throw CaseError(where + "expected an inline table { name = ..., at = [...] }" + line_note(at.line));
  Probe p;
  bool has_name = false;
  bool has_at = false;
  for (const auto& [field, value] : *table) {
    if (field == "name") {
      const auto* name = value.as_string();
      if (!name) throw CaseError(where + "'name' must be a string" + line_note(at.line));
      p.name = name->get();
      has_name = true;
    } else if (field == "at" || field == "normal") {
      auto numbers = as_numbers(value);
      if (!numbers) throw CaseError(where + "'" + std::string(field.str()) + "' must be an array of numbers" +
                                    line_note(at.line));
      (field == "at" ? p.at : p.normal) = std::move(*numbers);
      has_at = has_at || field == "at";
    } else if (field == "size") {
      const auto size = as_number(value);
      if (!size || !(*size >= 0))
        throw CaseError(where + "'size' must be a number >= 0 (the sensor face's length, metres)" +
                        line_note(at.line));
      p.size = *size;
    } else {
      throw CaseError(where + "unknown field '" + std::string(field.str()) +
                      "' (a probe has name, at and optionally normal and size)" + line_note(at.line));
    }
  }
  if (!has_name) throw CaseError(where + "missing 'name'" + line_note(at.line));
  if (!has_at) throw CaseError(where + "missing 'at' (the probe position)" + line_note(at.line));
  return p;
}

/// Type conversion only; ranges and the other value rules are checked by set_value.
ParamValue convert(const ParamSpec& s, const toml::node& node, const Place& at) {
  switch (s.type) {
    case ParamType::real:
      if (const auto x = as_number(node)) return *x;
      break;
    case ParamType::integer:
      if (const auto* i = node.as_integer()) return i->get();
      break;
    case ParamType::boolean:
      if (const auto* b = node.as_boolean()) return b->get();
      break;
    case ParamType::string:
    case ParamType::choice:
      if (const auto* str = node.as_string()) return str->get();
      break;
    case ParamType::vector:
      if (auto v = as_numbers(node)) return std::move(*v);
      break;
    case ParamType::probes:
      if (const auto* array = node.as_array()) {
        std::vector<Probe> probes;
        for (std::size_t i = 0; i < array->size(); ++i)
          probes.push_back(convert_probe(s, *array->get(i), i + 1, at));
        return probes;
      }
      break;
  }
  wrong_type(s, node, at);
}

bool valid_key_syntax(const std::string& key) {
  // Bare TOML keys only, so to_toml() never needs quoted keys.
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
    return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

// Declarations -----------------------------------------------------------------------------------

void ParameterSet::declare(ParamSpec s) {
  if (!valid_key_syntax(s.key))
    throw std::logic_error("parameter key '" + s.key + "' is not a dotted path of bare TOML keys");
  if (index_.count(s.key)) throw std::logic_error("parameter '" + s.key + "' declared twice");
  // A key cannot be both a value and a table holding other keys.
  for (const auto& [other, i] : index_) {
    if (other.starts_with(s.key + ".") || s.key.starts_with(other + "."))
      throw std::logic_error("parameter '" + s.key + "' clashes with '" + other + "'");
  }
  const std::string key = s.key;
  specs_.push_back(std::move(s));
  index_[key] = specs_.size() - 1;
  try {
    set_value(specs_.back(), specs_.back().default_value, "default of '" + key + "'");
  } catch (const CaseError& e) {
    specs_.pop_back();
    index_.erase(key);
    values_.erase(key);
    throw std::logic_error(std::string("invalid declaration: ") + e.what());
  }
  set_[key] = false;
}

void ParameterSet::declare_real(const std::string& key, double def, const std::string& unit,
                                const std::string& description, double min, double max) {
  declare({key, ParamType::real, def, unit, description, min, max, {}, 0});
}

void ParameterSet::declare_integer(const std::string& key, long long def, const std::string& unit,
                                   const std::string& description, long long min, long long max) {
  declare({key, ParamType::integer, def, unit, description, static_cast<double>(min),
           static_cast<double>(max), {}, 0});
}

void ParameterSet::declare_bool(const std::string& key, bool def, const std::string& description) {
  declare({key, ParamType::boolean, def, "", description, -kRealUnbounded, kRealUnbounded, {}, 0});
}

void ParameterSet::declare_string(const std::string& key, const std::string& def,
                                  const std::string& description) {
  declare({key, ParamType::string, def, "", description, -kRealUnbounded, kRealUnbounded, {}, 0});
}

void ParameterSet::declare_choice(const std::string& key, const std::string& def,
                                  const std::vector<std::string>& choices, const std::string& description) {
  if (choices.empty()) throw std::logic_error("choice parameter '" + key + "' has no choices");
  declare({key, ParamType::choice, def, "", description, -kRealUnbounded, kRealUnbounded, choices, 0});
}

void ParameterSet::declare_vector(const std::string& key, const std::vector<double>& def,
                                  const std::string& unit, const std::string& description, std::size_t size,
                                  double min, double max) {
  declare({key, ParamType::vector, def, unit, description, min, max, {}, size});
}

void ParameterSet::declare_probes(const std::string& key, const std::vector<Probe>& def,
                                  const std::string& unit, const std::string& description) {
  declare({key, ParamType::probes, def, unit, description, -kRealUnbounded, kRealUnbounded, {}, 0});
}

// Values -------------------------------------------------------------------------------------------

void ParameterSet::set_value(const ParamSpec& s, ParamValue value, const std::string& origin,
                             std::size_t line) {
  const std::string head = origin + ": key '" + s.key + "' = ";
  const std::string unit = s.unit.empty() ? "" : " (" + s.unit + ")";
  const auto check_range = [&](double x) {
    // Written so that NaN fails too.
    if (!(x >= s.min && x <= s.max)) {
      const std::string why = std::isfinite(x) || !range_text(s).empty() ? " is out of range " + range_text(s)
                                                                         : s.type == ParamType::real
                                                                               ? " is not a finite number"
                                                                               : " has a component that is not finite";
      throw CaseError(head + format_value(value, false) + why + unit + line_note(line));
    }
  };
  switch (s.type) {
    case ParamType::real: check_range(std::get<double>(value)); break;
    case ParamType::integer: check_range(static_cast<double>(std::get<long long>(value))); break;
    case ParamType::choice: {
      const auto& v = std::get<std::string>(value);
      if (std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end())
        throw CaseError(head + quote(v) + " is not one of " + join(s.choices, "|") + line_note(line));
      break;
    }
    case ParamType::vector: {
      const auto& v = std::get<std::vector<double>>(value);
      if (s.vector_size && v.size() != s.vector_size)
        throw CaseError(head + format_value(value, false) + " has " + std::to_string(v.size()) +
                        (v.size() == 1 ? " value" : " values") + ", expected " + std::to_string(s.vector_size) + line_note(line));
      for (const double x : v) check_range(x);
      break;
    }
    case ParamType::probes: {
      auto& probes = std::get<std::vector<Probe>>(value);
      std::set<std::string> names;
      for (Probe& p : probes) {
        const std::string where = origin + ": key '" + s.key + "', probe " + format_probe(p, false) + ": ";
        if (p.name.empty()) throw CaseError(where + "the name is empty" + line_note(line));
        if (!names.insert(p.name).second)
          throw CaseError(where + "duplicate probe name " + quote(p.name) + line_note(line));
        if (p.at.empty()) throw CaseError(where + "'at' is empty" + line_note(line));
        if (p.at.size() != probes.front().at.size())
          throw CaseError(where + "'at' has " + std::to_string(p.at.size()) + " coordinates but probe " +
                          quote(probes.front().name) + " has " + std::to_string(probes.front().at.size()) +
                          line_note(line));
        if (p.normal.empty()) continue;
        if (p.normal.size() != p.at.size())
          throw CaseError(where + "'normal' and 'at' differ in length" + line_note(line));
        double norm2 = 0;
        for (const double n : p.normal) norm2 += n * n;
        const double norm = std::sqrt(norm2);
        if (!(norm > 0) || !std::isfinite(norm))
          throw CaseError(where + "'normal' must be a non-zero vector" + line_note(line));
        // Leave unit vectors bit-identical so that to_toml() round-trips exactly.
        if (std::abs(norm - 1) > 1e-12)
          for (double& n : p.normal) n /= norm;
      }
      break;
    }
    case ParamType::boolean:
    case ParamType::string: break;
  }
  values_[s.key] = std::move(value);
  set_[s.key] = true;  // declare() resets this for the default
  origin_[s.key] = origin + line_note(line);
}

std::string ParameterSet::origin_of(const std::string& key) const {
  spec(key);
  return set_.at(key) ? origin_.at(key) : "the default";
}

std::string ParameterSet::with_origins(const std::string& message) const {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  std::string notes;
  for (const auto& s : specs_) {
    bool named = false;
    for (std::size_t at = message.find(s.key); at != std::string::npos && !named; at = message.find(s.key, at + 1)) {
      const std::size_t end = at + s.key.size();
      named = (at == 0 || !word(message[at - 1])) && (end == message.size() || !word(message[end]) ||
                                                       (message[end] == '.' && (end + 1 == message.size() || !word(message[end + 1]))));
    }
    if (named) notes += (notes.empty() ? "" : "; ") + s.key + ": " + origin_of(s.key);
  }
  return notes.empty() ? message : message + " [" + notes + "]";
}

std::string ParameterSet::suggestion(const std::string& unknown) const {
  const ParamSpec* best = nullptr;
  std::size_t best_distance = 3;
  for (const ParamSpec& s : specs_) {
    const std::size_t d = edit_distance(unknown, s.key);
    if (d < best_distance) best_distance = d, best = &s;
  }
  // A key written outside (or inside) its table: `density` for `body.density`.
  if (!best) {
    for (const ParamSpec& s : specs_)
      if (key_leaf(s.key) == key_leaf(unknown)) {
        best = &s;
        break;
      }
  }
  return best ? "; did you mean '" + best->key + "'?" : "";
}

void ParameterSet::load_document(const std::string& text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(text);
  } catch (const toml::parse_error& e) {
    throw CaseError(origin + ": TOML syntax error at line " + std::to_string(e.source().begin.line) +
                    ", column " + std::to_string(e.source().begin.column) + ": " +
                    std::string(e.description()));
  }

  struct Entry {
    std::string path;
    const toml::node* node;
    std::size_t line, column;
    bool known;
  };
  std::vector<Entry> entries;
  const auto has_children = [this](const std::string& path) {
    const auto it = index_.lower_bound(path + ".");
    return it != index_.end() && it->first.starts_with(path + ".");
  };
  // A declared path is a value even when it is written as a table; otherwise tables are walked
  // so that an unknown key is reported by its full dotted path.
  const auto walk = [&](const auto& self, const toml::table& table, const std::string& prefix) -> void {
    for (const auto& [k, node] : table) {
      const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const auto& src = k.source().begin.line ? k.source() : node.source();
      const bool known = index_.count(path) > 0;
      if (!known && node.is_table() && (!node.as_table()->empty() || has_children(path))) {
        self(self, *node.as_table(), path);
      } else {
        entries.push_back({path, &node, src.begin.line, src.begin.column, known});
      }
    }
  };
  walk(walk, root, "");
  // toml::table is ordered by key; report problems in the order they appear in the document.
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });

  // All or nothing: a failing document leaves the earlier values in place.
  const auto saved_values = values_;
  const auto saved_set = set_;
  try {
    for (const Entry& e : entries) {
      if (!e.known)
        throw CaseError("unknown key '" + e.path + "' (value " + node_text(*e.node) + ") in " + origin +
                        line_note(e.line) + suggestion(e.path));
      const ParamSpec& s = spec(e.path);
      const Place at{origin, e.line};
      set_value(s, convert(s, *e.node, at), origin, e.line);
    }
  } catch (...) {
    values_ = saved_values;
    set_ = saved_set;
    throw;
  }
}

void ParameterSet::load_string(const std::string& toml_text, const std::string& origin) {
  load_document(toml_text, origin);
}

void ParameterSet::load_file(const std::filesystem::path& file) {
  std::error_code ec;
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file, ec))
    throw CaseError("cannot open case file '" + file.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CaseError("cannot read case file '" + file.string() + "'");
  // A file with nothing but blanks and comments is valid TOML, but a case file given on purpose
  // sets something: an empty one is a file cut short or the wrong file, not a request for the
  // defaults (which running without a case file gives).
  std::istringstream lines(text.str());
  bool sets_something = false;
  for (std::string line; !sets_something && std::getline(lines, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    sets_something = first != std::string::npos && line[first] != '#';
  }
  if (!sets_something)
    throw CaseError("case file '" + file.string() +
                    "' is empty (it sets no key); run without a case file for the case's embedded default");
  load_document(text.str(), "case file '" + file.string() + "'");
}

void ParameterSet::set_override(const std::string& assignment) {
  const std::string origin = "--set";
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw CaseError(origin + " " + quote(assignment) + ": expected key=value");
  const std::string key = trim(assignment.substr(0, eq));
  const std::string raw = trim(assignment.substr(eq + 1));
  if (!index_.count(key))
    throw CaseError("unknown key '" + key + "' (value " + raw + ") in " + origin + suggestion(key));
  const ParamSpec& s = spec(key);
  const bool textual = s.type == ParamType::string || s.type == ParamType::choice;

  std::optional<toml::table> doc;
  std::string toml_problem;
  try {
    doc = toml::parse("v = " + raw);
    // A value with a newline could smuggle in further keys.
    if (doc->size() != 1 || !doc->contains("v")) toml_problem = "more than one value", doc.reset();
  } catch (const toml::parse_error& e) {
    toml_problem = std::string(e.description());
  }
  // Bare words are not TOML, but `--set kernel=wendland_c2` is what people type.
  if (textual && (!doc || !(*doc)["v"].is_string())) {
    set_value(s, raw, origin);
    return;
  }
  if (!doc)
    throw CaseError(origin + ": key '" + key + "' = " + raw + " is not a valid value (expected " +
                    expected_text(s) + "): " + toml_problem);
  set_value(s, convert(s, *doc->get("v"), Place{origin, 0}), origin);
}

// Accessors ----------------------------------------------------------------------------------------

const ParamSpec& ParameterSet::spec(const std::string& key) const {
  const auto it = index_.find(key);
  if (it == index_.end()) throw std::logic_error("parameter '" + key + "' is not declared");
  return specs_[it->second];
}

namespace {
void require_type(const ParamSpec& s, ParamType a, ParamType b, const char* accessor) {
  if (s.type != a && s.type != b)
    throw std::logic_error("parameter '" + s.key + "' is a " + type_name(s.type) + ", read with " + accessor +
                           "()");
}
}  // namespace

double ParameterSet::real(const std::string& key) const {
  require_type(spec(key), ParamType::real, ParamType::real, "real");
  return std::get<double>(values_.at(key));
}

long long ParameterSet::integer(const std::string& key) const {
  require_type(spec(key), ParamType::integer, ParamType::integer, "integer");
  return std::get<long long>(values_.at(key));
}

bool ParameterSet::boolean(const std::string& key) const {
  require_type(spec(key), ParamType::boolean, ParamType::boolean, "boolean");
  return std::get<bool>(values_.at(key));
}

const std::string& ParameterSet::string(const std::string& key) const {
  require_type(spec(key), ParamType::string, ParamType::choice, "string");
  return std::get<std::string>(values_.at(key));
}

const std::vector<double>& ParameterSet::vector(const std::string& key) const {
  require_type(spec(key), ParamType::vector, ParamType::vector, "vector");
  return std::get<std::vector<double>>(values_.at(key));
}

const std::vector<Probe>& ParameterSet::probes(const std::string& key) const {
  require_type(spec(key), ParamType::probes, ParamType::probes, "probes");
  return std::get<std::vector<Probe>>(values_.at(key));
}

bool ParameterSet::is_set(const std::string& key) const {
  spec(key);
  return set_.at(key);
}

void ParameterSet::derive_default(const std::string& key, ParamValue value) {
  const ParamSpec& s = spec(key);
  if (set_.at(key)) return;
  set_value(s, std::move(value), "default of '" + key + "'");
  set_[key] = false;
}

// Documents ----------------------------------------------------------------------------------------

std::string ParameterSet::help() const {
  std::ostringstream os;
  for (const ParamSpec& s : specs_) {
    std::string type = type_name(s.type);
    if (s.type == ParamType::vector && s.vector_size) type += "[" + std::to_string(s.vector_size) + "]";
    std::string def;
    if (s.type == ParamType::choice) {
      def = std::get<std::string>(s.default_value);
    } else if (s.type == ParamType::probes) {
      std::vector<std::string> names;
      for (const Probe& p : std::get<std::vector<Probe>>(s.default_value)) names.push_back(p.name);
      def = names.empty() ? "none" : join(names, ", ");
    } else {
      def = format_value(s.default_value, false);
    }
    os << "  " << s.key << " (" << type << ", default: " << def;
    if (!s.unit.empty()) os << ", unit: " << s.unit;
    if (const std::string r = range_text(s); !r.empty()) os << ", range " << r;
    if (s.type == ParamType::choice) os << ", choices: " << join(s.choices, "|");
    os << ")\n";
    std::istringstream lines(s.description);
    for (std::string line; std::getline(lines, line);) os << "      " << line << "\n";
  }
  return os.str();
}

std::string ParameterSet::to_toml() const {
  // Top-level keys must precede every [table]; the other tables follow in declaration order.
  std::vector<std::string> tables{""};
  for (const ParamSpec& s : specs_)
    if (std::find(tables.begin(), tables.end(), key_prefix(s.key)) == tables.end())
      tables.push_back(key_prefix(s.key));

  std::ostringstream os;
  os << "# Case parameters (every key, effective values).\n";
  for (const std::string& table : tables) {
    if (!table.empty()) os << "\n[" << table << "]\n";
    for (const ParamSpec& s : specs_) {
      if (key_prefix(s.key) != table) continue;
      std::istringstream lines(s.description.empty() ? s.key : s.description);
      std::string line;
      for (bool first = true; std::getline(lines, line); first = false)
        os << "# " << line << (first && !s.unit.empty() ? " [" + s.unit + "]" : "") << "\n";
      const ParamValue& v = values_.at(s.key);
      os << key_leaf(s.key) << " = ";
      const auto* probes = std::get_if<std::vector<Probe>>(&v);
      if (probes && !probes->empty()) {
        os << "[\n";
        for (const Probe& p : *probes) os << "  " << format_probe(p, true) << ",\n";
        os << "]\n";
      } else {
        os << format_value(v, true) << "\n";
      }
    }
  }
  return os.str();
}

}  // namespace sph::app
