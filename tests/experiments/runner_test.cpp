// The experiment runner as a library class: the grid's records in grid order, resume from the
// store, shards that add up to the whole grid, the config's keys read by the pipeline's parsers.
#include "experiments/build_info.h"
#include "experiments/experiment_config.h"
#include "experiments/result_store.h"
#include "experiments/runner.h"
#include "experiments/store_tables.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace apart {
namespace {

using test::dataset;
using test::input_error_of;

std::string small_config(const std::string& out) {
  return "name: small\noutput: " + out + "\ndatasets:\n  - {name: stack, file: " + dataset("box-stack/assembly.yaml") +
         "}\n  - {name: screw, file: " + dataset("screw-two-plates/assembly.yaml") +
         ", directions: cube, objective: removals, targets: [top_plate]}\nsolvers:\n  - {solver: exact}\n  - {solver: greedy}\n";
}

TEST(ExperimentRunner, RunsTheGridResumesAndShards) {
  const std::string dir = test::scratch_dir();
  const std::string config = test::write_file("small.yaml", small_config(dir + "/out"));
  std::vector<std::string> lines;
  RunnerOptions options;
  options.report.on_message = [&](const std::string& stage, const std::string& text) { lines.push_back(stage + ": " + text); };
  RunSummary first = ExperimentRunner(load_experiment(config), options).run();
  ASSERT_EQ(first.records.size(), 4u);
  EXPECT_EQ(first.ran, 4u);
  EXPECT_EQ(first.records[0]["dataset"], "stack");
  EXPECT_EQ(first.records[0]["solver_name"], "exact");
  EXPECT_EQ(first.records[3]["dataset"], "screw");
  EXPECT_EQ(first.records[3]["status"], "plan");
  EXPECT_DOUBLE_EQ(first.records[2]["cost"].get<double>(), 2.0);  // exact: the screw, then the top plate
  EXPECT_FALSE(lines.empty());

  RunSummary again = ExperimentRunner(load_experiment(config)).run();
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.resumed, 4u);
  ASSERT_EQ(again.records.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(again.records[i]["key"], first.records[i]["key"]);

  // Two shards into two stores, merged: the same keys as one run.
  std::vector<std::string> stores;
  for (size_t k = 0; k < 2; ++k) {
    const std::string sharded = test::write_file("shard" + std::to_string(k) + ".yaml", small_config(dir + "/shard" + std::to_string(k)));
    RunnerOptions o;
    o.shard = k, o.shards = 2;
    RunSummary s = ExperimentRunner(load_experiment(sharded), o).run();
    EXPECT_EQ(s.ran, 2u);
    EXPECT_EQ(s.elsewhere, 2u);
    stores.push_back(s.directory + "/runs.jsonl");
  }
  MergeSummary merged = merge_stores(dir + "/merged.jsonl", stores);
  EXPECT_EQ(merged.added, 4u);
  std::set<std::string> keys, merged_keys;
  for (const auto& r : first.records) keys.insert(r["key"]);
  for (const auto& r : read_records(dir + "/merged.jsonl")) merged_keys.insert(r["key"]);
  EXPECT_EQ(keys, merged_keys);
  EXPECT_NE(metric_table({dir + "/merged.jsonl", "dataset", "solver_name", "cost", "md", "mean"}).find("| screw | 2 | 2 |"),
            std::string::npos);
}

TEST(ExperimentConfig, DatasetKeysGoThroughThePipelinesParsers) {
  auto error = [](const std::string& dataset_line) {
    std::string path = test::write_file("c.yaml", "name: c\ndatasets:\n  - {name: d, file: " + dataset("box-stack/assembly.yaml") +
                                                      ", " + dataset_line + "}\nsolvers:\n  - {solver: greedy}\n");
    return input_error_of([&] { load_experiment(path); });
  };
  EXPECT_NE(error("clearance: -1").find("c.yaml:3: clearance must not be negative"), std::string::npos) << error("clearance: -1");
  EXPECT_NE(error("penalty: .nan").find("c.yaml:3: the tool change penalty needs a finite number"), std::string::npos);
  EXPECT_NE(error("objective: speed").find("c.yaml:3: unknown objective 'speed'"), std::string::npos);
  EXPECT_NE(error("clearence: 1").find("unknown key 'clearence'"), std::string::npos);
  std::string ok = test::write_file("ok.yaml", "name: ok\ndatasets:\n  - {name: d, file: " + dataset("box-stack/assembly.yaml") +
                                                   ", clearance: 1/100, directions: axes, start: [1, 2, 3], threaded: [[top, middle]]}\n"
                                                   "solvers:\n  - {solver: greedy}\n");
  ExperimentConfig c = load_experiment(ok);
  const PipelineOptions& o = c.datasets.at(0).options;
  EXPECT_EQ(*o.input.clearance, Rational(1, 100));
  EXPECT_EQ(o.table.directions, DirectionSet::axes);
  EXPECT_EQ(o.problem.objective.start, (std::array<double, 3>{1, 2, 3}));
  ASSERT_EQ(o.threaded.size(), 1u);
  EXPECT_EQ(o.threaded[0].first, "top");
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

TEST(BuildInfo, RunKeysUseTheCommitWithoutLocalChanges) {
  // The record keeps the full revision; the key only the commit, so an edited work tree (the
  // main job's outputs, a changed config) still resumes the runs it finished.
  const std::string revision = build_revision(), commit = build_commit();
  EXPECT_EQ(revision.rfind(commit, 0), 0u) << revision;
  EXPECT_TRUE(commit.size() < 6 || commit.compare(commit.size() - 6, 6, "-dirty") != 0) << commit;
  EXPECT_TRUE(revision == commit || revision == commit + "-dirty") << revision;
  EXPECT_EQ(commit_of("0123abcd-dirty"), "0123abcd");
  EXPECT_EQ(commit_of("0123abcd"), "0123abcd");
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

TEST(ExperimentRunner, DeterministicSolversRunOncePerSettingsAndTablesAreData) {
  // Three seeds: the GA (randomised) runs three times, exact once; the GA's gap is taken against
  // the one exact optimum for every seed.
  const std::string dir = test::scratch_dir() + "/seeds";
  const std::string config = test::write_file(
      "seeds.yaml", "name: seeds\noutput: " + dir + "\nseeds: [1, 2, 3]\ndatasets:\n  - {name: \"stack, plain_1\", file: " +
                        test::dataset("box-stack/assembly.yaml") + "}\nsolvers:\n  - {solver: exact}\n  - {solver: ga, params: {generations: 5}}\n");
  RunSummary run = ExperimentRunner(load_experiment(config)).run();
  EXPECT_EQ(run.total, 4u);
  ASSERT_EQ(run.records.size(), 4u);
  EXPECT_EQ(run.records[0]["solver"], "exact");
  EXPECT_EQ(run.records[0]["seed"], 1);
  for (size_t i = 1; i < 4; ++i) EXPECT_EQ(run.records[i]["seed"], i);
  const std::string store = dir + "/seeds/runs.jsonl";
  // CSV: one line per cell, one value per column, fields with commas quoted.
  const std::string csv = metric_table({store, "dataset", "solver_name", "gap", "csv", "mean"});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "dataset,solver_name,metric,aggregate,value,n,mean,sd,min,max");
  EXPECT_NE(csv.find("\n\"stack, plain_1\",exact,gap,mean,0,1,0,,0,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n\"stack, plain_1\",ga,gap,mean,"), std::string::npos) << csv;
  const std::string ga_line = csv.substr(csv.find("\n\"stack, plain_1\",ga,") + 1);
  EXPECT_NE(ga_line.find(",3,"), std::string::npos) << ga_line;  // n = 3 seeds, each with a gap
  // LaTeX: the characters it treats specially are escaped.
  const std::string latex = metric_table({store, "dataset", "solver_name", "cost", "latex", "mean"});
  EXPECT_NE(latex.find("stack, plain\\_1 &"), std::string::npos) << latex;
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

TEST(StorePlots, BoxSuccessAndMedianPlotsHoldTheRightNumbers) {
  const std::string dir = test::scratch_dir() + "/plots";
  const std::string config = test::write_file("plots.yaml", small_config(dir));
  ExperimentRunner(load_experiment(config)).run();
  const std::string store = dir + "/small/runs.jsonl";
  auto data = [](const std::string& stem) {
    std::ifstream in(stem + ".dat");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  StorePlotOptions o;
  o.store = store;
  o.kind = "median", o.x = "parts", o.y = "cost", o.out = dir + "/median.svg";
  EXPECT_NE(plot_store(o).find("median, 2 series"), std::string::npos);
  // exact on the stack (4 parts, cost of its plan) and on the screw (3 parts, cost 2): one run each.
  EXPECT_NE(data(dir + "/median").find("# exact\n3 2 1\n"), std::string::npos) << data(dir + "/median");
  o.kind = "success", o.out = dir + "/success.png";
  plot_store(o);
  EXPECT_NE(data(dir + "/success").find("# greedy\n3 100 1\n4 100 1\n"), std::string::npos) << data(dir + "/success");
  o.kind = "box", o.y = "nodes_expanded", o.out = dir + "/box.svg";
  plot_store(o);
  EXPECT_TRUE(std::filesystem::file_size(dir + "/box.svg") > 1000);
  o.kind = "violin";
  EXPECT_NE(input_error_of([&] { plot_store(o); }).find("unknown plot kind 'violin'"), std::string::npos);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

TEST(StoreTables, OnlyTheNewestCommitOfAnExperimentCounts) {
  // Commit aaa ran exact on seeds 1 and 2; commit bbb (newer, with local changes) once: bbb's
  // single run is the table, not a mix with aaa's seed 2.
  auto record = [](const std::string& revision, int seed, const std::string& at, double cost) {
    return nlohmann::json{{"experiment", "e"}, {"dataset", "d"}, {"solver_name", "exact"}, {"solver", "exact"}, {"seed", seed},
                          {"git_revision", revision}, {"finished_at", at}, {"cost", cost}, {"status", "plan"},
                          {"key", revision + std::to_string(seed)}, {"stats", {{"proven_optimal", true}}}};
  };
  const std::string store = test::write_file("two-commits.jsonl", record("aaa", 1, "2026-12-01T10:00:00Z", 3).dump() + "\n" +
                                                                      record("aaa", 2, "2026-12-01T10:00:01Z", 3).dump() + "\n" +
                                                                      record("bbb-dirty", 1, "2026-12-02T10:00:00Z", 2).dump() + "\n");
  std::vector<nlohmann::json> records = sorted_records(store);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["git_revision"], "bbb-dirty");
  EXPECT_NE(metric_table({store, "dataset", "solver_name", "cost", "md", "mean"}).find("| d | 2 |"), std::string::npos);
}

}  // namespace
}  // namespace apart
