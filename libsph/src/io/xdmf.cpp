#include <sph/io/atomic_file.hpp>
#include <sph/io/xdmf.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace sph::io {

namespace fs = std::filesystem;

namespace {

struct Field {
  const char* name;
  const char* attribute_type;
  const char* number_type;
  int precision;
  bool vector;
};

// What write_snapshot stores besides the geometry, in its on-disk types.
constexpr std::array<Field, 7> standard_fields{{
    {"velocity", "Vector", "Float", 8, true},
    {"density", "Scalar", "Float", 8, false},
    {"pressure", "Scalar", "Float", 8, false},
    {"mass", "Scalar", "Float", 8, false},
    {"kind", "Scalar", "UChar", 1, false},
    {"body", "Scalar", "Int", 4, false},
    {"id", "Scalar", "UInt", 4, false},
}};

bool is_standard(const std::string& name) {
  return name == "position" || std::any_of(standard_fields.begin(), standard_fields.end(),
                                           [&](const Field& f) { return name == f.name; });
}

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string unescape(const std::string& s) {
  static const std::array<std::pair<const char*, char>, 5> entities{
      {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}}};
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    bool replaced = false;
    if (s[i] == '&') {
      for (const auto& [entity, c] : entities) {
        if (s.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
          out += c;
          i += std::char_traits<char>::length(entity);
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += s[i++];
  }
  return out;
}

// Shortest text that reads back to the same double, so load() restores times exactly.
std::string number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

void data_item(std::string& out, const std::string& dims, const char* number_type, int precision,
               const std::string& file, const std::string& dataset) {
  out += "          <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type +
         "\" Precision=\"" + std::to_string(precision) + "\" Format=\"HDF\">" + escape(file) +
         ":/" + escape(dataset) + "</DataItem>\n";
}

class Parser {
 public:
  explicit Parser(const fs::path& file) : file_(file) {}

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw std::runtime_error("XdmfSeries::load " + file_.string() + ":" + std::to_string(line) +
                             ": " + what);
  }

  // Value of XML attribute `key` on this line, if present.
  static std::optional<std::string> attribute(const std::string& line, const std::string& key) {
    const std::string open = " " + key + "=\"";
    const std::size_t start = line.find(open);
    if (start == std::string::npos) return std::nullopt;
    const std::size_t begin = start + open.size();
    const std::size_t end = line.find('"', begin);
    if (end == std::string::npos) return std::nullopt;
    return unescape(line.substr(begin, end - begin));
  }

  std::string required(std::size_t line_no, const std::string& line, const std::string& key) const {
    auto value = attribute(line, key);
    if (!value) fail(line_no, "missing " + key + "=\"...\"");
    return *value;
  }

  template <class T>
  T parse(std::size_t line_no, const std::string& text) const {
    T value{};
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size())
      fail(line_no, "not a number: '" + text + "'");
    return value;
  }

 private:
  const fs::path& file_;
};

}  // namespace

XdmfSeries::XdmfSeries(fs::path xdmf_file, int dimension)
    : xdmf_file_(std::move(xdmf_file)), dimension_(dimension) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("XdmfSeries: dimension must be 2 or 3, not " +
                                std::to_string(dimension));
}

void XdmfSeries::add(const std::string& snapshot_file_relative_to_xdmf, double time,
                     std::size_t particle_count, const std::vector<std::string>& extra_fields) {
  for (const std::string& name : extra_fields)
    if (name.empty() || is_standard(name))
      throw std::invalid_argument("XdmfSeries::add: bad extra field name '" + name + "'");
  entries_.push_back({snapshot_file_relative_to_xdmf, time, particle_count, extra_fields});
  write();
}

void XdmfSeries::truncate_after(double time) {
  std::erase_if(entries_, [&](const Entry& e) { return e.time > time + 1e-12; });
}

void XdmfSeries::write() const {
  std::string out;
  out += "<?xml version=\"1.0\" ?>\n";
  out += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  out += "<Xdmf Version=\"2.0\">\n";
  out += "  <Domain>\n";
  out += "    <Information Name=\"dimension\" Value=\"" + std::to_string(dimension_) + "\"/>\n";
  out += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    const std::string n = std::to_string(e.particle_count);
    out += "      <Grid Name=\"snapshot_" + std::to_string(i) + "\" GridType=\"Uniform\">\n";
    out += "        <Time Value=\"" + number(e.time) + "\"/>\n";
    out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
           "\" NodesPerElement=\"1\"/>\n";
    out += "        <Geometry GeometryType=\"XYZ\">\n";
    data_item(out, n + " 3", "Float", 8, e.file, "position");
    out += "        </Geometry>\n";
    const auto attribute = [&](const std::string& name, const char* type, const char* number_type,
                               int precision, bool vector) {
      out += "        <Attribute Name=\"" + escape(name) + "\" AttributeType=\"" + type +
             "\" Center=\"Node\">\n";
      data_item(out, vector ? n + " 3" : n, number_type, precision, e.file, name);
      out += "        </Attribute>\n";
    };
    for (const Field& f : standard_fields)
      attribute(f.name, f.attribute_type, f.number_type, f.precision, f.vector);
    for (const std::string& name : e.extra_fields) attribute(name, "Scalar", "Float", 8, false);
    out += "      </Grid>\n";
  }
  out += "    </Grid>\n";
  out += "  </Domain>\n";
  out += "</Xdmf>\n";
  write_text_atomically(xdmf_file_, out);
}

// Line-oriented: it reads the layout write() produces, one element per line.
XdmfSeries XdmfSeries::load(const fs::path& xdmf_file) {
  const Parser p(xdmf_file);
  std::ifstream in(xdmf_file);
  if (!in) p.fail(0, "cannot open");

  bool header = false;
  std::optional<int> dimension;
  std::vector<Entry> entries;
  std::optional<Entry> current;
  bool has_time = false, has_topology = false, in_geometry = false;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find("<Xdmf ") != std::string::npos) {
      header = true;
    } else if (line.find("<Information ") != std::string::npos &&
               Parser::attribute(line, "Name") == "dimension") {
      dimension = p.parse<int>(line_no, p.required(line_no, line, "Value"));
    } else if (line.find("<Grid ") != std::string::npos &&
               Parser::attribute(line, "GridType") == "Uniform") {
      if (current) p.fail(line_no, "nested snapshot grid");
      current = Entry{};
      has_time = has_topology = in_geometry = false;
    } else if (!current) {
      continue;
    } else if (line.find("<Time ") != std::string::npos) {
      current->time = p.parse<double>(line_no, p.required(line_no, line, "Value"));
      has_time = true;
    } else if (line.find("<Topology ") != std::string::npos) {
      current->particle_count =
          p.parse<std::size_t>(line_no, p.required(line_no, line, "NumberOfElements"));
      has_topology = true;
    } else if (line.find("<Geometry ") != std::string::npos) {
      in_geometry = true;
    } else if (line.find("</Geometry>") != std::string::npos) {
      in_geometry = false;
    } else if (in_geometry && line.find("<DataItem ") != std::string::npos) {
      const std::string suffix = ":/position</DataItem>";
      const std::size_t begin = line.find('>');
      const std::size_t end = line.rfind(suffix);
      if (begin == std::string::npos || end == std::string::npos || end < begin + 1)
        p.fail(line_no, "geometry does not reference <file>:/position");
      current->file = unescape(line.substr(begin + 1, end - begin - 1));
    } else if (line.find("<Attribute ") != std::string::npos) {
      const std::string name = p.required(line_no, line, "Name");
      if (!is_standard(name)) current->extra_fields.push_back(name);
    } else if (line.find("</Grid>") != std::string::npos) {
      if (!has_time || !has_topology || current->file.empty())
        p.fail(line_no, "snapshot grid lacks a time, topology or geometry file");
      entries.push_back(std::move(*current));
      current.reset();
    }
  }
  if (in.bad()) p.fail(line_no, "read error");
  if (!header) p.fail(line_no, "not an XDMF file");
  if (current) p.fail(line_no, "unterminated snapshot grid (truncated file?)");
  if (!dimension) p.fail(line_no, "no <Information Name=\"dimension\">");
  if (*dimension != 2 && *dimension != 3)
    p.fail(line_no, "dimension " + std::to_string(*dimension));

  XdmfSeries series(xdmf_file, *dimension);
  series.entries_ = std::move(entries);
  return series;
}

}  // namespace sph::io
