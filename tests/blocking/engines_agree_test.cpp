// Property test: the cone engine and the mesh engine, which share no code, give the same blocking
// (global and local) on random assemblies at every cell representative and at random directions.
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"

#include "geometry/check_assembly.h"
#include "datasets/random_cells.h"

#include <gtest/gtest.h>

#include <iostream>

namespace apart {
namespace {

struct Tally {
  size_t assemblies = 0, directions = 0, comparisons = 0, disagreements = 0, blocked = 0;
};

void compare(const Assembly& a, const std::vector<Vec3>& directions, Tally& tally) {
  BlockingTable cones = build_cone_table(a, directions);
  BlockingTable meshes = build_mesh_table(a, directions);
  for (size_t c = 0; c < directions.size(); ++c)
    for (size_t p = 0; p < a.parts.size(); ++p)
      for (Scope s : {Scope::global, Scope::local}) {
        ++tally.comparisons;
        tally.blocked += cones.blockers(p, c, s).count();
        if (cones.blockers(p, c, s) != meshes.blockers(p, c, s)) {
          ++tally.disagreements;
          ADD_FAILURE() << "direction " << to_string(directions[c]) << " part " << a.parts[p].name
                        << (s == Scope::global ? " global" : " local") << ": cones "
                        << to_string(cones.blockers(p, c, s), cones.part_names()) << " meshes "
                        << to_string(meshes.blockers(p, c, s), meshes.part_names());
        }
      }
  tally.directions += directions.size();
  ++tally.assemblies;
}

void run_family(const char* name, datasets::RandomAssemblyOptions options, int count, unsigned seed) {
  std::mt19937 rng(seed);
  Tally tally;
  for (int k = 0; k < count; ++k) {
    options.cells = 3 + k % 4;
    options.parts = 2 + k % 3;
    Assembly a = datasets::random_assembly(rng, options);
    ASSERT_TRUE(check_assembly(a, CheckOptions{.contacts = false}).valid()) << name << " assembly " << k;
    std::vector<Vec3> directions;
    BlockingTable continuous = build_cone_table(a);
    for (const DirectionCell& cell : continuous.cells()) directions.push_back(cell.representative);
    for (int r = 0; r < 50; ++r) directions.push_back(datasets::random_direction(rng, 6));
    compare(a, directions, tally);
  }
  std::cout << "[ engines  ] " << name << ": " << tally.assemblies << " assemblies, " << tally.directions
            << " directions, " << tally.comparisons << " comparisons (" << tally.blocked << " blockers), "
            << tally.disagreements << " disagreements\n";
  EXPECT_EQ(tally.disagreements, 0u);
}

TEST(EnginesAgree, TouchingBoxes) { run_family("touching boxes", {5, 4, true, false}, 60, 1); }
TEST(EnginesAgree, RandomConvexCells) { run_family("random convex cells", {5, 4, false, false}, 60, 2); }
TEST(EnginesAgree, NonConvexPartsUnderRationalRotations) { run_family("rotated", {5, 3, false, true}, 50, 3); }
TEST(EnginesAgree, RotatedBoxes) { run_family("rotated boxes", {5, 3, true, true}, 40, 4); }

}  // namespace
}  // namespace apart
