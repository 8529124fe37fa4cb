#include "geometry/joints.h"

#include "geometry/coaxial_fits.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <cctype>
#include <map>
#include <optional>
#include <regex>
#include <set>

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
  // M3x8, M2.5x6: a screw's size, as a word of its own; ST2.2 x 6.5: a tapping screw's (ISO 1478).
  static const std::regex metric("(^|[^a-z0-9.])m[0-9]+(\\.[0-9]+)?x[0-9]+(\\.[0-9]+)?($|[^a-z0-9.])");
  static const std::regex tapping("(^|[^a-z0-9.])st[0-9]+(\\.[0-9]+)? ?x ?[0-9]+(\\.[0-9]+)?($|[^a-z0-9.])");
  static const std::map<std::string, FastenerRole> standards = {
      {"4032", FastenerRole::nut},   {"4035", FastenerRole::nut},   {"934", FastenerRole::nut},    {"985", FastenerRole::nut},
      {"439", FastenerRole::nut},    {"4762", FastenerRole::screw}, {"4017", FastenerRole::screw}, {"4014", FastenerRole::screw},
      {"7380", FastenerRole::screw}, {"10642", FastenerRole::screw}, {"912", FastenerRole::screw}, {"933", FastenerRole::screw},
      {"931", FastenerRole::screw},  {"7991", FastenerRole::screw}, {"7985", FastenerRole::screw}, {"471", FastenerRole::retainer},
      {"472", FastenerRole::retainer}, {"6799", FastenerRole::retainer},
      // Machine screws with slotted, cross or hexalobular drives, set screws, and tapping screws
      // (ISO 7049 = DIN 7981, pan head: the MiniSB ADXL mount's "DIN EN ISO 7049 - ST2.2 x 6.5").
      {"1207", FastenerRole::screw}, {"1580", FastenerRole::screw}, {"2009", FastenerRole::screw}, {"7045", FastenerRole::screw},
      {"7046", FastenerRole::screw}, {"7047", FastenerRole::screw}, {"14579", FastenerRole::screw}, {"14580", FastenerRole::screw},
      {"14583", FastenerRole::screw}, {"84", FastenerRole::screw}, {"85", FastenerRole::screw}, {"963", FastenerRole::screw},
      {"965", FastenerRole::screw}, {"4026", FastenerRole::screw}, {"4027", FastenerRole::screw}, {"4028", FastenerRole::screw},
      {"4029", FastenerRole::screw}, {"913", FastenerRole::screw}, {"914", FastenerRole::screw}, {"915", FastenerRole::screw},
      {"916", FastenerRole::screw}, {"7049", FastenerRole::screw}, {"7050", FastenerRole::screw}, {"7051", FastenerRole::screw},
      {"1481", FastenerRole::screw}, {"1482", FastenerRole::screw}, {"1483", FastenerRole::screw}, {"1479", FastenerRole::screw},
      {"14585", FastenerRole::screw}, {"14586", FastenerRole::screw}, {"14587", FastenerRole::screw}, {"7981", FastenerRole::screw},
      {"7982", FastenerRole::screw}, {"7983", FastenerRole::screw}, {"7976", FastenerRole::screw}};
  // Retaining rings: the words run together in CAD names ("Φ10Circlip"), so as parts of words.
  static const char* rings[] = {"circlip", "sicherungsring", "seeger", "retainingring", "retaining ring", "snap ring", "snapring",
                                "e-clip", "eclip", "circlips"};
  const std::string lowered = lower(name);
  // Inserts first: their names carry the thread size ("M3x5.7 heat set insert") and "screw insert".
  static const char* inserts[] = {"heat set insert", "heat-set insert", "heatset", "threaded insert", "gewindeeinsatz", "helicoil",
                                  "einschmelzmutter", "inserto roscado"};
  for (const char* i : inserts)
    if (lowered.find(i) != std::string::npos) return FastenerRole::insert;
  for (const std::string& x : words(name))
    if (x == "insert" || x == "inserts") return FastenerRole::insert;
  for (const char* r : rings)
    if (lowered.find(r) != std::string::npos) return FastenerRole::retainer;
  const std::vector<std::string> w = words(name);
  // A word naming what the part is for after the fastener's word: a screw spacer, a nut cover.
  static const char* for_fasteners[] = {"spacer", "spacers", "standoff", "cover", "cap", "holder", "guide", "boss", "sleeve",
                                        "hole", "trap", "driver", "abstandshalter"};
  auto named_for = [&](size_t i) {
    for (size_t k = i + 1; k < w.size(); ++k)
      for (const char* f : for_fasteners)
        if (w[k] == f) return true;
    return false;
  };
  for (size_t i = 0; i < w.size(); ++i) {
    for (const char* n : nuts)
      if (w[i] == n) return named_for(i) ? FastenerRole::none : FastenerRole::nut;
    for (const char* s : screws)
      if (w[i] == s) return named_for(i) ? FastenerRole::none : FastenerRole::screw;
  }
  for (size_t i = 0; i + 1 < w.size(); ++i)  // "ISO 4762", "DIN 934"
    if (w[i] == "iso" || w[i] == "din" || w[i] == "en") {
      auto it = standards.find(w[i + 1]);
      if (it != standards.end()) return it->second;
    }
  if (std::regex_search(lowered, metric) || std::regex_search(lowered, tapping)) return FastenerRole::screw;
  return FastenerRole::none;
}

bool spring_clip_name(const std::string& name) {
  if (fastener_role(name) != FastenerRole::none) return false;
  static const char* clips[] = {"clip", "clips", "springclip", "klammer", "federklammer", "halteklammer", "agrafe", "molla",
                                "fermaglio", "grapa", "presilha"};
  for (const std::string& w : words(name))
    for (const char* c : clips)
      if (w == c) return true;
  return false;
}

bool board_name(const std::string& name) {
  // A word after the board's naming what the part is for makes it no board ("PCB spacer").
  static const char* for_boards[] = {"spacer", "spacers", "standoff", "holder", "mount", "cover", "case", "clip", "bracket", "frame"};
  const std::vector<std::string> w = words(name);
  for (size_t i = 0; i < w.size(); ++i)
    if (w[i] == "pcb" || w[i] == "pcba" || w[i] == "board" || w[i] == "platine" || w[i] == "leiterplatte") {
      for (size_t k = i + 1; k < w.size(); ++k)
        for (const char* f : for_boards)
          if (w[k] == f) return false;
      return true;
    }
  return false;
}

namespace {

// The fits of a part as a shaft or as a bore, tightest first (geometry/coaxial_fits.h).
std::vector<const CoaxialFit*> fits_of(const std::vector<CoaxialFit>& fits, size_t part, bool as_shaft) {
  std::vector<const CoaxialFit*> out;
  for (const CoaxialFit& f : fits)
    if ((as_shaft ? f.shaft : f.bore) == part) out.push_back(&f);
  std::stable_sort(out.begin(), out.end(), [](const CoaxialFit* a, const CoaxialFit* b) {
    const double da = a->shaft_radius - a->bore_radius, db = b->shaft_radius - b->bore_radius;
    return a->kind != b->kind ? a->kind < b->kind : da > db;
  });
  return out;
}

bool binding(const CoaxialFit& f) { return f.kind != FitKind::clearance; }  // a thread or a press fit

// "M6" in a name ("MK8 nozzle M6", "PC4-M6 coupler", "heat break M6/M7"), as a word of its own,
// whose nominal radius (half the size) is `radius` to a thousandth: that size.
std::optional<std::string> thread_size_of(const std::string& part_name, double radius) {
  static const std::regex size("(^|[^a-z0-9.])m([0-9]+(\\.[0-9]+)?)(?=$|[^a-z0-9.x])");
  const std::string lowered = lower(part_name);
  for (std::sregex_iterator it(lowered.begin(), lowered.end(), size), end; it != end; ++it) {
    const double nominal = std::stod((*it)[2].str()) / 2;
    if (std::abs(nominal - radius) <= 1e-3 * nominal) return "M" + (*it)[2].str();
  }
  return std::nullopt;
}
bool takes_screws(FastenerRole r) { return r == FastenerRole::none || r == FastenerRole::insert; }  // a tapped part, or an insert

// The sense in which a fastener comes out along its fit's axis (+1 along fit.axis, -1 against,
// 0 where nothing tells). A head says it: the fastener's widest cylinder on that axis (a screw's
// head lies on its way out, through a tapped or a clearance hole alike), or for a nut the bolt's
// (the nut comes off away from it). Without a head (a part modelled as its head only, in a
// counterbore), the held part's material near the axis: it comes out where the held part ends
// sooner (the open side of the counterbore, not the body beneath it).
int unscrew_sense(const Assembly& assembly, const CoaxialFit& fit, size_t fastener, size_t held) {
  const auto& a = fit.axis;
  const double middle = (fit.from + fit.to) / 2;
  const bool screw = fit.shaft == fastener;
  const Part& with_head = assembly.parts[screw ? fastener : held];
  const CadCylinder* head = nullptr;
  for (const CadCylinder& c : with_head.cylinders) {
    if (!c.outer || c.radius <= fit.shaft_radius + kFitTolerance) continue;
    if (!on_axis(fit, c)) continue;
    if (!head || c.radius > head->radius) head = &c;
  }
  if (head) {
    const double sense = head->axis[0] * a[0] + head->axis[1] * a[1] + head->axis[2] * a[2] > 0 ? 1 : -1;
    const double t = along_axis(fit, head->origin) + sense * (head->from + head->to) / 2;
    if (std::abs(t - middle) > kFitTolerance) return (t > middle) == screw ? 1 : -1;
  }
  double beyond_plus = 0, beyond_minus = 0;  // how far the held part's material near the axis reaches past the fit
  for (const TriangleMesh& mesh : assembly.parts[held].placed_solids)
    for (const Vec3& v : mesh.vertices) {
      const std::array<double, 3> p{to_double(v.x), to_double(v.y), to_double(v.z)};
      if (from_axis(fit, p) > 2 * fit.bore_radius) continue;
      const double t = along_axis(fit, p);
      beyond_plus = std::max(beyond_plus, t - fit.to), beyond_minus = std::max(beyond_minus, fit.from - t);
    }
  if (std::abs(beyond_plus - beyond_minus) <= kFitTolerance) return 0;
  return beyond_plus < beyond_minus ? 1 : -1;
}

// The fit's axis, exact, in the sense the fastener comes out; none where nothing tells.
std::optional<Vec3> unscrew_axis(const Assembly& assembly, const CoaxialFit& fit, size_t fastener, size_t held) {
  const int s = unscrew_sense(assembly, fit, fastener, held);
  if (s == 0) return std::nullopt;
  return direction_from_cad(s * fit.axis[0], s * fit.axis[1], s * fit.axis[2]);
}

Rational part_volume(const Part& part) {
  Rational v = 0;
  for (const TriangleMesh& mesh : part.placed_solids) v += six_signed_volume(mesh);
  return v;
}

}  // namespace

JointInference infer_joints(const Assembly& assembly, const AssemblyCheck& check) {
  JointInference out;
  const size_t n = assembly.parts.size();
  // An interference fit is material of both parts in one place: where the exact check decided the
  // pair and found no overlap, the cylinders face each other across other material (a housing's
  // outside and a casing's bore inside it), not a fit, and are dropped.
  std::vector<bool> checked(n, true);
  for (const auto& [part, solid] : check.unchecked_solids) checked[part] = false;
  std::set<std::pair<size_t, size_t>> overlapping;
  for (const Overlap& o : check.overlaps) overlapping.insert({std::min(o.first, o.second), std::max(o.first, o.second)});
  std::vector<CoaxialFit> fits = coaxial_fits(assembly);
  std::erase_if(fits, [&](const CoaxialFit& f) {
    return f.kind == FitKind::interference && check.pairs_checked && checked[f.shaft] && checked[f.bore] &&
           !overlapping.count({std::min(f.shaft, f.bore), std::max(f.shaft, f.bore)});
  });
  std::vector<FastenerRole> role(n);
  for (size_t p = 0; p < n; ++p)  // a unit of overlapping parts is no fastener, whatever its members' names
    role[p] = assembly.unit_named(assembly.parts[p].name) ? FastenerRole::none : fastener_role(assembly.parts[p].name);
  auto name = [&](size_t p) { return "'" + assembly.parts[p].name + "'"; };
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
  auto overlap_with = [&](size_t p, size_t q) -> std::string {
    for (const auto& [volume, other] : overlaps[p])
      if (other == q) return "; it overlaps " + name(q) + " by " + volume_text(volume);
    return "";
  };
  // Nuts: the B-rep's thread fit (the nut's bore on a shaft), else the largest overlap.
  std::vector<bool> has_nut(n, false);
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::nut) continue;
    std::optional<std::pair<size_t, std::string>> partner;
    const CoaxialFit* fit = nullptr;
    for (const CoaxialFit* f : fits_of(fits, p, false))
      if (binding(*f) && role[f->shaft] != FastenerRole::nut) {
        partner = {f->shaft, name(p) + " is named a nut and the B-rep puts it on " + name(f->shaft) + ": " + describe(*f, assembly) +
                                 overlap_with(p, f->shaft) + ": screwed on it"};
        fit = f;
        break;
      }
    if (!partner) {
      auto o = std::find_if(overlaps[p].begin(), overlaps[p].end(), [&](const auto& x) { return role[x.second] != FastenerRole::nut; });
      if (o != overlaps[p].end())
        partner = {o->second, name(p) + " is named a nut and overlaps " + name(o->second) + " by " + volume_text(o->first) +
                                  ", its largest overlap: screwed on it"};
    }
    if (!partner) {
      out.unpaired.push_back(assembly.parts[p].name + ": named a nut, but neither the B-rep nor an overlap puts it on a part");
      continue;
    }
    has_nut[partner->first] = true;
    out.joints.push_back({"threaded", p, partner->first, partner->second, fit ? unscrew_axis(assembly, *fit, p, partner->first) : std::nullopt});
  }
  // Screws and bolts without a nut: a thread fit in a part's bore (screwed into it), else the
  // longest clearance hole it passes (its thread not modelled: the part it runs furthest through,
  // screwed into it or clamping it; a head in a counterbore), else the largest overlap.
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::screw || has_nut[p]) continue;  // a bolt with a nut: the nut holds it
    const std::vector<const CoaxialFit*> mine = fits_of(fits, p, true);
    std::optional<std::pair<size_t, std::string>> partner;
    const CoaxialFit* fit = nullptr;
    for (const CoaxialFit* f : mine)
      if (binding(*f) && takes_screws(role[f->bore])) {
        fit = f;
        std::string through;
        for (const CoaxialFit* g : mine)
          if (g->kind == FitKind::clearance && g->bore != f->bore) through += (through.empty() ? "" : ", ") + name(g->bore);
        partner = {f->bore, name(p) + " is named a screw or bolt, has no nut, and the B-rep puts its thread in " + name(f->bore) + ": " +
                                describe(*f, assembly) + overlap_with(p, f->bore) + ": screwed into it" +
                                (through.empty() ? "" : " (through a clearance hole of " + through + ", which it clamps)")};
        break;
      }
    if (!partner) {
      for (const CoaxialFit* f : mine)
        if (takes_screws(role[f->bore]) && (!fit || f->length > fit->length)) fit = f;
      if (fit)
        partner = {fit->bore, name(p) + " is named a screw or bolt, has no nut and no thread fit, and the B-rep runs it furthest through a "
                                        "hole of " + name(fit->bore) + ": " + describe(*fit, assembly) + overlap_with(p, fit->bore) +
                                  ": held while it is in (screwed into it or clamped by it)"};
    }
    if (!partner) {
      auto o = std::find_if(overlaps[p].begin(), overlaps[p].end(), [&](const auto& x) { return takes_screws(role[x.second]); });
      if (o != overlaps[p].end())
        partner = {o->second, name(p) + " is named a screw or bolt, has no nut, and overlaps " + name(o->second) + " by " +
                                  volume_text(o->first) + ", its largest overlap: held while it is in (screwed into it or clamped by it)"};
    }
    if (!partner) {
      out.unpaired.push_back(assembly.parts[p].name + ": named a screw or bolt, but neither the B-rep's cylinders nor an overlap puts it "
                                                      "in a part (a modelled clearance, or its partner was not checked)");
      continue;
    }
    // The axis from a fit with the held part, whichever evidence chose it (the tightest first).
    if (!fit || fit->bore != partner->first) {
      fit = nullptr;
      for (const CoaxialFit* f : mine)
        if (f->bore == partner->first) {
          fit = f;
          break;
        }
    }
    out.joints.push_back({"threaded", p, partner->first, partner->second, fit ? unscrew_axis(assembly, *fit, p, partner->first) : std::nullopt});
  }
  // Retaining rings: the coaxial part whose cylinder is nearest the ring's (its groove), else the
  // largest overlap, else the largest contact.
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::retainer) continue;
    std::optional<std::pair<size_t, std::string>> partner;
    const CoaxialFit* groove = nullptr;
    for (const CoaxialFit& f : fits)
      if ((f.shaft == p) != (f.bore == p) &&
          (!groove || std::abs(f.shaft_radius - f.bore_radius) < std::abs(groove->shaft_radius - groove->bore_radius)))
        groove = &f;
    if (groove) {
      const size_t other = groove->shaft == p ? groove->bore : groove->shaft;
      partner = {other, "sits in a groove of " + name(other) + " by the B-rep: " + describe(*groove, assembly)};
    } else if (!overlaps[p].empty()) {
      partner = {overlaps[p].front().second, "overlaps " + name(overlaps[p].front().second) + " by " +
                                                 volume_text(overlaps[p].front().first) + ", its largest overlap"};
    } else {
      const Contact* best = nullptr;  // the largest contact: face before edge before point, then by measure
      for (const Contact& c : check.contacts)
        if ((c.first == p || c.second == p) &&
            (!best || c.kind > best->kind || (c.kind == best->kind && c.measure > best->measure))) best = &c;
      if (best) {
        const size_t other = best->first == p ? best->second : best->first;
        partner = {other, "touches " + name(other) + " (" + to_string(best->kind) + " contact), its largest contact"};
      }
    }
    if (!partner) {
      out.unpaired.push_back(assembly.parts[p].name + ": named a retaining ring, but it touches no part");
      continue;
    }
    // Spread with pliers, a ring in its groove slides off the shaft's free end: away from the
    // shaft's widest coaxial cylinder (its shoulder or body), as a nut leaves its bolt's head.
    std::optional<Vec3> axis;
    if (groove) axis = unscrew_axis(assembly, *groove, p, partner->first);
    out.joints.push_back({"threaded", p, partner->first, name(p) + " is named a retaining ring and " + partner->second + ": holds it in place", axis});
  }
  // Inserts: seated in the part whose bore their outer cylinder fits (interference or nominal,
  // the tightest), else in their largest overlap. An insert stays in its host unless heated or
  // pressed out along its axis, from the hole's open side: a fit with that axis (where the B-rep
  // gives one), the overlap intended, and the tool "heat".
  for (size_t p = 0; p < n; ++p) {
    if (role[p] != FastenerRole::insert) continue;
    const CoaxialFit* seat = nullptr;
    for (const CoaxialFit* f : fits_of(fits, p, true))
      if (binding(*f) && role[f->bore] == FastenerRole::none) {
        seat = f;
        break;
      }
    std::optional<size_t> host;
    std::string evidence;
    if (seat) {
      host = seat->bore;
      evidence = name(p) + " is named an insert and the B-rep seats it in " + name(*host) + ": " + describe(*seat, assembly) +
                 overlap_with(p, *host);
    } else {
      auto o = std::find_if(overlaps[p].begin(), overlaps[p].end(), [&](const auto& x) { return role[x.second] == FastenerRole::none; });
      if (o != overlaps[p].end()) {
        host = o->second;
        evidence = name(p) + " is named an insert and overlaps " + name(*host) + " by " + volume_text(o->first) + ", its largest overlap";
      }
    }
    if (!host) {
      out.unpaired.push_back(assembly.parts[p].name + ": named an insert, but neither the B-rep's cylinders nor an overlap seats it in a part");
      continue;
    }
    std::optional<Vec3> axis = seat ? unscrew_axis(assembly, *seat, p, *host) : std::nullopt;
    InferredJoint joint{"fit", p, *host,
                        evidence + ": it leaves only along its axis" + (axis ? "" : " (the B-rep does not say which way)") + ", heated out",
                        axis};
    joint.seat = evidence;
    out.joints.push_back(std::move(joint));
  }
  // Parts screwed in that are no fasteners (a nozzle into its heater block, a heat break, a
  // pneumatic coupler): a thread size in the name, M6, whose nominal radius is the radius of a
  // cylinder the B-rep has in a binding fit (a tap-drill bore). Either part unscrews from the
  // other, along the axis: a fit, with a wrench.
  std::set<const CoaxialFit*> screwed_in;
  for (const CoaxialFit& f : fits) {
    if (!binding(f) || role[f.shaft] != FastenerRole::none || role[f.bore] != FastenerRole::none) continue;
    const std::optional<std::string> size = thread_size_of(assembly.parts[f.shaft].name, f.shaft_radius);
    if (!size) continue;
    screwed_in.insert(&f);
    out.joints.push_back({"fit", f.shaft, f.bore,
                          name(f.shaft) + " carries the thread " + *size + " in its name and the B-rep has its " + *size +
                              " cylinder in " + name(f.bore) + ": " + describe(f, assembly) + overlap_with(f.shaft, f.bore) +
                              ": screwed into it, unscrewed along the axis with a wrench",
                          unscrew_axis(assembly, f, f.shaft, f.bore), true, "wrench"});
  }
  // Press fits: an interference fit between two parts neither named a fastener (a bearing on its
  // shaft or in its bore, a bushing, a dowel pin). The smaller part (exact volume) is the one
  // pressed out, with a press.
  for (const CoaxialFit& f : fits) {
    if (f.kind != FitKind::interference || role[f.shaft] != FastenerRole::none || role[f.bore] != FastenerRole::none ||
        screwed_in.count(&f))
      continue;
    const bool shaft_smaller = part_volume(assembly.parts[f.shaft]) <= part_volume(assembly.parts[f.bore]);
    const size_t pressed = shaft_smaller ? f.shaft : f.bore, seat = shaft_smaller ? f.bore : f.shaft;
    std::string unconfirmed;
    for (size_t p : {f.shaft, f.bore})
      if (!check.pairs_checked || !checked[p]) unconfirmed = " (not confirmed by an overlap: " + name(p) + " was not checked)";
    // Out of the seat as a nut leaves its bolt or a screw its hole: towards the pressed part's
    // collar (its widest coaxial cylinder), else out of the seat's open side.
    out.joints.push_back({"press_fit", pressed, seat,
                          "the B-rep has " + describe(f, assembly) + overlap_with(f.shaft, f.bore) + unconfirmed + ": " + name(pressed) +
                              ", the smaller, is pressed out along the axis with a press",
                          unscrew_axis(assembly, f, pressed, seat), unconfirmed.empty()});
  }
  return out;
}

const Assembly::DroppedJoint* dropped_by(const Assembly& assembly, const InferredJoint& joint) {
  const std::string &a = assembly.parts[joint.fastener].name, &b = assembly.parts[joint.held].name;
  for (const Assembly::DroppedJoint& d : assembly.dropped_joints)
    if ((d.first == a && d.second == b) || (d.first == b && d.second == a)) return &d;
  return nullptr;
}

}  // namespace apart
