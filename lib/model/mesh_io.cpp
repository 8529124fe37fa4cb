#include "model/mesh_io.h"

#include "core/error.h"
#include "core/input_file.h"
#include "core/output_file.h"

#include <algorithm>
#include <cctype>
#include <bit>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

namespace apart {
namespace {

struct PolygonSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<uint32_t>> faces;
  std::vector<int> face_lines;  // source line of each face, 0 when the format has none
};

std::string lower_extension(const std::string& path) {
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string read_whole_file(const std::string& path) { return read_input_file(path, "mesh file"); }

// How often a reader reports progress: every this many lines or faces.
constexpr unsigned long kProgressEvery = 1ul << 16;

std::string progress_stage(const std::string& path) { return "reading " + std::filesystem::path(path).filename().string(); }

// Splits text into lines, keeping line numbers; '#' starts a comment. Scans the text in place
// (a million-vertex OBJ is 80 MB) and reports how far it got.
struct LineReader {
  std::string_view text;
  size_t at = 0;
  std::string path;
  int line_number = 0;
  const Reporter& report;
  std::string stage;
  LineReader(const std::string& file_text, std::string file, const Reporter& reporter)
      : text(file_text), path(std::move(file)), report(reporter), stage(progress_stage(path)) {}
  // Next non-empty line split into tokens; false at end of file.
  bool next(std::vector<std::string>& tokens) {
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    while (at < text.size()) {
      size_t end = std::min(text.find('\n', at), text.size());
      std::string_view line = text.substr(at, end - at);
      at = end + 1;
      if ((++line_number & (kProgressEvery - 1)) == 0) report.progress(stage, std::min(at, text.size()), text.size());
      if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      tokens.clear();
      for (size_t i = 0; i < line.size();) {
        while (i < line.size() && space(line[i])) ++i;
        size_t start = i;
        while (i < line.size() && !space(line[i])) ++i;
        if (i > start) tokens.emplace_back(line.substr(start, i - start));
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const { throw_input_error(path, line_number, what); }
  Rational number(const std::string& token) const {
    try {
      return parse_rational(token);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  unsigned long index(const std::string& token) const {
    if (token.empty() || !std::all_of(token.begin(), token.end(), ::isdigit)) fail("bad index '" + token + "'");
    // Vertex indices are 32-bit: a longer number is no index (and would overflow counts).
    if (token.size() > 10 || std::stoull(token) > 0xFFFFFFFFull) fail("index out of range '" + token + "'");
    return std::stoul(token);
  }
};

PolygonSoup read_off(const std::string& path, const std::string& text, const Reporter& report) {
  LineReader reader(text, path, report);
  std::vector<std::string> t;
  if (!reader.next(t)) reader.fail("empty OFF file");
  if (t[0] != "OFF") reader.fail("not an OFF file (no OFF header)");
  t.erase(t.begin());  // counts may follow on the header line or on the next
  if (t.empty() && !reader.next(t)) reader.fail("truncated OFF file: no counts");
  if (t.size() < 2) reader.fail("OFF counts need vertices and faces");
  unsigned long nv = reader.index(t[0]), nf = reader.index(t[1]);
  PolygonSoup soup;
  for (unsigned long i = 0; i < nv; ++i) {
    if (!reader.next(t)) reader.fail("truncated OFF file: expected " + std::to_string(nv) + " vertices, got " + std::to_string(i));
    if (t.size() < 3) reader.fail("vertex needs 3 coordinates");
    soup.points.push_back({reader.number(t[0]), reader.number(t[1]), reader.number(t[2])});
  }
  for (unsigned long i = 0; i < nf; ++i) {
    if (!reader.next(t)) reader.fail("truncated OFF file: expected " + std::to_string(nf) + " faces, got " + std::to_string(i));
    unsigned long k = reader.index(t[0]);
    if (t.size() < k + 1) reader.fail("face lists fewer than its " + std::to_string(k) + " vertices");
    std::vector<uint32_t> face;
    for (unsigned long j = 1; j <= k; ++j) face.push_back(static_cast<uint32_t>(reader.index(t[j])));
    soup.faces.push_back(face);
    soup.face_lines.push_back(reader.line_number);
  }
  return soup;
}

PolygonSoup read_obj(const std::string& path, const std::string& text, const Reporter& report) {
  LineReader reader(text, path, report);
  std::vector<std::string> t;
  PolygonSoup soup;
  while (reader.next(t)) {
    if (t[0] == "v") {
      if (t.size() < 4) reader.fail("vertex needs 3 coordinates");
      soup.points.push_back({reader.number(t[1]), reader.number(t[2]), reader.number(t[3])});
    } else if (t[0] == "f") {
      if (t.size() < 4) reader.fail("face needs at least 3 vertices");
      std::vector<uint32_t> face;
      for (size_t j = 1; j < t.size(); ++j) {
        std::string token = t[j].substr(0, t[j].find('/'));  // "v/vt/vn": keep v
        bool negative = !token.empty() && token[0] == '-';
        long value = static_cast<long>(reader.index(negative ? token.substr(1) : token));
        long resolved = negative ? static_cast<long>(soup.points.size()) - value : value - 1;
        if (resolved < 0) reader.fail("face index " + token + " out of range");
        face.push_back(static_cast<uint32_t>(resolved));
      }
      soup.faces.push_back(face);
      soup.face_lines.push_back(reader.line_number);
    }
    // Normals, texture coordinates, groups and materials do not change the solid.
  }
  if (soup.faces.empty()) throw_input_error(path, reader.line_number, "OBJ file has no faces (truncated?)");
  return soup;
}

template <typename T>
T load_binary(const char* p, bool big_endian) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) {
    auto* bytes = reinterpret_cast<unsigned char*>(&value);
    std::reverse(bytes, bytes + sizeof(T));
  }
  return value;
}

PolygonSoup read_stl(const std::string& path, const std::string& text, const Reporter& report) {
  PolygonSoup soup;
  bool ascii = text.compare(0, 5, "solid") == 0 && text.find("facet") != std::string::npos;
  if (!ascii) {
    if (text.size() < 84) throw_input_error(path, 0, "truncated binary STL (no header)");
    uint32_t n = load_binary<uint32_t>(text.data() + 80, false);
    if (text.size() < 84 + 50ull * n)
      throw_input_error(path, 0, "truncated binary STL: header says " + std::to_string(n) + " triangles, file holds " +
                                     std::to_string((text.size() - 84) / 50));
    for (uint32_t i = 0; i < n; ++i) {
      if ((i & (kProgressEvery - 1)) == 0) report.progress(progress_stage(path), i, n);
      const char* record = text.data() + 84 + 50ull * i + 12;  // skip the stored normal
      std::vector<uint32_t> face;
      for (int v = 0; v < 3; ++v) {
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
          float f = load_binary<float>(record + 12 * v + 4 * k, false);
          try {
            p[k] = rational_from_double(f);
          } catch (const std::invalid_argument&) {
            throw_input_error(path, 0, "triangle " + std::to_string(i) + " has a non-finite coordinate");
          }
        }
        face.push_back(static_cast<uint32_t>(soup.points.size()));
        soup.points.push_back(p);
      }
      soup.faces.push_back(face);
      soup.face_lines.push_back(0);
    }
    return soup;
  }
  LineReader reader(text, path, report);
  std::vector<std::string> t;
  std::vector<uint32_t> face;
  bool ended = false;
  while (reader.next(t)) {
    if (t[0] == "vertex") {
      if (t.size() < 4) reader.fail("vertex needs 3 coordinates");
      face.push_back(static_cast<uint32_t>(soup.points.size()));
      soup.points.push_back({reader.number(t[1]), reader.number(t[2]), reader.number(t[3])});
    } else if (t[0] == "endfacet") {
      if (face.size() != 3) reader.fail("facet with " + std::to_string(face.size()) + " vertices");
      soup.faces.push_back(face);
      soup.face_lines.push_back(reader.line_number);
      face.clear();
    } else if (t[0] == "endsolid") {
      ended = true;
    }
  }
  if (!ended || !face.empty()) throw_input_error(path, reader.line_number, "truncated ASCII STL (no endsolid)");
  return soup;
}

PolygonSoup read_ply(const std::string& path, const std::string& text, const Reporter& report) {
  // Header: format, then elements with their properties; we need vertex x/y/z and face lists.
  struct Property {
    std::string name, type, count_type;  // count_type non-empty for lists
  };
  struct Element {
    std::string name;
    unsigned long count = 0;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  std::string format;
  size_t pos = 0;
  int line_number = 0;
  auto next_line = [&]() {
    if (pos >= text.size()) throw_input_error(path, line_number, "truncated PLY header");
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = std::min(end + 1, text.size());  // a header ending without a newline ends the file
    ++line_number;
    return line;
  };
  if (next_line() != "ply") throw_input_error(path, 1, "not a PLY file (no 'ply' magic)");
  for (;;) {
    std::istringstream words(next_line());
    std::string key;
    words >> key;
    if (key == "end_header") break;
    if (key == "format") words >> format;
    else if (key == "element") {
      Element e;
      words >> e.name >> e.count;
      // A count the file cannot hold is a broken header (and would loop for ever below).
      if (words.fail() || e.count > kMaxMeshElements)
        throw_input_error(path, line_number, "bad PLY element count for '" + e.name + "' (at most " + std::to_string(kMaxMeshElements) + ")");
      if (e.count > text.size())  // every element takes a byte at least
        throw_input_error(path, line_number, "PLY element count " + std::to_string(e.count) + " for '" + e.name + "' is more than the file's " +
                                                 std::to_string(text.size()) + " bytes can hold");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw_input_error(path, line_number, "property before any element");
      Property p;
      words >> p.type;
      if (p.type == "list") words >> p.count_type >> p.type;
      words >> p.name;
      // Every type is checked here, where the line is known, for ASCII files too.
      static const std::set<std::string> types = {"char", "uchar", "int8", "uint8", "short", "ushort", "int16", "uint16",
                                                  "int", "uint", "int32", "uint32", "float", "float32", "double", "float64"};
      for (const std::string& t : {p.type, p.count_type})
        if (!t.empty() && !types.count(t)) throw_input_error(path, line_number, "unknown PLY property type '" + t + "'");
      if (p.name.empty()) throw_input_error(path, line_number, "a PLY property needs a type and a name");
      elements.back().properties.push_back(p);
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw_input_error(path, line_number, "unknown PLY format '" + format + "'");
  bool big = format == "binary_big_endian";
  PolygonSoup soup;
  // ASCII bodies are read token by token with their line numbers, for the messages.
  int body_line = line_number + 1;
  auto next_token = [&]() -> std::string {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) body_line += text[pos++] == '\n';
    size_t start = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    return text.substr(start, pos - start);
  };
  auto size_of = [&](const std::string& type) -> size_t {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") return 4;
    if (type == "double" || type == "float64") return 8;
    throw_input_error(path, 0, "unknown PLY property type '" + type + "'");
  };
  auto read_value = [&](const std::string& type) -> Rational {
    if (format == "ascii") {
      std::string token = next_token();
      if (token.empty()) throw_input_error(path, body_line, "truncated PLY body");
      try {
        return parse_rational(token);
      } catch (const std::invalid_argument& e) {
        throw_input_error(path, body_line, e.what());
      }
    }
    size_t n = size_of(type);
    if (pos + n > text.size()) throw_input_error(path, 0, "truncated PLY body");
    const char* p = text.data() + pos;
    pos += n;
    try {
      if (type == "float" || type == "float32") return rational_from_double(load_binary<float>(p, big));
      if (type == "double" || type == "float64") return rational_from_double(load_binary<double>(p, big));
    } catch (const std::invalid_argument&) {  // NaN or infinity
      throw_input_error(path, 0, "a non-finite number (NaN or infinity) in the binary PLY body at byte " + std::to_string(pos - n));
    }
    if (type == "char" || type == "int8") return Rational(static_cast<int>(load_binary<int8_t>(p, big)));
    if (type == "uchar" || type == "uint8") return Rational(static_cast<unsigned>(load_binary<uint8_t>(p, big)));
    if (type == "short" || type == "int16") return Rational(static_cast<int>(load_binary<int16_t>(p, big)));
    if (type == "ushort" || type == "uint16") return Rational(static_cast<unsigned>(load_binary<uint16_t>(p, big)));
    if (type == "int" || type == "int32") return Rational(static_cast<long>(load_binary<int32_t>(p, big)));
    return Rational(static_cast<unsigned long>(load_binary<uint32_t>(p, big)));
  };
  for (const Element& e : elements) {
    if (e.properties.empty()) continue;  // nothing to read
    for (unsigned long i = 0; i < e.count; ++i) {
      if ((i & (kProgressEvery - 1)) == 0) report.progress(progress_stage(path) + ": " + e.name, i, e.count);
      Vec3 point;
      std::vector<uint32_t> face;
      for (const Property& p : e.properties) {
        if (!p.count_type.empty()) {
          Rational k = read_value(p.count_type);
          if (k < 0 || k.get_den() != 1 || k > 1000000)
            throw_input_error(path, format == "ascii" ? body_line : 0, "bad PLY list length " + format_rational(k));
          for (long j = 0; j < k.get_num().get_si(); ++j) {
            Rational index = read_value(p.type);
            if (index < 0 || index.get_den() != 1) throw_input_error(path, format == "ascii" ? body_line : 0, "bad face index in PLY");
            face.push_back(static_cast<uint32_t>(index.get_num().get_ui()));
          }
          continue;
        }
        Rational value = read_value(p.type);
        if (e.name == "vertex" && p.name == "x") point.x = value;
        if (e.name == "vertex" && p.name == "y") point.y = value;
        if (e.name == "vertex" && p.name == "z") point.z = value;
      }
      if (e.name == "vertex") soup.points.push_back(point);
      if (e.name == "face") {
        soup.faces.push_back(face);
        soup.face_lines.push_back(0);
      }
    }
  }
  return soup;
}

TriangleMesh triangulate_soup(const std::string& path, const PolygonSoup& soup) {
  TriangleMesh mesh;
  mesh.vertices = soup.points;
  for (size_t i = 0; i < soup.faces.size(); ++i) {
    const auto& face = soup.faces[i];
    int line = soup.face_lines[i];
    std::string which = "face " + std::to_string(i);
    for (uint32_t v : face)
      if (v >= soup.points.size())
        throw_input_error(path, line, which + " uses vertex " + std::to_string(v) + " of " + std::to_string(soup.points.size()));
    if (face.size() < 3) throw_input_error(path, line, which + " has fewer than 3 vertices");
    if (face.size() == 3) {
      mesh.triangles.push_back({face[0], face[1], face[2]});  // degenerate triangles are reported by validation
      continue;
    }
    if (!triangulate_face(soup.points, face, mesh.triangles))
      throw_input_error(path, line, which + " is not a planar simple polygon");
  }
  weld_equal_vertices(mesh);
  return mesh;
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path, const Reporter& report) {
  std::string ext = lower_extension(path);
  if (ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw_input_error(path, 0, "unknown mesh format '." + ext + "' (expected .off, .obj, .stl or .ply)");
  return parse_mesh(read_whole_file(path), ext, path, report);
}

TriangleMesh parse_mesh(const std::string& text, const std::string& ext, const std::string& path, const Reporter& report) {
  if (ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw_input_error(path, 0, "unknown mesh format '." + ext + "' (expected .off, .obj, .stl or .ply)");
  PolygonSoup soup = ext == "off" ? read_off(path, text, report)
                     : ext == "obj" ? read_obj(path, text, report)
                     : ext == "stl" ? read_stl(path, text, report)
                                    : read_ply(path, text, report);
  if (soup.faces.empty()) throw_input_error(path, 0, "mesh has no faces");
  return triangulate_soup(path, soup);
}

void write_off(const TriangleMesh& mesh, const std::string& path) {
  std::ostringstream out;
  out << "OFF\n" << mesh.vertices.size() << ' ' << mesh.triangles.size() << " 0\n";
  for (const Vec3& p : mesh.vertices)
    out << format_rational(p.x) << ' ' << format_rational(p.y) << ' ' << format_rational(p.z) << '\n';
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  write_output_file(path, out.str(), "mesh file");
}

}  // namespace apart
