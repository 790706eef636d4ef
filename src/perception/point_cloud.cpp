#include "llmbt/perception/point_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "../common/read_file.hpp"
#include "../common/text.hpp"
#include "llmbt/error.hpp"

namespace llmbt::perception {
namespace {

// Splits text into its lines (without the line end) and tells where the bytes after line n
// begin, for the binary payload that follows a text header.
class Lines {
 public:
  explicit Lines(const std::string& bytes) : bytes_(bytes) {}
  // The next line, nullopt at the end. `number()` is its 1-based line number.
  bool next(std::string& line) {
    if (pos_ >= bytes_.size()) return false;
    const std::size_t end = bytes_.find('\n', pos_);
    const std::size_t stop = end == std::string::npos ? bytes_.size() : end;
    line.assign(bytes_, pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos_ = end == std::string::npos ? bytes_.size() : end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  std::size_t offset() const { return pos_; }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double number(const std::string& word, const std::string& source, int line) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || end != word.c_str() + word.size())
    throw InputError(source, line, "not a number: '" + word + "'");
  return v;
}

constexpr std::uint64_t kMostCount = 1'000'000'000;  // points, vertices, WIDTH, COUNT

std::uint64_t count(const std::string& word, const std::string& source, int line,
                    const std::string& what) {
  const double v = number(word, source, line);
  if (v < 0 || v != std::floor(v))
    throw InputError(source, line, what + " must be a whole number, not '" + word + "'");
  if (v > kMostCount)
    throw InputError(source, line,
                     what + " " + word.substr(0, 24) + " is more than this reader takes (" +
                         std::to_string(kMostCount) + "); downsample the cloud first");
  return static_cast<std::uint64_t>(v);
}

// Binary records of `record` bytes: a header that claims more than the file holds is refused
// before the cloud is allocated for it. (Ascii points are read one by one, each with its line.)
void check_room(std::uint64_t points, std::size_t record, std::size_t bytes_left,
                const std::string& source, int line, const std::string& what) {
  if (points > bytes_left / record)
    throw InputError(source, line,
                     "the binary data holds " + std::to_string(bytes_left / record) + " of " +
                         std::to_string(points) + " " + what);
}

// One scalar field of a record: where it is and how to read it.
struct Field {
  std::string name;
  char type = 'F';  // F float, U unsigned, I signed
  int size = 4;     // bytes
  int count = 1;
  std::size_t offset = 0;  // in a binary record
  std::size_t column = 0;  // in an ascii line
};

double read_binary(const char* p, const Field& f) {
  auto get = [p]<typename T>(T) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  switch (f.type) {
    case 'F':
      return f.size == 8 ? get(double{}) : get(float{});
    case 'U':
      return f.size == 1   ? get(std::uint8_t{})
             : f.size == 2 ? get(std::uint16_t{})
             : f.size == 4 ? get(std::uint32_t{})
                           : get(std::uint64_t{});
    default:
      return f.size == 1   ? get(std::int8_t{})
             : f.size == 2 ? get(std::int16_t{})
             : f.size == 4 ? get(std::int32_t{})
                           : get(std::int64_t{});
  }
}

// PCL packs a color into the 32 bits of a float or uint32 field: 0x00RRGGBB (alpha on top).
void unpack_rgb(std::uint32_t packed, Point& p) {
  p.r = static_cast<std::uint8_t>(packed >> 16);
  p.g = static_cast<std::uint8_t>(packed >> 8);
  p.b = static_cast<std::uint8_t>(packed);
}

// A coordinate as the cloud stores it: one beyond float's range is no point (NaN), as a
// missing return is.
float coordinate(double v) {
  return std::isfinite(v) && std::abs(v) <= std::numeric_limits<float>::max()
             ? static_cast<float>(v)
             : std::numeric_limits<float>::quiet_NaN();
}

std::uint8_t to_byte(double v, bool unit_range) {
  if (unit_range) v *= 255.0;
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

const Field* find(const std::vector<Field>& fields, std::string_view name) {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

void require_xyz(const std::vector<Field>& fields, const std::string& source, int line) {
  for (const char* axis : {"x", "y", "z"}) {
    const Field* f = find(fields, axis);
    if (!f) throw InputError(source, line, std::string("the cloud has no field '") + axis + "'");
    if (f->type != 'F' || f->count != 1)
      throw InputError(source, line, std::string("field '") + axis + "' must be one float");
  }
}

bool has_extension(const std::string& path, std::string_view ext) {
  return path.size() >= ext.size() && detail::lower(path.substr(path.size() - ext.size())) == ext;
}

}  // namespace

std::size_t PointCloud::valid_points() const {
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const Point& p) { return p.valid(); }));
}

// --- PCD ----------------------------------------------------------------------------------------

namespace {

// What a PCD header says: the fields (laid out), the cloud's size and pose, the data form.
struct PcdHeader {
  std::vector<Field> fields;
  PointCloud cloud;  // width, height, origin, orientation; no points yet
  std::uint64_t points = 0;
  std::string data;  // "ascii" or "binary"
  int fields_line = 0;
  std::size_t record = 0;   // binary: bytes a point
  std::size_t columns = 0;  // ascii: values a point
};

// SIZE, TYPE or COUNT: one value for each field.
void read_field_line(const std::string& key, const std::vector<std::string>& w,
                     std::vector<Field>& fields, const std::string& source, int n) {
  if (fields.empty()) throw InputError(source, n, key + " before FIELDS");
  if (w.size() - 1 != fields.size())
    throw InputError(source, n,
                     key + " has " + std::to_string(w.size() - 1) + " values, the FIELDS " +
                         std::to_string(fields.size()));
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (key == "TYPE") {
      if (w[i + 1] != "F" && w[i + 1] != "U" && w[i + 1] != "I")
        throw InputError(source, n, "unknown TYPE '" + w[i + 1] + "' (F, U or I)");
      fields[i].type = w[i + 1][0];
      continue;
    }
    const auto v = static_cast<int>(count(w[i + 1], source, n, key));
    if (key == "SIZE" && v != 1 && v != 2 && v != 4 && v != 8)
      throw InputError(source, n, "SIZE must be 1, 2, 4 or 8, not " + w[i + 1]);
    if (key == "COUNT" && v < 1) throw InputError(source, n, "COUNT must be at least 1");
    (key == "SIZE" ? fields[i].size : fields[i].count) = v;
  }
}

// One header line; returns false for a key no PCD file has.
bool read_header_line(const std::vector<std::string>& w, PcdHeader& h, bool& has_width,
                      bool& has_points, const std::string& source, int n) {
  const std::string& key = w[0];
  auto one_value = [&] {
    if (w.size() != 2)
      throw InputError(source, n,
                       key + " has " + std::to_string(w.size() - 1) + " values, the FIELDS 1");
  };
  if (key == "VERSION") return true;
  if (key == "FIELDS") {
    h.fields_line = n;
    for (std::size_t i = 1; i < w.size(); ++i) h.fields.push_back({w[i]});
    if (h.fields.empty()) throw InputError(source, n, "FIELDS names no field");
  } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
    read_field_line(key, w, h.fields, source, n);
  } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
    one_value();
    const std::uint64_t v = count(w[1], source, n, key);
    if (key == "WIDTH") h.cloud.width = static_cast<std::uint32_t>(v), has_width = true;
    if (key == "HEIGHT") h.cloud.height = static_cast<std::uint32_t>(v);
    if (key == "POINTS") h.points = v, has_points = true;
  } else if (key == "VIEWPOINT") {
    if (w.size() != 8)
      throw InputError(source, n, "VIEWPOINT needs 7 values: tx ty tz qw qx qy qz");
    h.cloud.origin = {number(w[1], source, n), number(w[2], source, n), number(w[3], source, n)};
    for (int i = 0; i < 4; ++i) h.cloud.orientation[i] = number(w[4 + i], source, n);
  } else if (key == "DATA") {
    one_value();
    h.data = w[1];
    if (h.data != "ascii" && h.data != "binary")
      throw InputError(
          source, n,
          "DATA " + h.data +
              " is not read (ascii or binary; convert with pcl_convert_pcd_ascii_binary)");
  } else {
    return false;
  }
  return true;
}

// The header, up to its DATA line, checked and laid out.
PcdHeader read_pcd_header(Lines& lines, const std::string& source) {
  PcdHeader h;
  bool has_points = false, has_width = false;
  std::string line;
  while (h.data.empty() && lines.next(line)) {
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    if (!read_header_line(w, h, has_width, has_points, source, lines.number()))
      throw InputError(source, lines.number(), "unknown PCD header line '" + w[0] + "'");
  }
  if (h.data.empty()) throw InputError(source, lines.number(), "not a PCD file: no DATA line");
  if (h.fields.empty()) throw InputError(source, lines.number(), "the header has no FIELDS");
  if (!has_width) throw InputError(source, lines.number(), "the header has no WIDTH");
  const std::uint64_t cells = std::uint64_t{h.cloud.width} * h.cloud.height;
  if (!has_points) h.points = cells;
  if (h.points != cells)
    throw InputError(source, lines.number(),
                     "POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT");
  require_xyz(h.fields, source, h.fields_line);
  for (Field& f : h.fields) {
    // Read as a float, a 1- or 2-byte F field would run past its record.
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      throw InputError(source, h.fields_line,
                       "field '" + f.name + "' is TYPE F of SIZE " + std::to_string(f.size) +
                           " (a float is 4 or 8 bytes)");
    f.offset = h.record;
    f.column = h.columns;
    h.record += static_cast<std::size_t>(f.size) * f.count;
    h.columns += static_cast<std::size_t>(f.count);
  }
  return h;
}

// The x, y, z and color fields of a point, found once.
struct PointFields {
  const Field *x, *y, *z, *rgb;
};

PointFields point_fields(const PcdHeader& h, const std::string& source) {
  PointFields f{find(h.fields, "x"), find(h.fields, "y"), find(h.fields, "z"),
                find(h.fields, "rgb")};
  if (!f.rgb) f.rgb = find(h.fields, "rgba");
  if (f.rgb && (f.rgb->size != 4 || f.rgb->count != 1))
    throw InputError(source, h.fields_line, "field '" + f.rgb->name + "' must be 4 bytes");
  return f;
}

void read_binary_points(const std::string& bytes, std::size_t begin, PcdHeader& h,
                        const PointFields& f, const std::string& source, int line) {
  check_room(h.points, h.record, bytes.size() - begin, source, line, "points");
  h.cloud.points.resize(h.points);
  for (std::size_t i = 0; i < h.points; ++i) {
    const char* r = bytes.data() + begin + i * h.record;
    Point& p = h.cloud.points[i];
    p.x = coordinate(read_binary(r + f.x->offset, *f.x));
    p.y = coordinate(read_binary(r + f.y->offset, *f.y));
    p.z = coordinate(read_binary(r + f.z->offset, *f.z));
    if (f.rgb) {
      std::uint32_t packed;
      std::memcpy(&packed, r + f.rgb->offset, 4);
      unpack_rgb(packed, p);
    }
  }
}

// An ascii rgb value: the float (F) or integer (U) whose bits hold the packed color.
std::uint32_t packed_color(double c, const Field& rgb, const std::string& source, int line) {
  const bool fits = rgb.type == 'F' ? std::isnan(c) || std::isfinite(coordinate(c))
                                    : c >= 0 && c <= 4294967295.0 && c == std::floor(c);
  if (!fits)
    throw InputError(source, line,
                     "the " + rgb.name + " value is no packed color (" +
                         (rgb.type == 'F' ? "a float" : "0 to 4294967295") + ")");
  if (rgb.type != 'F') return static_cast<std::uint32_t>(c);
  std::uint32_t packed;
  const auto as_float = static_cast<float>(c);
  std::memcpy(&packed, &as_float, 4);
  return packed;
}

void read_ascii_points(Lines& lines, PcdHeader& h, const PointFields& f,
                       const std::string& source) {
  std::string line;
  for (std::size_t i = 0; i < h.points; ++i) {
    if (!lines.next(line))
      throw InputError(source, lines.number(),
                       "the data ends after " + std::to_string(i) + " of " +
                           std::to_string(h.points) + " points");
    const std::vector<std::string> v = words(line);
    if (v.size() != h.columns)
      throw InputError(source, lines.number(),
                       "a point has " + std::to_string(v.size()) + " values, the FIELDS " +
                           std::to_string(h.columns));
    auto value = [&](const Field& field) {
      const std::string& s = v[field.column];
      if (s == "nan" || s == "NaN") return std::numeric_limits<double>::quiet_NaN();
      return number(s, source, lines.number());
    };
    Point& p = h.cloud.points.emplace_back();
    p.x = coordinate(value(*f.x));
    p.y = coordinate(value(*f.y));
    p.z = coordinate(value(*f.z));
    if (f.rgb) unpack_rgb(packed_color(value(*f.rgb), *f.rgb, source, lines.number()), p);
  }
}

}  // namespace

PointCloud parse_pcd(const std::string& bytes, const std::string& source) {
  Lines lines(bytes);
  PcdHeader h = read_pcd_header(lines, source);
  const PointFields f = point_fields(h, source);
  if (h.data == "binary")
    read_binary_points(bytes, lines.offset(), h, f, source, lines.number());
  else
    read_ascii_points(lines, h, f, source);
  return std::move(h.cloud);
}

std::string format_pcd(const PointCloud& cloud) {
  std::ostringstream out;
  out.precision(9);
  const double* q = cloud.orientation;
  out << "# .PCD v0.7 - Point Cloud Data file format (written by llmbt)\nVERSION 0.7\n"
      << "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
      << "WIDTH " << cloud.width << "\nHEIGHT " << cloud.height << "\nVIEWPOINT " << cloud.origin.x
      << ' ' << cloud.origin.y << ' ' << cloud.origin.z << ' ' << q[0] << ' ' << q[1] << ' ' << q[2]
      << ' ' << q[3] << "\nPOINTS " << cloud.points.size() << "\nDATA binary\n";
  std::string bytes = out.str();
  for (const Point& p : cloud.points) {
    const std::uint32_t packed = (std::uint32_t{p.r} << 16) | (std::uint32_t{p.g} << 8) | p.b;
    char record[16];
    std::memcpy(record, &p.x, 4);
    std::memcpy(record + 4, &p.y, 4);
    std::memcpy(record + 8, &p.z, 4);
    std::memcpy(record + 12, &packed, 4);
    bytes.append(record, sizeof record);
  }
  return bytes;
}

// --- PLY ----------------------------------------------------------------------------------------

namespace {

// What a PLY header says about its vertices.
struct PlyHeader {
  std::string format;         // "ascii" or "binary_little_endian"
  std::vector<Field> fields;  // the vertex element's properties, laid out
  std::uint64_t vertices = 0;
  bool element_before_vertex = false;
  int end = 0;             // the line of end_header
  std::size_t record = 0;  // binary: bytes a vertex
};

// A `property TYPE NAME` line of the vertex element.
Field property_field(const std::vector<std::string>& w, const std::string& source, int n) {
  if (w.size() >= 2 && w[1] == "list")
    throw InputError(source, n, "a list property of the vertex element is not read");
  if (w.size() != 3) throw InputError(source, n, "property needs a type and a name");
  static const std::vector<std::pair<std::string, std::pair<char, int>>> types{
      {"char", {'I', 1}},  {"int8", {'I', 1}},    {"uchar", {'U', 1}},  {"uint8", {'U', 1}},
      {"short", {'I', 2}}, {"int16", {'I', 2}},   {"ushort", {'U', 2}}, {"uint16", {'U', 2}},
      {"int", {'I', 4}},   {"int32", {'I', 4}},   {"uint", {'U', 4}},   {"uint32", {'U', 4}},
      {"float", {'F', 4}}, {"float32", {'F', 4}}, {"double", {'F', 8}}, {"float64", {'F', 8}}};
  auto t = std::find_if(types.begin(), types.end(), [&](const auto& e) { return e.first == w[1]; });
  if (t == types.end()) throw InputError(source, n, "unknown property type '" + w[1] + "'");
  return {w[2], t->second.first, t->second.second};
}

// The header after its `ply` line, up to end_header, checked and laid out.
PlyHeader read_ply_header(Lines& lines, const std::string& source) {
  PlyHeader h;
  bool in_vertex = false, seen_vertex = false;
  std::string line;
  while (!h.end && lines.next(line)) {
    const std::vector<std::string> w = words(line);
    const int n = lines.number();
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      h.end = n;
    } else if (w[0] == "format") {
      if (w.size() < 2) throw InputError(source, n, "format names no encoding");
      h.format = w[1];
      if (h.format != "ascii" && h.format != "binary_little_endian")
        throw InputError(source, n,
                         "format " + h.format + " is not read (ascii or binary_little_endian)");
    } else if (w[0] == "element") {
      if (w.size() != 3) throw InputError(source, n, "element needs a name and a count");
      in_vertex = w[1] == "vertex";
      if (in_vertex) h.vertices = count(w[2], source, n, "the vertex count");
      if (!in_vertex && !seen_vertex) h.element_before_vertex = true;
      seen_vertex = seen_vertex || in_vertex;
    } else if (w[0] == "property") {
      if (in_vertex) h.fields.push_back(property_field(w, source, n));
    } else {
      throw InputError(source, n, "unknown PLY header line '" + w[0] + "'");
    }
  }
  if (!h.end) throw InputError(source, lines.number(), "the PLY header has no end_header");
  if (h.format.empty()) throw InputError(source, h.end, "the PLY header has no format line");
  if (!seen_vertex) throw InputError(source, h.end, "the PLY file has no vertex element");
  if (h.element_before_vertex && h.format != "ascii")
    throw InputError(source, h.end, "the vertex element must come first in a binary PLY");
  require_xyz(h.fields, source, h.end);
  std::size_t column = 0;
  for (Field& f : h.fields) {
    f.offset = h.record;
    f.column = column++;
    h.record += static_cast<std::size_t>(f.size);
  }
  return h;
}

// Sets a point from a vertex whose values `value(field)` gives.
class VertexReader {
 public:
  explicit VertexReader(const std::vector<Field>& fields)
      : x_(find(fields, "x")),
        y_(find(fields, "y")),
        z_(find(fields, "z")),
        color_{find(fields, "red"), find(fields, "green"), find(fields, "blue")} {}

  template <typename Value>
  void set(Point& p, Value&& value) const {
    p.x = coordinate(value(*x_));
    p.y = coordinate(value(*y_));
    p.z = coordinate(value(*z_));
    if (!color_[0] || !color_[1] || !color_[2]) return;
    std::uint8_t* out[3] = {&p.r, &p.g, &p.b};
    for (int c = 0; c < 3; ++c) *out[c] = to_byte(value(*color_[c]), color_[c]->type == 'F');
  }

 private:
  const Field *x_, *y_, *z_;
  const Field* color_[3];
};

void read_ascii_vertices(Lines& lines, const PlyHeader& h, PointCloud& cloud,
                         const std::string& source) {
  if (h.element_before_vertex)
    throw InputError(source, h.end, "the vertex element must come first in this reader");
  const VertexReader reader(h.fields);
  std::string line;
  for (std::size_t i = 0; i < h.vertices; ++i) {
    if (!lines.next(line))
      throw InputError(source, lines.number(),
                       "the data ends after " + std::to_string(i) + " of " +
                           std::to_string(h.vertices) + " vertices");
    const std::vector<std::string> v = words(line);
    if (v.size() != h.fields.size())
      throw InputError(source, lines.number(),
                       "a vertex has " + std::to_string(v.size()) + " values, the header " +
                           std::to_string(h.fields.size()));
    const int n = lines.number();
    reader.set(cloud.points.emplace_back(),
               [&](const Field& f) { return number(v[f.column], source, n); });
  }
}

}  // namespace

PointCloud parse_ply(const std::string& bytes, const std::string& source) {
  Lines lines(bytes);
  std::string line;
  if (!lines.next(line) || detail::trim(line) != "ply")
    throw InputError(source, 1, "not a PLY file: it does not begin with 'ply'");
  const PlyHeader h = read_ply_header(lines, source);
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(h.vertices);
  if (h.format != "binary_little_endian") {
    read_ascii_vertices(lines, h, cloud, source);
    return cloud;
  }
  const std::size_t begin = lines.offset();
  check_room(h.vertices, h.record, bytes.size() - begin, source, h.end, "vertices");
  cloud.points.resize(h.vertices);
  const VertexReader reader(h.fields);
  for (std::size_t i = 0; i < h.vertices; ++i) {
    const char* r = bytes.data() + begin + i * h.record;
    reader.set(cloud.points[i], [r](const Field& f) { return read_binary(r + f.offset, f); });
  }
  return cloud;
}

std::string format_ply(const PointCloud& cloud) {
  std::size_t n = cloud.valid_points();
  std::ostringstream out;
  out << "ply\nformat binary_little_endian 1.0\ncomment written by llmbt; world frame, metres\n"
      << "element vertex " << n << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  std::string bytes = out.str();
  for (const Point& p : cloud.points) {
    if (!p.valid()) continue;  // PLY has no organized form: pixels without a return are left out
    char record[15];
    std::memcpy(record, &p.x, 4);
    std::memcpy(record + 4, &p.y, 4);
    std::memcpy(record + 8, &p.z, 4);
    record[12] = static_cast<char>(p.r);
    record[13] = static_cast<char>(p.g);
    record[14] = static_cast<char>(p.b);
    bytes.append(record, sizeof record);
  }
  return bytes;
}

// --- files --------------------------------------------------------------------------------------

PointCloud read_cloud(const std::string& path) {
  const bool pcd = has_extension(path, ".pcd");
  if (!pcd && !has_extension(path, ".ply"))
    throw InputError(path, 0, "a point cloud file must end in .pcd or .ply");
  // 2 GiB: 100 million binary points of x, y, z and rgb, more than recognition is meant for.
  const std::string bytes = detail::read_text_file(path, std::uintmax_t{2} << 30);
  if (bytes.empty()) throw InputError(path, 1, "the file is empty");
  PointCloud cloud = pcd ? parse_pcd(bytes, path) : parse_ply(bytes, path);
  if (cloud.valid_points() == 0) throw InputError(path, 0, "the cloud has no valid point");
  return cloud;
}

void write_cloud(const PointCloud& cloud, const std::string& path) {
  const bool pcd = has_extension(path, ".pcd");
  if (!pcd && !has_extension(path, ".ply"))
    throw InputError(path, 0, "a point cloud file must end in .pcd or .ply");
  const std::string bytes = pcd ? format_pcd(cloud) : format_ply(cloud);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, 0, "cannot write the file");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw InputError(path, 0, "cannot write the file");
}

}  // namespace llmbt::perception
