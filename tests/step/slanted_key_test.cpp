// Issue 36's case where continuous cells find a plan the finite sets miss: datasets/slanted-key
// (experiments/make_slanted_key_step.cpp), a key lying loose in a blind pocket slanted along
// (1, 1, 2), under a cover. Derived by hand: the key's lower x face at height z is at
// x = 19 + z/2, the pocket's wall 1 below it (18 + z/2), the upper ones likewise 1 apart. Moved
// by t d (d.z > 0), the key's face at the new height stands t (d.x - d.z/2) off its old line, and
// the pocket holds it until its bottom (z = 6) has passed the block's top (z = 20), t = 14 / d.z:
// the block lets it go exactly where 14 |d.x - d.z/2| <= d.z and 14 |d.y - d.z/2| <= d.z (closed:
// grazing a wall is no collision), a cone of about 4 degrees about (1, 1, 2) that holds no cube
// direction and no plane normal of the model. Moving down or level, the floor or a wall stops it.
#include "blocking/certify.h"
#include "blocking/cone_table.h"
#include "core/error.h"
#include "pipeline/input_defaults.h"
#include "pipeline/pipeline.h"
#include "planning/solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

namespace apart {
namespace {

const std::string kSlantedKey = APART_SOURCE_DIR "/datasets/slanted-key/slanted-key.step";

// How far d is inside the key's cone (positive) or outside it (negative), in units of d's largest
// coordinate; none moving down or level.
std::optional<Rational> inside_the_keys_cone(const Vec3& d) {
  if (d.z <= 0) return std::nullopt;
  const Rational half = d.z / 2, x = abs(d.x - half), y = abs(d.y - half);
  return (d.z - 14 * (x > y ? x : y)) / std::max({abs(d.x), abs(d.y), abs(d.z)});
}
bool block_lets_the_key_go(const Vec3& d) {
  const auto m = inside_the_keys_cone(d);
  return m && *m >= 0;
}
// The file's corners are the doubles OpenCASCADE wrote, and the clearance moves faces by 10^-15:
// the cells on the cone's rim fall either way of the ideal rim. Cells 10^-9 clear of it are argued.
bool on_the_rim(const Vec3& d) {
  const auto m = inside_the_keys_cone(d);
  return m && abs(*m) < Rational(1, 1000000000);
}

PipelineOptions bare_step(const std::string& directions) {
  PipelineOptions o;
  apply_input_defaults(o, bare_step_defaults(kSlantedKey, [](const std::string&) { return false; }, /*planning=*/true));
  o.input.path = kSlantedKey;
  if (directions == "continuous") o.table.directions = DirectionSet::continuous;
  return o;
}

std::vector<std::string> plan_parts(const LoadedProblem& loaded, const Plan& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps) out.push_back(loaded.problem->part_names()[s.part]);
  return out;
}

TEST(StepSlantedKey, TheFiniteDirectionsProveNoPlanAlongThem) {
  const LoadedProblem finite = load_problem(bare_step("cad+cube"));
  ASSERT_TRUE(finite.assembly && finite.problem);
  const BlockingTable& table = *finite.table;
  EXPECT_FALSE(table.continuous());
  const size_t key = *finite.assembly->find("slanted key-1"), block = *finite.assembly->find("block-1");
  for (size_t c = 0; c < table.cell_count(); ++c) {
    const Vec3& d = table.cells()[c].representative;
    EXPECT_FALSE(block_lets_the_key_go(d)) << d << ": no finite direction lies in the key's cone";
    EXPECT_TRUE(table.blockers(key, c, Scope::global).test(block)) << d;
  }
  const SolveResult result = solve_and_validate("bnb", {}, *finite.problem, {});
  EXPECT_FALSE(result.plan);
  EXPECT_TRUE(result.stats.proven_optimal) << "proven: no plan along these directions";
}

TEST(StepSlantedKey, ContinuousCellsFindTheKeysWayOut) {
  const LoadedProblem cells = load_problem(bare_step("continuous"));
  ASSERT_TRUE(cells.assembly && cells.problem);
  const BlockingTable& table = *cells.table;
  ASSERT_TRUE(table.continuous());
  const Assembly& a = *cells.assembly;
  const size_t key = *a.find("slanted key-1"), block = *a.find("block-1"), cover = *a.find("cover-1");
  size_t free_cells = 0;
  for (size_t c = 0; c < table.cell_count(); ++c) {
    const Vec3& d = table.cells()[c].representative;
    const PartSet blockers = table.blockers(key, c, Scope::global);
    if (!on_the_rim(d)) EXPECT_EQ(blockers.test(block), !block_lets_the_key_go(d)) << "cell " << c << " along " << d;
    // Below the cover's face (z = 20) and 2 under it, the key reaches the cover when rising
    // within 45 degrees of vertical; level or down it never does.
    if (d.z <= 0) EXPECT_FALSE(blockers.test(cover)) << d;
    if (d.z > 0 && d.x <= d.z && -d.x <= d.z && d.y <= d.z && -d.y <= d.z) EXPECT_TRUE(blockers.test(cover)) << d;
    free_cells += block_lets_the_key_go(d) && !on_the_rim(d) ? 1 : 0;
  }
  EXPECT_GT(free_cells, 0u) << "the key's cone is cells of the table";
  const SolveResult result = solve_and_validate("bnb", {}, *cells.problem, {});
  ASSERT_TRUE(result.plan) << "continuous cells find the plan the finite set misses";
  EXPECT_EQ(plan_parts(cells, *result.plan), (std::vector<std::string>{"cover-1", "slanted key-1"})) << "the block is the base";
  EXPECT_EQ(result.plan->steps[1].direction, (Vec3{1, 1, 2})) << "the face of the key's cone, read as a person would write it";
  EXPECT_NO_THROW(certify_solution(cells, result));  // the mesh engine at every step's direction
}

// The bare STEP plan's fallback (pipeline/input_defaults.h): after the proof along the finite
// directions, the same assembly on continuous cells, said; past its budget the finite answer
// stands, said, and nothing changes.
TEST(StepSlantedKey, TheFallbackToContinuousCellsHasABudget) {
  const PipelineOptions o = bare_step("cad+cube");
  LoadedProblem loaded = load_problem(o);
  const SolveResult proof = solve_and_validate("bnb", {}, *loaded.problem, {});
  ASSERT_FALSE(proof.plan);
  std::vector<std::string> said;
  Reporter report;
  report.on_message = [&](const std::string&, const std::string& text) { said.push_back(text); };
  EXPECT_THROW(continuous_problem(loaded, o, 1e-9), LimitError);
  EXPECT_FALSE(continuous_cells_after_proof(loaded, proof, o, report, 1e-9));
  EXPECT_FALSE(loaded.table->continuous()) << "nothing changed";
  ASSERT_EQ(said.size(), 2u);
  EXPECT_NE(said[1].find("not done within 1e-09 s: the answer along the CAD and cube directions stands"), std::string::npos) << said[1];
  said.clear();
  ASSERT_TRUE(continuous_cells_after_proof(loaded, proof, o, report));
  EXPECT_TRUE(loaded.table->continuous());
  EXPECT_EQ(loaded.problem->part_names(), (std::vector<std::string>{"block-1", "slanted key-1", "cover-1"}));
  EXPECT_TRUE(loaded.problem->fixed().has(0)) << "the base chosen as when loaded";
  const SolveResult plan = solve_and_validate("bnb", {}, *loaded.problem, {});
  ASSERT_TRUE(plan.plan);
  EXPECT_NO_THROW(certify_solution(loaded, plan));
  // Here the clearance keeps every pair apart: no part needs convex pieces. A touching part that
  // does (the genus-1 block round its peg; the peg is convex) counts against the guard, which no
  // time limit can stop.
  EXPECT_TRUE(parts_to_decompose(*loaded.assembly, ConeTableOptions{}).empty());
  PipelineOptions peg;
  peg.input.path = APART_SOURCE_DIR "/datasets/peg-through-hole/assembly.yaml";
  peg.table.directions = DirectionSet::cube;
  LoadedProblem guarded = load_problem(peg);
  EXPECT_EQ(parts_to_decompose(*guarded.assembly, ConeTableOptions{}), (std::vector<size_t>{0}));
  said.clear();
  EXPECT_FALSE(continuous_cells_after_proof(guarded, proof, peg, report, 30, 10));
  EXPECT_FALSE(guarded.table->continuous());
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("continuous direction cells not tried: touching parts would need their exact convex decomposition"), std::string::npos) << said[0];
  EXPECT_NE(said[0].find("('block' "), std::string::npos) << said[0];
  // No proof, or cells already: nothing to fall back from.
  EXPECT_FALSE(continuous_cells_after_proof(loaded, proof, o, report));
  SolveResult unproven = proof;
  unproven.stats.proven_optimal = false;
  LoadedProblem again = load_problem(o);
  EXPECT_FALSE(continuous_cells_after_proof(again, unproven, o, report));
}

}  // namespace
}  // namespace apart
