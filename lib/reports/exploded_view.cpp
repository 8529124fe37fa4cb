// apart explode: the exploded view of a plan as a glTF 2.0 scene (one node per part, named, with
// its own colour) and an animation that moves each part in plan order along its removal
// direction (a two-step move: its first move, then the direction), one second per step, by a
// distance that clears the assembly by a gap, and clears the parts already out that way whose
// footprints across the direction meet its own (parts taken out side by side stay side by side). The .gltf
// embeds its buffer, so it opens alone in any glTF viewer (Blender, online viewers); index.html
// beside it is a page with the scene, a step slider, play/pause and the steps' part, tool and
// direction, three.js inline (viewer/), that opens from disk; --png takes a picture of it through
// headless Chromium. Costa 2018 section IV-C animates the best plan the same way.
#include "reports/exploded_view.h"

#include "core/error.h"
#include "core/escape.h"
#include "core/subprocess.h"
#include "core/output_file.h"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <array>
#include <iomanip>
#include <map>
#include <cmath>
#include <optional>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace apart {
namespace {

#ifndef APART_VIEWER_DIR
#define APART_VIEWER_DIR ""
#endif

// Where the bundled viewer script is: $APART_VIEWER_DIR, else the build's.
std::string viewer_dir() {
  const char* env = std::getenv("APART_VIEWER_DIR");
  return env && *env ? env : APART_VIEWER_DIR;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The page: controls, texts, the scene as data and the bundled script, all inline (a page opened
// from disk may not fetch files or load module scripts).
void write_page(const std::string& dir, const nlohmann::json& gltf, const std::string& title, const std::string& bundle,
                const std::string& license) {
  // Names are data: inside the script as JSON with '<', '>', '&' and U+2028/9 as \u escapes, so
  // that no "</script>" or "<!--" in a part name ends or changes the script (core/escape.h).
  const std::string data = script_json(nlohmann::json{{"title", title}, {"gltf", gltf}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  std::ostringstream page;
  page << R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>apart: )" << html_text(title) << R"(</title>
<style>
 body { margin: 0; font: 14px sans-serif; overflow: hidden; }
 #view { position: fixed; inset: 0; width: 100vw; height: 100vh; display: block; }
 #panel { position: fixed; top: 8px; left: 8px; max-width: 360px; background: rgba(255,255,255,0.92); padding: 8px 12px; border-radius: 6px; }
 #panel h1 { font-size: 15px; margin: 0 0 6px; }
 #slider { width: 200px; vertical-align: middle; }
 #order { margin: 6px 0 0; padding-left: 22px; max-height: 40vh; overflow: auto; }
 #order li.gone { color: #999; }
 .label { color: #555; }
 #leaders { position: fixed; inset: 0; width: 100vw; height: 100vh; pointer-events: none; }
 #leaders line { stroke: #444; stroke-width: 1; }
 #tags .tag { position: fixed; font: 12px sans-serif; white-space: nowrap; padding: 1px 4px; background: rgba(255,255,255,0.85);
              border: 1px solid #999; border-radius: 3px; pointer-events: none; }
 #tags .tag.stays { color: #666; font-style: italic; }
 #caption { display: none; position: fixed; left: 0; right: 0; bottom: 0; height: 40px; line-height: 40px; text-align: center;
            font: 15px sans-serif; background: #fff; }
 body.figure #panel { display: none; }
 body.figure #caption { display: block; }
</style></head>
<body>
<canvas id="view"></canvas>
<svg id="leaders"></svg>
<div id="tags"></div>
<div id="caption"></div>
<div id="panel">
 <h1>)" << html_text(title) << R"(</h1>
 <div><button id="play">play</button> <input id="slider" type="range" min="0" step="0.01" value="0"> step <span id="step">0</span></div>
 <div><span class="label">part</span> <span id="part">-</span></div>
 <div><span class="label">tool</span> <span id="tool">-</span></div>
 <div><span class="label">direction</span> <span id="direction">-</span></div>
 <div id="message"></div>
 <div class="label">assembly order (the plan reversed):</div>
 <ol id="order"></ol>
</div>
<script>window.APART_EXPLODED = )" << data << R"(;</script>
<script>
/* apart's viewer (viewer/viewer.js) bundled with three.js. three.js:
)" << license << R"(*/
)" << bundle << R"(
</script>
</body></html>
)";
  write_output_file(dir + "/index.html", page.str(), "page");
}

// A 2D assembly's exploded view as SVG, in the papers' style: the parts removed by `step` drawn
// where the animation has taken them, each captioned with its step number and name.
void write_exploded_svg(const std::string& path, const Assembly& assembly, const std::vector<int>& removed_at,
                        const std::vector<std::array<double, 3>>& displacement, const std::vector<std::array<double, 3>>& colours, int step) {
  if (assembly.dimension != 2) throw_input_error(path, 0, "--svg draws 2D assemblies; for 3D take a --png of the page");
  struct Drawn {
    std::vector<std::pair<double, double>> points;
    size_t part;
  };
  std::vector<Drawn> drawn;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (size_t p = 0; p < assembly.parts.size(); ++p) {
    const bool moved = removed_at[p] > 0 && removed_at[p] <= step;
    for (const Polygon2& poly : assembly.parts[p].placed_polygons) {
      Drawn d{{}, p};
      for (const Vec2& v : poly.vertices) {
        double x = to_double(v.x) + (moved ? displacement[p][0] : 0), y = to_double(v.y) + (moved ? displacement[p][1] : 0);
        d.points.push_back({x, y});
        lo[0] = std::min(lo[0], x), lo[1] = std::min(lo[1], y), hi[0] = std::max(hi[0], x), hi[1] = std::max(hi[1], y);
      }
      drawn.push_back(d);
    }
  }
  const double width = hi[0] - lo[0], height = hi[1] - lo[1], margin = 0.08 * std::max(width, height);
  const double pixels = 640 / std::max(width + 2 * margin, height + 2 * margin);
  auto X = [&](double x) { return (x - lo[0] + margin) * pixels; };
  auto Y = [&](double y) { return (hi[1] - y + margin) * pixels; };  // SVG's y grows downwards
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << (width + 2 * margin) * pixels
      << "\" height=\"" << (height + 2 * margin) * pixels + 24 << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const Drawn& d : drawn) {
    const auto& c = colours[d.part];
    out << "<polygon fill=\"rgb(" << int(255 * c[0]) << "," << int(255 * c[1]) << "," << int(255 * c[2])
        << ")\" fill-opacity=\"0.75\" stroke=\"black\" stroke-width=\"1\" points=\"";
    for (auto [x, y] : d.points) out << X(x) << "," << Y(y) << " ";
    out << "\"/>\n";
  }
  for (size_t p = 0; p < assembly.parts.size(); ++p) {  // one caption per part, at its first polygon's centre
    for (const Drawn& d : drawn)
      if (d.part == p) {
        double cx = 0, cy = 0;
        for (auto [x, y] : d.points) cx += x, cy += y;
        cx /= static_cast<double>(d.points.size()), cy /= static_cast<double>(d.points.size());
        std::string caption = (removed_at[p] > 0 ? std::to_string(removed_at[p]) + ". " : std::string()) + assembly.parts[p].name;
        out << "<text x=\"" << X(cx) << "\" y=\"" << Y(cy) << "\" text-anchor=\"middle\">" << html_text(caption) << "</text>\n";
        break;
      }
  }
  out << "<text x=\"8\" y=\"" << (height + 2 * margin) * pixels + 18 << "\">exploded after step " << step
      << "; numbers: removal order (assembly is the reverse)</text>\n</svg>\n";
  write_output_file(path, out.str(), "picture");
}

// A PNG of the page at a step, through headless Chromium: an argument vector, no shell
// (core/subprocess.h), so no path can become a command.
void snapshot(const std::string& page, int step, const std::string& frame, const std::string& png) {
  std::string browser;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if (program_on_path(name)) {
      browser = name;
      break;
    }
  if (browser.empty())
    throw_input_error(png, 0, "a PNG needs headless Chromium, which is not installed (apt-get install chromium); the page is " + page);
  std::string profile = std::filesystem::path(png).parent_path().string();
  profile = (profile.empty() ? "." : profile) + "/.chromium-profile";
  // The page's path as a file URL: every byte outside the unreserved set percent-encoded.
  std::string url = "file://";
  for (unsigned char c : std::filesystem::absolute(page).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') url += static_cast<char>(c);
    else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      url += hex;
    }
  }
  url += "?figure=1" + (step >= 0 ? "&step=" + std::to_string(step) : std::string()) + (frame == "all" ? "&frame=all" : "");
  const ProgramRun run = run_program({browser, "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                                      "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                                      "--disable-default-apps", "--disable-extensions", "--hide-scrollbars", "--window-size=1600,1000",
                                      "--virtual-time-budget=4000", "--user-data-dir=" + profile,
                                      "--screenshot=" + std::filesystem::absolute(png).string(), url});
  std::filesystem::remove_all(profile);
  if (!run.started || run.exit_code != 0 || !std::filesystem::exists(png) || std::filesystem::file_size(png) == 0)
    throw_input_error(png, 0, "headless Chromium did not write the picture (" + browser + ")");
}

// three.js writes a material's name into its shaders' source ("#define SHADER_NAME <name>"), so a
// line break or a backslash there broke the program and nothing was drawn. A material's name is
// only a label: printable ASCII without the backslash, the rest as '_'. (Nodes and meshes keep the
// part's name as written; the viewer matches parts by it.)
std::string shader_safe(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (c < 0x20 || c > 0x7e || c == '\\') c = '_';
  return out;
}

std::string base64(const std::vector<unsigned char>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    unsigned v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += table[v >> 18 & 63], out += table[v >> 12 & 63], out += table[v >> 6 & 63], out += table[v & 63];
  }
  if (i + 1 == data.size()) {
    unsigned v = data[i] << 16;
    out += table[v >> 18 & 63], out += table[v >> 12 & 63], out += "==";
  } else if (i + 2 == data.size()) {
    unsigned v = (data[i] << 16) | (data[i + 1] << 8);
    out += table[v >> 18 & 63], out += table[v >> 12 & 63], out += table[v >> 6 & 63], out += '=';
  }
  return out;
}

class Buffer {
 public:
  size_t add(const void* data, size_t bytes) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    size_t offset = bytes_.size();
    const auto* p = static_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), p, p + bytes);
    return offset;
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

}  // namespace

std::vector<std::string> write_exploded_view(const Assembly& assembly, const PlanFile& plan, const ExplodedViewOptions& o) {
  std::vector<std::string> written;
  const double scale = to_double(metres_per_unit(assembly.units).value_or(Rational(1, 1000)));

  // Part geometry in metres; the assembly's bounding box for the explosion distance.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  Buffer buffer;
  nlohmann::json accessors = nlohmann::json::array(), views = nlohmann::json::array(), meshes = nlohmann::json::array(),
                 nodes = nlohmann::json::array(), materials = nlohmann::json::array();
  auto view = [&](size_t offset, size_t length, std::optional<int> target) {
    nlohmann::json v{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (target) v["target"] = *target;
    views.push_back(v);
    return views.size() - 1;
  };
  std::vector<std::array<double, 3>> colours;  // per part
  for (size_t p = 0; p < assembly.parts.size(); ++p) {
    const Part& part = assembly.parts[p];
    std::vector<float> positions;
    std::vector<uint32_t> indices;
    float pmin[3] = {1e30f, 1e30f, 1e30f}, pmax[3] = {-1e30f, -1e30f, -1e30f};
    auto vertex = [&](double x, double y, double z) {
      double c[3] = {x * scale, y * scale, z * scale};
      for (int k = 0; k < 3; ++k) {
        positions.push_back(static_cast<float>(c[k]));
        pmin[k] = std::min(pmin[k], static_cast<float>(c[k])), pmax[k] = std::max(pmax[k], static_cast<float>(c[k]));
        lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
      }
    };
    for (const TriangleMesh& m : part.placed_solids) {
      uint32_t base = static_cast<uint32_t>(positions.size() / 3);
      for (const Vec3& v : m.vertices) vertex(to_double(v.x), to_double(v.y), to_double(v.z));
      for (const auto& t : m.triangles) indices.insert(indices.end(), {base + t[0], base + t[1], base + t[2]});
    }
    for (const Polygon2& poly : part.placed_polygons) {  // 2D: a flat polygon fan in the z = 0 plane
      uint32_t base = static_cast<uint32_t>(positions.size() / 3);
      for (const Vec2& v : poly.vertices) vertex(to_double(v.x), to_double(v.y), 0);
      for (uint32_t k = 1; k + 1 < poly.vertices.size(); ++k) indices.insert(indices.end(), {base, base + k, base + k + 1});
    }
    size_t pv = view(buffer.add(positions.data(), positions.size() * sizeof(float)), positions.size() * sizeof(float), 34962);
    accessors.push_back({{"bufferView", pv}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"},
                         {"min", {pmin[0], pmin[1], pmin[2]}}, {"max", {pmax[0], pmax[1], pmax[2]}}});
    size_t iv = view(buffer.add(indices.data(), indices.size() * sizeof(uint32_t)), indices.size() * sizeof(uint32_t), 34963);
    accessors.push_back({{"bufferView", iv}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}});
    // A colour per part from the golden angle around the hue circle.
    double hue = std::fmod(static_cast<double>(p) * 137.508, 360.0) / 60.0;
    double x = 1 - std::abs(std::fmod(hue, 2.0) - 1);
    double rgb[3] = {0, 0, 0};
    colours.push_back({});
    int sector = static_cast<int>(hue);
    const double c = 0.75, m = 0.2;
    double table[6][3] = {{c, x * c, 0}, {x * c, c, 0}, {0, c, x * c}, {0, x * c, c}, {x * c, 0, c}, {c, 0, x * c}};
    for (int k = 0; k < 3; ++k) rgb[k] = table[sector % 6][k] + m, colours.back()[k] = rgb[k];
    materials.push_back({{"name", shader_safe(part.name)},
                         {"pbrMetallicRoughness", {{"baseColorFactor", {rgb[0], rgb[1], rgb[2], 1.0}}, {"metallicFactor", 0.1},
                                                   {"roughnessFactor", 0.7}}},
                         {"doubleSided", true}});
    meshes.push_back({{"name", part.name},
                      {"primitives", {{{"attributes", {{"POSITION", accessors.size() - 2}}}, {"indices", accessors.size() - 1},
                                       {"material", materials.size() - 1}}}}});
    nodes.push_back({{"name", part.name}, {"mesh", meshes.size() - 1}});
  }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  // Offsets the way CAD exploded views look: a part moves along its exact direction until it
  // clears the whole assembly by a gap, and parts leaving the same way are stacked beyond each
  // other (the earlier a part leaves, the further out it sits), each by its own extent along the
  // direction. So the explosion stays about as compact as the product instead of growing with
  // the number of steps.
  const double gap = 0.1 * diagonal;  // between the product and the first part out
  auto spacing = [&](double own) { return 0.03 * diagonal + 0.2 * own; };  // between parts of one stack
  auto extent = [&](const Part& part, const double u[3]) {  // [min, max] of v . u over the part (metres)
    double e[2] = {1e300, -1e300};
    auto add = [&](double x, double y, double z) {
      double t = (x * u[0] + y * u[1] + z * u[2]) * scale;
      e[0] = std::min(e[0], t), e[1] = std::max(e[1], t);
    };
    for (const TriangleMesh& m : part.placed_solids)
      for (const Vec3& v : m.vertices) add(to_double(v.x), to_double(v.y), to_double(v.z));
    for (const Polygon2& poly : part.placed_polygons)
      for (const Vec2& v : poly.vertices) add(to_double(v.x), to_double(v.y), 0);
    return std::array<double, 2>{e[0], e[1]};
  };
  const auto& steps = plan.steps;
  const size_t n = steps.size();
  // A step past the plan's end is an option not honoured: refused, not drawn as the last (issue 34).
  if (o.step > static_cast<int>(n))
    throw_input_error(o.png.empty() ? o.svg : o.png, 0, "--step " + std::to_string(o.step) + ": the plan has " + std::to_string(n) +
                                                            " step" + (n == 1 ? "" : "s") + " (give 0 to " + std::to_string(n) + ")");
  // Each step's parts: the part, or a subassembly step's members, which move as one.
  std::vector<std::vector<size_t>> members(n);
  for (size_t k = 0; k < n; ++k)
    for (const std::string& name : steps[k].moving) {
      auto index = assembly.find(name);
      if (!index) throw_input_error(o.plan_path, 0, "step " + std::to_string(k + 1) + ": no part '" + name + "' in " + assembly.source);
      members[k].push_back(*index);
    }
  auto group_extent = [&](size_t k, const double u[3]) {
    std::array<double, 2> e{1e300, -1e300};
    for (size_t p : members[k]) {
      const auto x = extent(assembly.parts[p], u);
      e[0] = std::min(e[0], x[0]), e[1] = std::max(e[1], x[1]);
    }
    return e;
  };
  std::vector<double> reach_of(n, 0);
  {
    // Per direction, the parts already out: their footprint across the direction (a box in two
    // axes perpendicular to it) and how far out they reach along it. A part goes just beyond the
    // product, and beyond those only whose footprints meet its own (with the spacing as margin):
    // screws taken out side by side sit side by side, not in a column (issue 35: the product kept
    // large in the frame).
    struct Out {
      std::array<double, 4> footprint;  // [a_min, a_max, b_min, b_max]
      double end;
    };
    std::map<std::string, std::vector<Out>> stacked;
    for (size_t k = n; k-- > 0;) {
      const Vec3& d = steps[k].direction;
      const std::array<double, 3> unit = unit_doubles(d);
      const double u[3] = {unit[0], unit[1], unit[2]};
      // Two axes across u: any vector not along u, made perpendicular, then their cross product.
      double a[3] = {std::abs(u[0]) < 0.9 ? 1.0 : 0.0, std::abs(u[0]) < 0.9 ? 0.0 : 1.0, 0.0};
      const double along_a = a[0] * u[0] + a[1] * u[1] + a[2] * u[2];
      for (int i = 0; i < 3; ++i) a[i] -= along_a * u[i];
      const double length = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      for (double& x : a) x /= length;
      const double b[3] = {u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2], u[0] * a[1] - u[1] * a[0]};
      double assembly_front = -1e300;
      for (const Part& part : assembly.parts) assembly_front = std::max(assembly_front, extent(part, u)[1]);
      const auto own = group_extent(k, u), across_a = group_extent(k, a), across_b = group_extent(k, b);
      const double margin = spacing(own[1] - own[0]);
      double start = assembly_front + gap;
      std::vector<Out>& out = stacked[to_string(primitive(d))];
      for (const Out& o : out)
        if (across_a[0] < o.footprint[1] + margin && o.footprint[0] < across_a[1] + margin && across_b[0] < o.footprint[3] + margin &&
            o.footprint[2] < across_b[1] + margin)
          start = std::max(start, o.end + margin);
      reach_of[k] = start - own[0];  // its nearest side just beyond the product or the parts in its way
      out.push_back({{across_a[0], across_a[1], across_b[0], across_b[1]}, start + (own[1] - own[0])});
    }
  }
  const double distance = n ? *std::max_element(reach_of.begin(), reach_of.end()) : 0;

  // The animation: step k (from 0) moves its part during [k, k + 1] seconds and leaves it there.
  nlohmann::json samplers = nlohmann::json::array(), channels = nlohmann::json::array(), order = nlohmann::json::array();
  std::vector<int> removed_at(assembly.parts.size(), 0);  // 1-based step, 0: stays
  double farthest = distance;
  std::vector<std::array<double, 3>> displacement(assembly.parts.size(), {0, 0, 0});
  for (size_t k = 0; k < n; ++k) {
    const std::string& name = steps[k].part;
    const Vec3& d = steps[k].direction;
    const double reach = reach_of[k];
    const std::array<double, 3> u = unit_doubles(d);
    float off[3] = {static_cast<float>(u[0] * reach), static_cast<float>(u[1] * reach), static_cast<float>(u[2] * reach)};
    // A two-step move makes its first move in the first half of the step (in metres).
    float first[3] = {0, 0, 0};
    const bool two_step = steps[k].first_move.has_value();
    if (two_step) {
      const Vec3& f = *steps[k].first_move;
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(static_cast<float>(to_double(f[c]) * scale)))
          throw_input_error(o.plan_path, 0, "step " + std::to_string(k + 1) + ": the first move " + approx(f) +
                                                " is too long to draw (past single precision in metres)");
      first[0] = static_cast<float>(to_double(f.x) * scale), first[1] = static_cast<float>(to_double(f.y) * scale),
      first[2] = static_cast<float>(to_double(f.z) * scale);
    }
    // Keyframes strictly increasing (glTF): rest until k, move until k + 1, stay until the end.
    std::vector<float> times, values;
    auto key = [&](double t, double along_first, double along_last) {
      times.push_back(static_cast<float>(t));
      for (int c = 0; c < 3; ++c) values.push_back(static_cast<float>(along_first * first[c] + along_last * off[c]));
    };
    for (size_t p : members[k]) {
      removed_at[p] = static_cast<int>(k + 1);
      for (int c = 0; c < 3; ++c) displacement[p][c] = (first[c] + off[c]) / scale;  // model units
    }
    if (k > 0) key(0, 0, 0);
    key(static_cast<double>(k), 0, 0);
    if (two_step) key(static_cast<double>(k) + 0.5, 1, 0);
    key(static_cast<double>(k + 1), 1, 1);
    if (k + 1 < n) key(static_cast<double>(n), 1, 1);
    size_t tv = view(buffer.add(times.data(), times.size() * sizeof(float)), times.size() * sizeof(float), std::nullopt);
    accessors.push_back({{"bufferView", tv}, {"componentType", 5126}, {"count", times.size()}, {"type", "SCALAR"},
                         {"min", {times.front()}}, {"max", {times.back()}}});
    size_t vv = view(buffer.add(values.data(), values.size() * sizeof(float)), values.size() * sizeof(float), std::nullopt);
    accessors.push_back({{"bufferView", vv}, {"componentType", 5126}, {"count", values.size() / 3}, {"type", "VEC3"}});
    samplers.push_back({{"input", accessors.size() - 2}, {"output", accessors.size() - 1}, {"interpolation", "LINEAR"}});
    for (size_t p : members[k])  // one sampler: a subassembly's parts move together
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", p}, {"path", "translation"}}}});
    order.push_back({{"step", k + 1}, {"part", name}, {"tool", steps[k].tool}, {"direction", steps[k].motion}});
  }
  // glTF is +Y up; assemblies are +Z up. One root node turns the assembly (a quarter turn about
  // x: +Z to +Y, +Y to -Z); the parts and their animation stay in the assembly's own frame.
  const size_t part_nodes = nodes.size();
  nlohmann::json children = nlohmann::json::array();
  for (size_t i = 0; i < part_nodes; ++i) children.push_back(i);
  const double half = std::sqrt(0.5);
  nodes.push_back({{"name", "assembly (+Z up, turned to glTF's +Y up)"}, {"children", children}, {"rotation", {-half, 0.0, 0.0, half}}});
  nlohmann::json scene_nodes = nlohmann::json::array({part_nodes});
  nlohmann::json labels = nlohmann::json::array();  // per part: its step (0: stays) and whether it is fixed
  for (size_t p = 0; p < assembly.parts.size(); ++p)
    labels.push_back({{"part", assembly.parts[p].name}, {"step", removed_at[p]},
                      {"fixed", assembly.parts[p].fixed || std::count(plan.fixed.begin(), plan.fixed.end(), assembly.parts[p].name) > 0}});
  nlohmann::json gltf{{"asset", {{"version", "2.0"}, {"generator", "apart explode"}}},
                      {"scene", 0},
                      {"scenes", {{{"name", assembly.source}, {"nodes", scene_nodes}}}},
                      {"nodes", nodes},
                      {"meshes", meshes},
                      {"materials", materials},
                      {"accessors", accessors},
                      {"bufferViews", views},
                      {"buffers", {{{"byteLength", buffer.bytes().size()},
                                    {"uri", "data:application/octet-stream;base64," + base64(buffer.bytes())}}}},
                      {"extras", {{"plan", order}, {"parts", labels}, {"seconds_per_step", 1}, {"explosion_distance_m", farthest},
                                  {"dimension", assembly.dimension}}}};
  if (n) gltf["animations"] = {{{"name", "disassembly"}, {"samplers", samplers}, {"channels", channels}}};
  make_output_folder(o.out, "exploded view");
  std::string path = o.out + "/exploded.gltf";
  write_output_file(path, gltf.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", "scene");
  {
    std::ostringstream line;
    line << "wrote " << path << ": " << part_nodes << " parts, " << n << " animated steps (1 s each), explosion distance "
         << distance << " m";
    written.push_back(line.str());
  }
  if (!o.svg.empty()) {
    write_exploded_svg(o.svg, assembly, removed_at, displacement, colours, o.step < 0 ? static_cast<int>(n) : o.step);
    written.push_back("wrote " + o.svg);
  }
  const std::string dir = viewer_dir();
  if (dir.empty() || !std::filesystem::exists(dir + "/apart-viewer.js")) {
    written.push_back("no web page: the viewer script was not built (npm missing when apart was built); open " + path +
                      " in any glTF viewer");
    if (!o.png.empty()) throw_input_error(o.png, 0, "a PNG needs the web page, which needs the viewer script (install npm, rebuild)");
    return written;
  }
  const std::string page = o.out + "/index.html";
  write_page(o.out, gltf, std::filesystem::path(assembly.source).filename().string() + ": " + std::to_string(n) + " steps",
             read_text(dir + "/apart-viewer.js"), read_text(dir + "/three.js-LICENSE"));
  std::filesystem::copy_file(dir + "/three.js-LICENSE", o.out + "/three.js-LICENSE", std::filesystem::copy_options::overwrite_existing);
  written.push_back("wrote " + page + " (opens from disk: step slider, play, part, tool and direction of each step)");
  if (!o.png.empty()) {
    snapshot(page, o.step < 0 ? static_cast<int>(n) : o.step, o.frame, o.png);
    written.push_back("wrote " + o.png);
  }
  return written;
}


}  // namespace apart
