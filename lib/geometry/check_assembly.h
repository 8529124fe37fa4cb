// Exact geometric checks of a whole assembly: self-intersections of each solid, interpenetration
// of parts (with the overlap volume, or area in 2D, as measure) and the contacts between touching
// parts (face, edge or point). Touching is normal and decided exactly; overlapping is an error.
//
// The header is free of CGAL; the work happens in separate translation units.
#pragma once

#include "core/report.h"
#include "model/assembly.h"
#include "model/finding.h"

#include <memory>
#include <cstdint>
#include <map>
#include <mutex>
#include <unordered_map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace apart {

enum class ContactKind { point = 0, edge = 1, face = 2 };
const char* to_string(ContactKind kind);

struct Contact {
  size_t first = 0, second = 0;  // part indices, first < second
  ContactKind kind = ContactKind::point;
  double measure = 0;            // face: area (3D) / length (2D); edge: length (3D); point: 0. In assembly units.
  std::string where;             // a point of the contact, for people
  Vec3 point{0, 0, 0};           // the same point, exact
};

struct Overlap {
  size_t first = 0, second = 0;
  Rational measure;              // exact volume (3D) or area (2D) of the intersection, assembly units
  std::string where;
  // Between the two parts of a threaded or fit annotation: the thread (modelled or tessellated
  // as material of both) or the fit is meant to be there. Listed, not a defect (no finding).
  bool intended = false;
};

// Two solids of one part that interpenetrate (a part modelled as overlapping bodies: common in
// CAD). Not a defect: blocking takes the part's union either way; but the part's volume, the sum
// of its solids', counts the overlap twice.
struct SolidsOverlap {
  size_t part = 0, first = 0, second = 0;  // solid indices within the part
  Rational measure;                        // volume (area in 2D), exact
  std::string where;
};

struct AssemblyCheck {
  Findings findings;             // every defect, overlaps included (but intended ones)
  std::vector<SolidsOverlap> solids_overlaps;  // within parts (CheckOptions::within_parts)
  std::vector<Contact> contacts; // touching part pairs (only between solids without defects)
  std::vector<Overlap> overlaps;
  // Solids (part index, solid index) with defects of their own: they were not checked for
  // overlaps or contacts with other parts, since the exact tests need sound solids.
  std::vector<std::pair<size_t, size_t>> unchecked_solids;
  bool pairs_checked = false;    // set by check_assembly: `overlaps` is every overlap of sound solids
  bool valid() const { return findings.empty(); }
};

// Exact overlap volumes of solid pairs already computed, for a later check of the same solids:
// `apart inspect --joints inferred` checks once to infer the joints and once to report, `apart
// plan` once for the joints and once before the mesh engine; on tessellated threads the exact
// volumes are most of the time (CGAL's corefinement). Found by the two meshes' exact equality
// (a clearance or a repair in between makes other meshes: computed anew). Thread-safe.
class OverlapMemo {
 public:
  OverlapMemo();
  ~OverlapMemo();
  struct Entry;
  std::optional<std::pair<Rational, std::string>> find(const TriangleMesh& a, const TriangleMesh& b) const;
  void add(const TriangleMesh& a, const TriangleMesh& b, const Rational& volume, const std::string& where);

 private:
  mutable std::mutex mutex_;
  // Each distinct mesh once, found by a hash of its exact coordinates (a scan comparing meshes
  // was quadratic in the pairs: a 1,000-box grid's 2,700 touching pairs spent 18 % of the check
  // in mpq_equal), and the pairs by the indices of their two meshes. A copy of both meshes per
  // pair was 2.7 kB a pair of cubes: 3.5 GB for the 1.3 million pairs of a 10^5-box grid.
  std::vector<std::unique_ptr<TriangleMesh>> meshes_;
  std::unordered_multimap<uint64_t, size_t> meshes_by_hash_;
  std::map<std::pair<size_t, size_t>, std::unique_ptr<Entry>> entries_;
  std::optional<size_t> mesh_index(const TriangleMesh& m, uint64_t hash) const;
};

struct CheckOptions {
  bool contacts = true;          // classify contacts (the slowest check on tessellated CAD)
  bool within_parts = true;      // solids of one part that interpenetrate (AssemblyCheck::solids_overlaps)
  Reporter report;               // stage "check": part pairs done
  OverlapMemo* memo = nullptr;   // reuse and record exact overlap volumes (none: compute each)
  // Only part pairs whose bounding boxes may meet (geometry/box_pairs.h); off: every pair, the
  // reference for the tests.
  bool broad_phase = true;
};

// Runs the topological checks (model/check_topology.h) and the geometric ones.
AssemblyCheck check_assembly(const Assembly& assembly, const CheckOptions& options = {});

}  // namespace apart
