#!/usr/bin/env bash
# The main job: install, build, then regenerate every paper table from its config in papers/:
#   papers/costa2018/costa2018.yaml  the Costa et al. 2018 starter-motor reproduction (4 datasets x 7
#                                    solver settings), matched figure by figure against the paper;
#   papers/shootout/shootout.yaml    every solver on every shipped and generated dataset, with plots;
#   papers/srinivasan2000/*.yaml     Srinivasan & Gadh 2000's examples (MWP, PIE, exact), matched
#                                    against the paper, and the validation on 750 random problems;
#   papers/giri2019/*.yaml           Giri 2019's examples (GA, exact), matched against the paper,
#                                    and the GA against the exact optimum over 30 seeds.
# Records go to out/NAME/ (runs.jsonl, the durable store; runs.csv; results.md); the tables,
# plots and pictures go to out/papers/, laid out as papers/ is, and the Costa table is printed.
# The job writes nothing outside out/: the tracked tables in papers/ are refreshed only by
# `bash scripts/refresh-papers.sh`, so running it never leaves the work tree changed (and the next
# build's records keep resuming the same runs).
# (scripts/inspect-datasets.sh runs apart inspect and apart ndbg on every shipped dataset.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
apart=./build/tools/apart
papers=out/papers
mkdir -p "$papers"/{costa2018,shootout,srinivasan2000,giri2019}
$apart run papers/shootout/shootout.yaml > /dev/null
cp out/shootout/results.md "$papers"/shootout/results.md
{
  echo "# Solver shootout tables"
  echo
  echo "Written by \`bash scripts/main-job.sh\` from \`out/shootout/runs.jsonl\` with \`apart table\`."
  for metric in gap found proven_optimal seconds nodes_expanded; do
    echo
    echo "## $metric"
    echo
    $apart table out/shootout/runs.jsonl --metric "$metric"
  done
} > "$papers"/shootout/tables.md
# Plots in the manner of OMPL's benchmark plots (papers/shootout/README.md says which is which).
plot() {  # NAME.EXT ARGS...
  local out="$papers/shootout/$1"; shift
  $apart plot out/shootout/runs.jsonl "$@" --out "$out" > /dev/null
  rm -f "${out%.*}.dat" "${out%.*}.gp"
}
plot nodes.png --kind median --x parts --y nodes_expanded --log-y
plot time.svg --kind box --y seconds --log-y
plot success.svg --kind success --x parts
plot gap.svg --kind points --x parts --y gap
$apart run papers/srinivasan2000/srinivasan2000.yaml > /dev/null
cp out/srinivasan2000/results.md "$papers"/srinivasan2000/results.md
$apart run papers/srinivasan2000/validation.yaml --jobs 2 > /dev/null
{
  store=out/srinivasan2000-validation/runs.jsonl
  echo "# MWP and PIE against the exact minimum number of removals"
  echo
  echo "Written by \`bash scripts/main-job.sh\` from \`$store\` (config \`papers/srinivasan2000/validation.yaml\`)"
  echo "with \`apart table $store --rows group --metric M [--aggregate max]\`. Rows: kind, parts/targets; 125 problems each."
  for spec in "found:share of problems with a plan" "optimal:share of problems solved with the fewest removals" \
              "gap max:worst gap to the minimum (where a plan was found)" "gap:mean gap" "events:events evaluated (mean)" \
              "seconds:solver seconds (mean)"; do
    metric=${spec%%:*}; title=${spec#*:}
    aggregate=mean; [ "${metric#* }" != "$metric" ] && aggregate=${metric#* } && metric=${metric%% *}
    echo
    echo "## $title"
    echo
    $apart table "$store" --rows group --metric "$metric" --aggregate "$aggregate"
  done
} > "$papers"/srinivasan2000/validation.md
$apart run papers/giri2019/giri2019.yaml > /dev/null
cp out/giri2019/results.md "$papers"/giri2019/results.md
$apart run papers/giri2019/ga-vs-exact.yaml --jobs 2 > /dev/null
{
  store=out/giri2019-ga-vs-exact/runs.jsonl
  echo "# The GA against the exact optimum, 30 seeds per problem"
  echo
  echo "Written by \`bash scripts/main-job.sh\` from \`$store\` (config \`papers/giri2019/ga-vs-exact.yaml\`)"
  echo "with \`apart table $store --rows group --metric M\`. Objective costa, single-part steps."
  for spec in "found:share of runs with a feasible plan" "optimal:share of runs reaching the optimum" \
              "gap:mean gap to the optimum" "seconds:solver seconds (mean)"; do
    metric=${spec%%:*}; title=${spec#*:}
    echo
    echo "## $title"
    echo
    $apart table "$store" --rows group --metric "$metric"
  done
} > "$papers"/giri2019/ga-vs-exact.md
{
  echo "# Table 2's sequences among the GA's feasible sequences (double-acting cylinder)"
  echo
  echo "Written by \`bash scripts/main-job.sh\`: \`python3 experiments/giri_table2.py build/tools/apart datasets/giri2019-cylinder/assembly.yaml 30\`"
  echo "(GA defaults, subassembly steps, two-step moves, seeds 1 to 30)."
  echo
  python3 experiments/giri_table2.py "$apart" datasets/giri2019-cylinder/assembly.yaml 30
} > "$papers"/giri2019/table2-found.md
$apart run papers/costa2018/costa2018.yaml
cp out/costa2018/results.md "$papers"/costa2018/results.md
# The search tree of configuration 2 (the paper's Figure 1 draws the same one).
$apart plan datasets/costa2018-starter-motor/StarterMotor.step --deflection 0.1 --repair all --clearance 0.2 \
  --cad-directions --exclude Shaft-1,Pinon-1,RubberStopper-1,BraidedCable-1,Solenoid-1,MountingScrew-1,MountingScrew-2,MountingScrew-3 \
  --fixed DriveGearCasing-1 --tools datasets/costa2018-starter-motor/tools.txt --solver bnb \
  --svg "$papers"/costa2018/search-tree-config2.svg > /dev/null 2>&1
# The exploded view of the configuration-1 optimum (glTF 2.0 with its animation), on the geometry the
# plan was made on (explode checks the plan against it).
$apart plan datasets/costa2018-starter-motor/StarterMotor.step --deflection 0.1 --repair all --clearance 0.2 \
  --cad-directions --exclude Shaft-1,Pinon-1,RubberStopper-1 --fixed DriveGearCasing-1 \
  --tools datasets/costa2018-starter-motor/tools.txt --solver exact --json > out/costa2018/optimum-config1.json 2>/dev/null
# Pictures (exploded views as pages in out/, PNGs in papers/; graphs as SVG): the starter-motor
# optimum taken apart and assembled with its callouts, Giri's examples (exact plans with two-step
# moves) and its cylinder's contact graph, Srinivasan's removal influence graphs (the RG figures).
$apart explode datasets/costa2018-starter-motor/StarterMotor.step out/costa2018/optimum-config1.json \
  --deflection 0.1 --repair all --clearance 0.2 --exclude Shaft-1,Pinon-1,RubberStopper-1 --out out/costa2018 --png "$papers"/costa2018/exploded-config1.png --frame all > /dev/null 2>&1
cp out/costa2018/exploded.gltf "$papers"/costa2018/exploded-config1.gltf
$apart explode datasets/costa2018-starter-motor/StarterMotor.step out/costa2018/optimum-config1.json \
  --deflection 0.1 --repair all --clearance 0.2 --exclude Shaft-1,Pinon-1,RubberStopper-1 --out out/costa2018 --step 0 --png "$papers"/costa2018/assembled-config1.png > /dev/null 2>&1
for d in cylinder connecting-rod machine-screw screwed-joint; do
  $apart plan datasets/giri2019-$d/assembly.yaml --axes --two-step --solver exact --objective removals --json \
    > out/giri2019/plan-$d.json 2>/dev/null
  $apart explode datasets/giri2019-$d/assembly.yaml out/giri2019/plan-$d.json --out out/giri2019/$d \
    --png "$papers"/giri2019/exploded-$d.png > /dev/null
done
$apart precedence datasets/giri2019-cylinder/assembly.yaml --graph contact --svg "$papers"/giri2019/contact-graph-cylinder.svg > /dev/null
for f in datasets/srinivasan2000/fig*.yaml; do
  $apart precedence "$f" --graph influence --svg "$papers/srinivasan2000/rg-$(basename "$f" .yaml).svg" > /dev/null
done
echo "pages: out/costa2018/index.html, out/giri2019/*/index.html (open from disk); tables and pictures in $papers/"
echo "compare with the tracked ones: bash scripts/refresh-papers.sh --check; copy them over: bash scripts/refresh-papers.sh"
