#include "geometry/joints.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <regex>

namespace apart {
namespace {

std::string lower(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += static_cast<char>(std::tolower(c));
  return out;
}

// Words of a name: runs of letters or digits, split where a lower-case letter meets an upper-case
// one as CAD names run words together ("MountingScrew-1" gives "mounting", "screw", "1"; "M3x8"
// stays one word).
std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::string word;
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    const bool camel = i > 0 && std::islower(static_cast<unsigned char>(name[i - 1])) && std::isupper(c);
    if ((!(std::isalnum(c) || c >= 0x80) || camel) && !word.empty()) out.push_back(word), word.clear();
    if (std::isalnum(c) || c >= 0x80) word += static_cast<char>(std::tolower(c));
  }
  if (!word.empty()) out.push_back(word);
  return out;
}

}  // namespace

FastenerRole fastener_role(const std::string& name) {
  // Words (English, German, French, Spanish, Italian, Portuguese) and standard numbers of nuts.
  static const char* nuts[] = {"nut", "nuts", "locknut", "hexnut", "mutter", "sechskantmutter", "ecrou", "\303\251crou",
                               "tuerca", "dado", "porca"};
  static const char* screws[] = {"screw", "screws", "bolt", "bolts", "capscrew", "schraube", "zylinderschraube", "vis",
                                 "tornillo", "perno", "vite", "bullone", "parafuso"};
  // M3x8, M2.5x6: a screw's size, as a word of its own.
  static const std::regex metric("(^|[^a-z0-9.])m[0-9]+(\\.[0-9]+)?x[0-9]+(\\.[0-9]+)?($|[^a-z0-9.])");
  static const std::map<std::string, FastenerRole> standards = {
      {"4032", FastenerRole::nut},   {"4035", FastenerRole::nut},   {"934", FastenerRole::nut},    {"985", FastenerRole::nut},
      {"439", FastenerRole::nut},    {"4762", FastenerRole::screw}, {"4017", FastenerRole::screw}, {"4014", FastenerRole::screw},
      {"7380", FastenerRole::screw}, {"10642", FastenerRole::screw}, {"912", FastenerRole::screw}, {"933", FastenerRole::screw},
      {"931", FastenerRole::screw},  {"7991", FastenerRole::screw}, {"7985", FastenerRole::screw}, {"471", FastenerRole::retainer},
      {"472", FastenerRole::retainer}, {"6799", FastenerRole::retainer}};
  // Retaining rings: the words run together in CAD names ("Φ10Circlip"), so as parts of words.
  static const char* rings[] = {"circlip", "sicherungsring", "seeger", "retainingring", "retaining ring", "snap ring", "snapring",
                                "e-clip", "eclip", "circlips"};
  const std::string lowered = lower(name);
  for (const char* r : rings)
    if (lowered.find(r) != std::string::npos) return FastenerRole::retainer;
  const std::vector<std::string> w = words(name);
  for (const std::string& x : w) {
    for (const char* n : nuts)
      if (x == n) return FastenerRole::nut;
    for (const char* s : screws)
      if (x == s) return FastenerRole::screw;
  }
  for (size_t i = 0; i + 1 < w.size(); ++i)  // "ISO 4762", "DIN 934"
    if (w[i] == "iso" || w[i] == "din" || w[i] == "en") {
      auto it = standards.find(w[i + 1]);
      if (it != standards.end()) return it->second;
    }
  if (std::regex_search(lower(name), metric)) return FastenerRole::screw;
  return FastenerRole::none;
}

JointInference infer_joints(const Assembly& assembly, const AssemblyCheck& check) {
  JointInference out;
  const size_t n = assembly.parts.size();
  std::vector<FastenerRole> role(n);
  for (size_t p = 0; p < n; ++p) role[p] = fastener_role(assembly.parts[p].name);
  // Each part's overlaps, largest first (exact volumes; ties by name for a fixed order).
  std::vector<std::vector<std::pair<Rational, size_t>>> overlaps(n);
  for (const Overlap& o : check.overlaps) {
    overlaps[o.first].push_back({o.measure, o.second});
    overlaps[o.second].push_back({o.measure, o.first});
  }
  for (auto& list : overlaps)
    std::sort(list.begin(), list.end(), [&](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : assembly.parts[a.second].name < assembly.parts[b.second].name;
    });
  auto volume_text = [&](const Rational& v) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.4g", to_double(v));
    return std::string(buffer) + " " + assembly.units + "^3";
  };
  std::vector<bool> has_nut(n, false);
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::nut) continue;
    auto partner = std::find_if(overlaps[p].begin(), overlaps[p].end(), [&](const auto& o) { return role[o.second] != FastenerRole::nut; });
    if (partner == overlaps[p].end()) {
      out.unpaired.push_back(assembly.parts[p].name + ": named a nut, but it overlaps no other part (no thread to read)");
      continue;
    }
    has_nut[partner->second] = true;
    out.joints.push_back({"threaded", p, partner->second,
                          "'" + assembly.parts[p].name + "' is named a nut and overlaps '" + assembly.parts[partner->second].name +
                              "' by " + volume_text(partner->first) + ", its largest overlap: screwed on it"});
  }
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::screw || has_nut[p]) continue;  // a bolt with a nut: the nut holds it
    auto partner = std::find_if(overlaps[p].begin(), overlaps[p].end(), [&](const auto& o) { return role[o.second] == FastenerRole::none; });
    if (partner == overlaps[p].end()) {
      out.unpaired.push_back(assembly.parts[p].name + ": named a screw or bolt, but it overlaps no part it could be screwed into "
                                                      "(a modelled clearance, or its partner was not checked)");
      continue;
    }
    out.joints.push_back({"threaded", p, partner->second,
                          "'" + assembly.parts[p].name + "' is named a screw or bolt, has no nut, and overlaps '" +
                              assembly.parts[partner->second].name + "' by " + volume_text(partner->first) +
                              ", its largest overlap: held while it is in (screwed into it or clamped by it)"});
  }
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::retainer) continue;
    std::optional<std::pair<size_t, std::string>> partner;
    if (!overlaps[p].empty()) {
      partner = {overlaps[p].front().second, "overlaps '" + assembly.parts[overlaps[p].front().second].name + "' by " +
                                                 volume_text(overlaps[p].front().first) + ", its largest overlap"};
    } else {
      const Contact* best = nullptr;  // the largest contact: face before edge before point, then by measure
      for (const Contact& c : check.contacts)
        if ((c.first == p || c.second == p) &&
            (!best || c.kind > best->kind || (c.kind == best->kind && c.measure > best->measure))) best = &c;
      if (best) {
        const size_t other = best->first == p ? best->second : best->first;
        partner = {other, "touches '" + assembly.parts[other].name + "' (" + to_string(best->kind) + " contact), its largest contact"};
      }
    }
    if (!partner) {
      out.unpaired.push_back(assembly.parts[p].name + ": named a retaining ring, but it touches no part");
      continue;
    }
    out.joints.push_back({"threaded", p, partner->first,
                          "'" + assembly.parts[p].name + "' is named a retaining ring and " + partner->second + ": holds it in place"});
  }
  return out;
}

}  // namespace apart
