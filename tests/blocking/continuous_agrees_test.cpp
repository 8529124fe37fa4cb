// Issue 33 item 3: the continuous table, read at every cell's representative and at its probes,
// against the mesh engine at those directions (independent code), on the generator families, on
// the same turned by exact rational rotations (Pythagorean quaternions) and moved onto decimal
// coordinates, on the stick maze with SGAL's kind of pegs, and on random assemblies whose pieces
// are turned by tiny rotations (nearly parallel facets, coordinates of 13 digits beside integer
// ones: both forms of cone in one part pair, what issue 33's false verdicts came from). Rotations
// and translations change no cell structure: the counts and verdicts must be the same.
#include "blocking/certify.h"
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/ndbg_regions.h"
#include "blocking/separation.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "geometry/check_assembly.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>

namespace apart {
namespace {

Mat3 quaternion_rotation(const Rational& w, const Rational& x, const Rational& y, const Rational& z) {
  const Rational n = w * w + x * x + y * y + z * z;
  Mat3 r;
  r.m = {{{(w * w + x * x - y * y - z * z) / n, 2 * (x * y - w * z) / n, 2 * (x * z + w * y) / n},
          {2 * (x * y + w * z) / n, (w * w - x * x + y * y - z * z) / n, 2 * (y * z - w * x) / n},
          {2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n}}};
  return r;
}

// Every solid's vertices through p -> r p + t (the placements stay as they are).
Assembly transformed(Assembly a, const Mat3& r, const Vec3& t, const std::string& what) {
  for (Part& part : a.parts) {
    part.placement.rotation = r * part.placement.rotation;
    part.placement.translation = r * part.placement.translation + t;
  }
  a.source += " " + what;
  place_geometry(a);
  return a;
}

// Half the pieces (chosen at random) shrunk about their centre by 1/10^4 and turned about it by a
// rotation of a few 10^-6 radians: nearly parallel facets, on 13-digit denominators, beside the
// other pieces' integers. Shrinking first keeps every piece inside its old self: no overlap.
Assembly nearly_parallel(std::mt19937& rng, Assembly a) {
  std::uniform_int_distribution<int> small(-3, 3), coin(0, 1);
  const Rational shrink = Rational(9999, 10000);
  for (Part& part : a.parts)
    for (TriangleMesh& solid : part.solids) {
      if (coin(rng) == 0) continue;
      Vec3 centre{0, 0, 0};
      for (const Vec3& v : solid.vertices) centre = centre + v;
      centre = Rational(1, static_cast<long>(solid.vertices.size())) * centre;
      const Mat3 turn = quaternion_rotation(1000000, small(rng), small(rng), 1 + coin(rng));
      for (Vec3& v : solid.vertices) v = turn * (shrink * (v - centre)) + centre;
    }
  a.source += " nearly parallel";
  place_geometry(a);
  return a;
}

// What a rotation or translation leaves unchanged: the NDBG regions (the cells themselves are
// not: the arrangement splits arcs where they cross its identification meridian), the distinct
// blocking graphs, the verdict.
struct Outcome {
  std::map<int, size_t> regions;  // by dimension
  std::set<std::vector<PartSet>> graphs;
  bool separable = false;
};

struct Tally {
  size_t assemblies = 0, cells = 0, probes = 0, comparisons = 0, disagreements = 0;
};

// The continuous table against the mesh engine at every cell and probe; the verdicts.
Outcome compare(const Assembly& a, Tally& tally, size_t every = 1) {
  ConeTableOptions o;
  o.probes = probe_directions(a);
  const BlockingTable table = build_cone_table(a, {}, nullptr, o);
  std::vector<Vec3> directions;
  std::vector<size_t> at;  // the cells compared, then the probes
  for (size_t c = 0; c < table.cell_count(); c += every) directions.push_back(table.cells()[c].representative), at.push_back(c);
  const size_t sampled = at.size();
  for (size_t c = 0; c < table.probes()->cell_count(); ++c) directions.push_back(table.probes()->cells()[c].representative), at.push_back(c);
  const BlockingTable mesh = build_mesh_table(a, directions);
  for (size_t k = 0; k < directions.size(); ++k) {
    const bool probe = k >= sampled;
    const BlockingTable& t = probe ? *table.probes() : table;
    const size_t cell = at[k];
    for (size_t p = 0; p < a.parts.size(); ++p)
      for (Scope s : {Scope::global, Scope::local}) {
        ++tally.comparisons;
        if (t.blockers(p, cell, s) == mesh.blockers(p, k, s)) continue;
        if (++tally.disagreements <= 5)
          ADD_FAILURE() << a.source << (probe ? ": probe " : ": cell ") << cell << " along " << directions[k] << " part "
                        << a.parts[p].name << (s == Scope::global ? " global" : " local") << ": continuous table "
                        << to_string(t.blockers(p, cell, s), t.part_names()) << ", mesh engine " << to_string(mesh.blockers(p, k, s), t.part_names());
      }
  }
  ++tally.assemblies, tally.cells += table.cell_count(), tally.probes += table.probes()->cell_count();
  Outcome out;
  const PartSet all = all_parts(table.part_count());
  for (const NdbgRegion& r : ndbg_regions(table)) ++out.regions[r.dimension];
  for (size_t c = 0; c < table.cell_count(); ++c) {
    std::vector<PartSet> graph;
    for (size_t p = 0; p < table.part_count(); ++p)
      for (Scope s : {Scope::global, Scope::local}) graph.push_back(table.blockers(p, c, s));
    out.graphs.insert(graph);
    out.separable = out.separable || separating_subassembly(table, c, all).has_value();
  }
  return out;
}

void report(const char* name, const Tally& t) {
  std::cout << "[ agree    ] " << name << ": " << t.assemblies << " assemblies, " << t.cells << " cells, " << t.probes << " probes, "
            << t.comparisons << " comparisons, " << t.disagreements << " disagreements\n";
  EXPECT_EQ(t.disagreements, 0u) << name;
}

// The family as generated, turned by two Pythagorean rotations and moved by a decimal vector:
// the same table everywhere, and the same counts and verdicts.
void family(const char* name, const Assembly& a) {
  ASSERT_TRUE(check_assembly(a, CheckOptions{.contacts = false}).valid()) << a.source;
  Tally tally;
  const Outcome as_given = compare(a, tally);
  const Vec3 decimals{parse_rational("0.1234567890123"), parse_rational("-7.25"), parse_rational("3.0000000000001")};
  for (const Assembly& b : {transformed(a, quaternion_rotation(1, 2, 3, 4), {0, 0, 0}, "turned (1, 2, 3, 4)"),
                            transformed(a, quaternion_rotation(5, 1, -2, 3), decimals, "turned (5, 1, -2, 3), moved by decimals")}) {
    const Outcome o = compare(b, tally);
    EXPECT_EQ(o.regions, as_given.regions) << b.source;
    EXPECT_TRUE(o.graphs == as_given.graphs) << b.source << ": " << o.graphs.size() << " distinct graphs, " << as_given.graphs.size() << " as given";
    EXPECT_EQ(o.separable, as_given.separable) << b.source;
  }
  report(name, tally);
}

TEST(ContinuousAgrees, CubeGrid) { family("cube grid 2", datasets::cube_grid(2)); }
TEST(ContinuousAgrees, PlateStack) { family("plate stack 2", datasets::plate_stack(2)); }
TEST(ContinuousAgrees, BoltedPlates) { family("bolted plates 2 x 2", datasets::bolted_plates(2, 2)); }
TEST(ContinuousAgrees, Woodpile) { family("woodpile 4", datasets::woodpile(4, 4)); }
TEST(ContinuousAgrees, LogCabin) { family("log cabin 2", datasets::log_cabin(2)); }

// SGAL's kind of pegs: a box of integers and sectors and pegs of 15-digit decimals in one stick.
// Before the fix of masked_cones this failed at its first cells (box contacts lost). The mesh
// engine costs about 30 ms a direction here and the table has 42,494 cells: every 40th cell is
// compared (and every probe), the verdict is read off all of them.
TEST(ContinuousAgrees, StickMazeWithLooseDecimalPegsIsInterlocked) {
  Tally tally;
  const Outcome o = compare(datasets::stick_maze(4, true, datasets::PegFit::loose_decimal), tally, 40);
  EXPECT_FALSE(o.separable) << "interlocked";
  EXPECT_GT(tally.cells, 40000u);
  report("stick maze, loose decimal 4-gon pegs (every 40th cell)", tally);
}

TEST(ContinuousAgrees, RandomPiecesWithNearlyParallelFacets) {
  std::mt19937 rng(33);
  Tally tally;
  for (int k = 0; k < 24; ++k) {
    Assembly a = nearly_parallel(rng, datasets::random_assembly(rng, {3 + k % 4, 2 + k % 3, k % 2 == 0, k % 3 == 1}));
    ASSERT_TRUE(check_assembly(a, CheckOptions{.contacts = false}).valid()) << a.source << " " << k;
    compare(a, tally);
  }
  report("random pieces, nearly parallel facets", tally);
}

// Issue 36 item 2 on tessellated parts (boundary patches, not convex pieces): the cylinders
// family as a CAD export gives it, in a row (apart) and stacked (touching: convex pieces there).
TEST(ContinuousAgrees, TessellatedCylinders) {
  family("cylinders 3 x 12 sides, row", datasets::cylinders(3, 12, datasets::CylinderLayout::row));
  family("cylinders 3 x 12 sides, stack", datasets::cylinders(3, 12, datasets::CylinderLayout::stack));
}

// A prism over a random star-shaped polygon about (cx, cy) (k corners at random radii, six
// decimal places), from z0 to z1: not convex, each cap a fan from its centre, outward.
TriangleMesh star_prism(std::mt19937& rng, double cx, double cy, int k, const Rational& z0, const Rational& z1) {
  std::uniform_real_distribution<double> radius(1.0, 4.0);
  auto six_places = [](double x) { return Rational(static_cast<long>(std::llround(x * 1e6)), 1000000); };
  std::vector<double> r(static_cast<size_t>(k));
  for (double& x : r) x = radius(rng);
  TriangleMesh m;
  for (const Rational& z : {z0, z1}) {
    m.vertices.push_back({six_places(cx), six_places(cy), z});
    for (int i = 0; i < k; ++i) {
      const double a = 2 * M_PI * i / k;
      m.vertices.push_back({six_places(cx + r[static_cast<size_t>(i)] * std::cos(a)), six_places(cy + r[static_cast<size_t>(i)] * std::sin(a)), z});
    }
  }
  const auto n = static_cast<uint32_t>(k), top = n + 1;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t a = 1 + i, b = 1 + (i + 1) % n;
    m.triangles.push_back({0, b, a});                  // bottom, facing down
    m.triangles.push_back({top, top + a, top + b});    // top, facing up
    m.triangles.push_back({a, b, top + b});            // side
    m.triangles.push_back({a, top + b, top + a});
  }
  return m;
}

// Random tessellated assemblies: star prisms on a jittered grid (9 apart, radii up to 4: they
// never meet), of random heights and stacked levels, some in a part of two; turned and moved as
// the families are. Pairs apart: the patches' unions against the mesh engine at every cell.
TEST(ContinuousAgrees, RandomTessellatedStarPrisms) {
  std::mt19937 rng(36);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  std::uniform_int_distribution<int> corners(5, 9), height(2, 6), level(0, 3), parts_of(2, 4), two(0, 2);
  Tally tally;
  for (int trial = 0; trial < 6; ++trial) {
    Assembly a;
    const int parts = parts_of(rng);
    for (int p = 0; p < parts; ++p) {
      Part part;
      part.name = "star_" + std::to_string(p + 1);
      const int solids = two(rng) == 0 ? 2 : 1;
      for (int s = 0; s < solids; ++s) {
        const int cell = p * 2 + s;
        const Rational z0 = 7 * level(rng);
        part.solids.push_back(star_prism(rng, 9.0 * (cell % 3) + jitter(rng), 9.0 * (cell / 3) + jitter(rng), corners(rng), z0, z0 + height(rng)));
      }
      a.parts.push_back(std::move(part));
    }
    a.source = "random star prisms " + std::to_string(trial);
    place_geometry(a);
    ASSERT_TRUE(check_assembly(a, CheckOptions{.contacts = false}).valid()) << a.source;
    compare(a, tally);
    compare(transformed(a, quaternion_rotation(2, 1, -1, 3), {parse_rational("0.25"), 0, parse_rational("-1.5")}, "turned (2, 1, -1, 3)"), tally);
  }
  report("random tessellated star prisms", tally);
}

}  // namespace
}  // namespace apart
