// Certificates of the exact engine's verdicts (blocking/certify.h, issue 33): a verdict is the
// mesh engine's too, or an internal error naming the cell. A table is corrupted on purpose
// (one blocker taken away, one added) to show that a wrong cell never becomes a verdict.
#include "blocking/certify.h"

#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "model/assembly_io.h"
#include "pipeline/pipeline.h"
#include "pipeline/plan_check.h"
#include "pipeline/assembly_problem.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

std::string certification_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CertificationError& e) {
    return e.what();
  }
  return "";
}

// Continuous cells probed as the pipeline probes them.
BlockingTable probed_table(const Assembly& a) {
  ConeTableOptions o;
  o.probes = probe_directions(a);
  return build_cone_table(a, {}, nullptr, o);
}

// The first cell where `part` is blocked globally by someone, and that blocker.
std::pair<size_t, size_t> a_blocked_cell(const BlockingTable& t, size_t part) {
  for (size_t c = 0; c < t.cell_count(); ++c) {
    const PartSet b = t.blockers(part, c, Scope::global);
    if (b.any()) return {c, b.find_first()};
  }
  ADD_FAILURE() << "no blocked cell";
  return {0, 0};
}

TEST(Certify, TheTablesCellsAndProbesAreTheMeshEnginesOnAnInterlockedAssembly) {
  const Assembly a = load_assembly(test::dataset("interlocked-three/assembly.yaml"));
  const BlockingTable t = probed_table(a);
  ASSERT_TRUE(certifiable(a, t));
  ASSERT_TRUE(t.probes());
  EXPECT_EQ(t.probes()->cell_count(), 26u);
  std::vector<size_t> all(t.cell_count());
  for (size_t c = 0; c < all.size(); ++c) all[c] = c;
  EXPECT_EQ(certify_cells(a, t, all, "every cell").cells, t.cell_count());
  EXPECT_EQ(certify_probes(a, t).probes, 26u);
  const SeparationVerdicts v = certified_verdicts(a, t, false);
  EXPECT_FALSE(v.separation);
  ASSERT_TRUE(v.certificate);
  EXPECT_EQ(v.certificate->probes, 26u);
}

TEST(Certify, ACorruptedCellIsAnInternalErrorNamingItNotAVerdict) {
  const Assembly a = load_assembly(test::dataset("interlocked-three/assembly.yaml"));
  BlockingTable t = probed_table(a);
  const size_t lid = *a.find("lid");
  auto [cell, blocker] = a_blocked_cell(t, lid);
  for (size_t q = 0; q < t.part_count(); ++q) t.remove_blocker(lid, cell, Scope::global, q), t.remove_blocker(lid, cell, Scope::local, q);
  // Now the lid is "free" in that cell, and the table would answer "separable".
  const std::string error = certification_error_of([&] { certified_verdicts(a, t, false); });
  EXPECT_NE(error.find("cell " + std::to_string(cell) + " "), std::string::npos) << error;
  EXPECT_NE(error.find("'lid' is blocked globally by {} in the table"), std::string::npos) << error;
  EXPECT_NE(error.find("bug in apart"), std::string::npos) << error;
  // The mesh engine's own table is not checked against itself.
  EXPECT_NO_THROW(certified_verdicts(a, t, true));
}

TEST(Certify, AnAddedBlockerIsCaughtToo) {
  const Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  BlockingTable t = probed_table(a);
  const SeparationVerdicts v = certified_verdicts(a, t, false);
  ASSERT_TRUE(v.separation);  // boxes come apart
  size_t part = 0;
  while (v.free_cells[part].empty()) ++part;
  const size_t cell = v.free_cells[part].front();
  t.add_blocker(part, cell, Scope::global, part == 0 ? 1 : 0);
  EXPECT_NE(certification_error_of([&] { certify_cells(a, t, {cell}, "a test"); }).find("cell " + std::to_string(cell)), std::string::npos);
}

TEST(Certify, CorruptedProbesAndAFalseInterlockAreCaught) {
  const Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  BlockingTable t = probed_table(a);
  EXPECT_NO_THROW(certify_probes(a, t));
  // Claiming "nothing moves" on boxes that come apart: the probes show a moving set.
  const std::string error = certification_error_of([&] { certify_none_separable(t, all_parts(t.part_count()), Scope::global, "a test"); });
  EXPECT_NE(error.find("along the probe direction"), std::string::npos) << error;
  BlockingTable probes = *t.probes();
  auto [cell, blocker] = a_blocked_cell(probes, 0);
  probes.remove_blocker(0, cell, Scope::global, blocker);
  t.set_probes(std::make_shared<const BlockingTable>(probes));
  EXPECT_NE(certification_error_of([&] { certify_probes(a, t); }).find("probe " + std::to_string(cell)), std::string::npos);
}

TEST(Certify, ThePipelineProbesAndCertifiesContinuousCells) {
  PipelineOptions o;
  o.input.path = test::dataset("peg-blind-hole/assembly.yaml");
  std::vector<std::string> messages;
  Reporter report;
  report.on_message = [&](const std::string& stage, const std::string& text) { messages.push_back(stage + ": " + text); };
  LoadedProblem loaded = load_problem(o, "", report);
  ASSERT_TRUE(loaded.table->probes());
  EXPECT_EQ(loaded.table->probes()->cell_count(), 26u);
  bool said = false;
  for (const std::string& m : messages) said = said || m.find("certificate: the continuous cells' blocking graphs at 26") == 0;
  EXPECT_TRUE(said);
  o.table.directions = DirectionSet::axes;  // a finite set: the table itself is what the mesh engine gives
  EXPECT_FALSE(load_problem(o).table->probes());
}

// A plan the corrupted table allows (the table's own validator passes it) is refused by the plan's
// certificate: the mesh engine finds the part blocked at the step's direction.
TEST(Certify, APlanThroughACorruptedCellIsRefused) {
  const Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  BlockingTable t = probed_table(a);
  const size_t bottom = *a.find("bottom"), middle = *a.find("middle"), top = *a.find("top");
  const auto good = std::make_shared<const BlockingTable>(t);
  const Problem fine = make_problem(a, good, {});
  size_t up = t.cell_count();  // a cell in which the stack comes off top first
  for (size_t c = 0; c < t.cell_count() && up == t.cell_count(); ++c)
    if (validate_plan(fine, make_plan(fine, {{top, c}, {middle, c}, {bottom, c}})).empty() &&
        !validate_plan(fine, make_plan(fine, {{bottom, c}, {top, c}, {middle, c}})).empty())
      up = c;
  ASSERT_LT(up, t.cell_count());
  const Plan top_first = make_plan(fine, {{top, up}, {middle, up}, {bottom, up}});
  EXPECT_EQ(certify_plan(a, fine, top_first, false).cells, 1u);
  for (size_t q = 0; q < t.part_count(); ++q) t.remove_blocker(bottom, up, Scope::global, q), t.remove_blocker(bottom, up, Scope::local, q);
  const Problem corrupted = make_problem(a, std::make_shared<const BlockingTable>(t), {});
  const Plan bottom_first = make_plan(corrupted, {{bottom, up}, {top, up}, {middle, up}});
  ASSERT_EQ(validate_plan(corrupted, bottom_first), "") << "the table allows it";
  const std::string error = certification_error_of([&] { certify_plan(a, corrupted, bottom_first, false); });
  EXPECT_NE(error.find("step 1 (bottom along " + direction_text(t.cells()[up].representative)), std::string::npos) << error;
  EXPECT_NE(error.find("'bottom' blocked by {middle}"), std::string::npos) << error;
  EXPECT_NO_THROW(certify_plan(a, corrupted, bottom_first, true)) << "the mesh engine's own tables are not checked by it";
}

}  // namespace
}  // namespace apart
