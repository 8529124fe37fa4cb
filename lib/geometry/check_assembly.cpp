#include "geometry/check_assembly.h"
#include "geometry/box_pairs.h"

#include "core/parallel.h"

#include "core/error.h"
#include "geometry/internal/solid_checks.h"
#include "model/check_topology.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

namespace apart {

struct OverlapMemo::Entry {
  Rational volume;
  std::string where;
};
OverlapMemo::OverlapMemo() = default;
OverlapMemo::~OverlapMemo() = default;

namespace {
// FNV-1a over the mesh's sizes, its triangles and the low limbs of every coordinate's numerator
// and denominator: equal meshes hash equal; the exact comparison decides.
uint64_t mesh_hash(const TriangleMesh& m) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](uint64_t x) { h = (h ^ x) * 1099511628211ull; };
  mix(m.vertices.size()), mix(m.triangles.size());
  for (const auto& t : m.triangles) mix(t[0]), mix((uint64_t(t[1]) << 32) | t[2]);
  for (const Vec3& v : m.vertices)
    for (int k = 0; k < 3; ++k) mix(mpz_get_ui(v[k].get_num_mpz_t())), mix(mpz_get_ui(v[k].get_den_mpz_t()));
  return h;
}
}  // namespace

std::optional<size_t> OverlapMemo::mesh_index(const TriangleMesh& m, uint64_t hash) const {
  const auto [from, to] = meshes_by_hash_.equal_range(hash);
  for (auto it = from; it != to; ++it)
    if (*meshes_[it->second] == m) return it->second;
  return std::nullopt;
}

std::optional<std::pair<Rational, std::string>> OverlapMemo::find(const TriangleMesh& a, const TriangleMesh& b) const {
  const uint64_t ha = mesh_hash(a), hb = mesh_hash(b);
  std::lock_guard<std::mutex> lock(mutex_);
  const std::optional<size_t> ia = mesh_index(a, ha), ib = ia ? mesh_index(b, hb) : std::nullopt;
  if (!ib) return std::nullopt;
  const auto found = entries_.find({*ia, *ib});
  if (found == entries_.end()) return std::nullopt;
  return std::make_pair(found->second->volume, found->second->where);
}

void OverlapMemo::add(const TriangleMesh& a, const TriangleMesh& b, const Rational& volume, const std::string& where) {
  const uint64_t ha = mesh_hash(a), hb = mesh_hash(b);
  std::lock_guard<std::mutex> lock(mutex_);
  auto intern = [&](const TriangleMesh& m, uint64_t h) {
    if (const std::optional<size_t> known = mesh_index(m, h)) return *known;
    meshes_.push_back(std::make_unique<TriangleMesh>(m));
    meshes_by_hash_.emplace(h, meshes_.size() - 1);
    return meshes_.size() - 1;
  };
  const size_t ia = intern(a, ha), ib = intern(b, hb);
  entries_.insert_or_assign(std::make_pair(ia, ib), std::make_unique<Entry>(Entry{volume, where}));
}

namespace {

bool boxes_meet(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (a.max[k] < b.min[k] || b.max[k] < a.min[k]) return false;
  return true;
}

bool box_inside(const Box3& inner, const Box3& outer) {
  for (int k = 0; k < 3; ++k)
    if (inner.min[k] < outer.min[k] || inner.max[k] > outer.max[k]) return false;
  return true;
}

// A short decimal for people; the exact value stays in Overlap::measure.
std::string approximate(const Rational& value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", to_double(value));
  return buffer;
}

class Checker {
 public:
  Checker(const Assembly& a, const CheckOptions& o) : a_(a), o_(o) {}

  AssemblyCheck run() {
    o_.report.progress("check: topology", 0, 1);  // one long step on a million-triangle part
    result_.findings = check_topology(a_);
    o_.report.progress("check: topology", 1, 1);
    for (const Finding& f : result_.findings) unsound_.insert({*a_.find(f.part), static_cast<size_t>(f.solid)});
    if (a_.dimension == 3) run_3();
    else run_2();
    result_.unchecked_solids.assign(unsound_.begin(), unsound_.end());
    result_.pairs_checked = true;
    return std::move(result_);
  }

 private:
  bool sound(size_t part, size_t solid) const { return !unsound_.count({part, solid}); }

  void run_3() {
    size_t triangles = 0, checked = 0;  // progress in triangles: one big part is most of the work
    std::vector<std::pair<size_t, size_t>> solids;  // (part, solid), sound ones, on both cores a few at a time
    for (size_t i = 0; i < a_.parts.size(); ++i)
      for (size_t s = 0; s < a_.parts[i].placed_solids.size(); ++s) {
        triangles += a_.parts[i].placed_solids[s].triangles.size();
        if (sound(i, s)) solids.emplace_back(i, s);
      }
    constexpr size_t kSolidChunk = 8;
    for (size_t from = 0; from < solids.size(); from += kSolidChunk) {
      o_.report.progress("check: self-intersections (triangles)", checked, triangles);
      const size_t to = std::min(solids.size(), from + kSolidChunk);
      std::vector<internal::SelfIntersections> found(to - from);
      parallel_for(to - from, [&](size_t k) {
        found[k] = internal::self_intersections(a_.parts[solids[from + k].first].placed_solids[solids[from + k].second]);
      });
      for (size_t k = 0; k < found.size(); ++k) {
        const auto [i, s] = solids[from + k];
        const auto& self = found[k];
        checked += a_.parts[i].placed_solids[s].triangles.size();
        if (self.pairs == 0) continue;
        result_.findings.push_back({Defect::self_intersection, a_.parts[i].name, static_cast<int>(s), self.where,
                                    std::to_string(self.pairs) + " intersecting face pairs" +
                                        (self.touching == self.pairs ? ", all coplanar with opposite normals: the surface touches itself"
                                         : self.touching ? ", " + std::to_string(self.touching) + " of them coplanar touching"
                                                         : "")});
        unsound_.insert({i, s});
      }
    }
    o_.report.progress("check: self-intersections (triangles)", triangles, triangles);
    std::vector<std::vector<Box3>> boxes(a_.parts.size());
    for (size_t i = 0; i < a_.parts.size(); ++i)
      for (const auto& mesh : a_.parts[i].placed_solids) boxes[i].push_back(bounding_box(mesh));
    if (o_.within_parts)
      for (size_t i = 0; i < a_.parts.size(); ++i) solids_of_one_part_3(i, boxes[i]);
    // Part pairs on every core, a chunk at a time (progress from this thread between chunks);
    // each pair's outcome lands in its own slot and is recorded in pair order, so the result
    // does not depend on the threads.
    std::vector<std::optional<Box3>> part_boxes(a_.parts.size());
    for (size_t i = 0; i < a_.parts.size(); ++i)
      for (const Box3& b : boxes[i]) part_boxes[i] = part_boxes[i] ? union_box(*part_boxes[i], b) : b;
    const std::vector<std::pair<size_t, size_t>> pairs = candidate_pairs(part_boxes);
    // The chunk grows while chunks take under 50 ms (a grid's pairs: 40 us each, and 16 a chunk
    // kept the second core idle half the time) and shrinks past 0.5 s (CAD's corefinements), so
    // progress comes often either way.
    size_t chunk = 16;
    for (size_t from = 0, to = 0; from < pairs.size(); from = to) {
      o_.report.progress("check: part pairs", from, pairs.size());
      to = std::min(pairs.size(), from + chunk);
      std::vector<PairOutcome> outcomes(to - from);
      const auto started = std::chrono::steady_clock::now();
      parallel_for(to - from, [&](size_t k) { outcomes[k] = pair_3(pairs[from + k].first, pairs[from + k].second, boxes); });
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (took < 0.05 && chunk < 8192) chunk *= 2;
      else if (took > 0.5 && chunk > 16) chunk /= 2;
      for (size_t k = 0; k < outcomes.size(); ++k) {
        const auto [i, j] = pairs[from + k];
        if (outcomes[k].volume != 0) report_overlap(i, j, outcomes[k].volume, outcomes[k].where, "volume");
        else add_contact(i, j, outcomes[k].contact);
      }
    }
    if (pairs.empty() && a_.parts.size() > 1)  // the progress says nothing of 0 of 0: a line that the pairs are done
      o_.report.message("check", "part pairs: none whose bounding boxes meet");
    o_.report.progress("check: part pairs", pairs.size(), pairs.size());
  }

  // Solids of one part may touch (a part modelled in bodies, convex pieces) or interpenetrate:
  // listed, not refused (AssemblyCheck::solids_overlaps).
  void solids_of_one_part_3(size_t i, const std::vector<Box3>& boxes) {
    const Part& part = a_.parts[i];
    for (size_t s = 0; s < part.placed_solids.size(); ++s)
      for (size_t t = s + 1; t < part.placed_solids.size(); ++t) {
        if (!sound(i, s) || !sound(i, t) || !boxes_meet(boxes[s], boxes[t])) continue;
        const TriangleMesh &ms = part.placed_solids[s], &mt = part.placed_solids[t];
        if (!box_inside(boxes[s], boxes[t]) && !box_inside(boxes[t], boxes[s]) && !internal::boundaries_meet(ms, mt)) continue;
        const internal::SolidOverlap overlap = internal::overlap_volume(ms, mt);
        if (overlap.volume != 0) result_.solids_overlaps.push_back({i, s, t, overlap.volume, overlap.where});
      }
  }

  struct PairOutcome {
    Rational volume = 0;
    std::string where;
    std::optional<Contact> contact;
  };

  // Reads only: run on several threads at once.
  PairOutcome pair_3(size_t i, size_t j, const std::vector<std::vector<Box3>>& boxes) const {
    const Part &pi = a_.parts[i], &pj = a_.parts[j];
    std::vector<const TriangleMesh*> si, sj;
    PairOutcome out;
    for (size_t s = 0; s < pi.placed_solids.size(); ++s)
      for (size_t t = 0; t < pj.placed_solids.size(); ++t) {
        if (!sound(i, s) || !sound(j, t) || !boxes_meet(boxes[i][s], boxes[j][t])) continue;
        const TriangleMesh &ms = pi.placed_solids[s], &mt = pj.placed_solids[t];
        // Corefinement only where boundaries meet or one box holds the other (nesting).
        bool candidates = box_inside(boxes[i][s], boxes[j][t]) || box_inside(boxes[j][t], boxes[i][s]) ||
                          internal::boundaries_meet(ms, mt);
        if (!candidates) continue;
        internal::SolidOverlap overlap;
        try {
          if (auto known = o_.memo ? o_.memo->find(ms, mt) : std::nullopt) {
            overlap = {known->first, known->second};
          } else {
            overlap = internal::overlap_volume(ms, mt);
            if (o_.memo) o_.memo->add(ms, mt, overlap.volume, overlap.where);
          }
        } catch (const std::exception& e) {  // CGAL's own failures: say which solids, and what helps
          throw InputError(a_.source + ": cannot decide whether '" + pi.name + "' (solid " + std::to_string(s) + ") and '" + pj.name +
                                   "' (solid " + std::to_string(t) + ") overlap: " + e.what() +
                                   " (a `clearance` separates touching solids; `exclude` leaves one out)");
        }
        if (overlap.volume != 0 && out.where.empty()) out.where = overlap.where;
        out.volume += overlap.volume;
        if (overlap.volume == 0) {
          // Each solid once, however many solid pairs it touches.
          if (std::find(si.begin(), si.end(), &ms) == si.end()) si.push_back(&ms);
          if (std::find(sj.begin(), sj.end(), &mt) == sj.end()) sj.push_back(&mt);
        }
      }
    if (out.volume == 0 && o_.contacts && !si.empty()) out.contact = internal::contact_3(si, sj);
    return out;
  }

  void run_2() {
    for (size_t i = 0; i < a_.parts.size() && o_.within_parts; ++i) {
      const auto& polygons = a_.parts[i].placed_polygons;
      for (size_t s = 0; s < polygons.size(); ++s)
        for (size_t t = s + 1; t < polygons.size(); ++t) {
          if (!sound(i, s) || !sound(i, t) || !boxes_meet(polygon_box({polygons[s]}), polygon_box({polygons[t]}))) continue;
          const Rational area = internal::overlap_area({polygons[s]}, {polygons[t]});
          if (area != 0) result_.solids_overlaps.push_back({i, s, t, area, ""});
        }
    }
    std::vector<std::optional<Box3>> part_boxes(a_.parts.size());
    for (size_t i = 0; i < a_.parts.size(); ++i)
      if (!a_.parts[i].placed_polygons.empty()) part_boxes[i] = polygon_box(a_.parts[i].placed_polygons);
    for (const auto& [i, j] : candidate_pairs(part_boxes)) {
        std::vector<Polygon2> pi, pj;
        for (size_t s = 0; s < a_.parts[i].placed_polygons.size(); ++s)
          if (sound(i, s)) pi.push_back(a_.parts[i].placed_polygons[s]);
        for (size_t s = 0; s < a_.parts[j].placed_polygons.size(); ++s)
          if (sound(j, s)) pj.push_back(a_.parts[j].placed_polygons[s]);
        if (pi.empty() || pj.empty() || !boxes_meet(polygon_box(pi), polygon_box(pj))) continue;
        Rational area = internal::overlap_area(pi, pj);
        if (area != 0) {
          report_overlap(i, j, area, "", "area");
          continue;
        }
        if (o_.contacts) add_contact(i, j, internal::contact_2(pi, pj));
      }
  }

  // Part pairs whose boxes may meet (geometry/box_pairs.h), or every pair (CheckOptions::
  // broad_phase off: the reference the broad phase is tested against).
  std::vector<std::pair<size_t, size_t>> candidate_pairs(const std::vector<std::optional<Box3>>& part_boxes) const {
    if (o_.broad_phase) return meeting_box_pairs(part_boxes);
    std::vector<std::pair<size_t, size_t>> all;
    for (size_t i = 0; i < part_boxes.size(); ++i)
      for (size_t j = i + 1; j < part_boxes.size(); ++j) all.emplace_back(i, j);
    return all;
  }

  void report_overlap(size_t i, size_t j, const Rational& measure, const std::string& where, const char* what) {
    const bool intended = std::any_of(a_.annotations.begin(), a_.annotations.end(), [&](const Annotation& an) {
      return explains_overlap(an) && ((an.first == a_.parts[i].name && an.second == a_.parts[j].name) ||
                                       (an.first == a_.parts[j].name && an.second == a_.parts[i].name));
    });
    result_.overlaps.push_back({i, j, measure, where, intended});
    if (intended) return;
    result_.findings.push_back({Defect::overlap, a_.parts[i].name, 0, where,
                                "overlaps '" + a_.parts[j].name + "', " + what + " " + approximate(measure) + " " +
                                    a_.units + (a_.dimension == 3 ? "^3" : "^2")});
  }

  void add_contact(size_t i, size_t j, std::optional<Contact> contact) {
    if (!contact) return;
    contact->first = i, contact->second = j;
    result_.contacts.push_back(*contact);
  }

  const Assembly& a_;
  const CheckOptions& o_;
  AssemblyCheck result_;
  std::set<std::pair<size_t, size_t>> unsound_;
};

}  // namespace

const char* to_string(ContactKind kind) {
  switch (kind) {
    case ContactKind::point: return "point";
    case ContactKind::edge: return "edge";
    case ContactKind::face: return "face";
  }
  return "?";
}

AssemblyCheck check_assembly(const Assembly& assembly, const CheckOptions& options) {
  return Checker(assembly, options).run();
}

}  // namespace apart
