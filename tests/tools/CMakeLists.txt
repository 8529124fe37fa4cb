# Command-line tests: what a user sees. expect.sh checks the exit code and a pattern in the output.
set(APART_BIN $<TARGET_FILE:apart>)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(DATA ${PROJECT_SOURCE_DIR}/datasets)
# Python for the checks some tests run (found here, before any test uses it: a variable defined
# further down is empty above it on a fresh configure, whatever an old cache says).
find_program(PYTHON3 python3 REQUIRED)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)

foreach(name box-stack peg-blind-hole peg-through-hole screw-two-plates l-in-slot interlocked-three
             2d-peg-in-slot 2d-interlocked)
  add_test(NAME cli.inspect.${name} COMMAND bash ${EXPECT} 0 "^valid:" ${APART_BIN} inspect ${DATA}/${name}/assembly.yaml)
endforeach()
add_test(NAME cli.inspect.json COMMAND bash ${EXPECT} 0 "\"valid\": true" ${APART_BIN} inspect --json ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.inspect.missing_file COMMAND bash ${EXPECT} 2 "nowhere.yaml: assembly file not found" ${APART_BIN} inspect nowhere.yaml)
add_test(NAME cli.inspect.unknown_exclude COMMAND bash ${EXPECT} 2 "cannot exclude unknown part 'bolt'"
         ${APART_BIN} inspect ${DATA}/box-stack/assembly.yaml --exclude bolt)
add_test(NAME cli.inspect.bad_clearance COMMAND bash ${EXPECT} 2 "bad clearance"
         ${APART_BIN} inspect ${DATA}/box-stack/assembly.yaml --clearance wide)
add_test(NAME cli.help COMMAND bash ${EXPECT} 0 "inspect" ${APART_BIN} --help)
add_test(NAME cli.unknown_command COMMAND bash ${EXPECT} nonzero "subcommand" ${APART_BIN} frobnicate)
if(APART_WITH_STEP)
  add_test(NAME cli.inspect.step_defects COMMAND bash ${EXPECT} 1 "Pinon-1' solid 3: open boundary"
           ${APART_BIN} inspect --strict --no-contacts ${DATA}/costa2018-starter-motor/StarterMotor.step)
  set_tests_properties(cli.inspect.step_defects PROPERTIES TIMEOUT 300)
  # The CAx-IF as1 assembly: touching solids whose intersection is no manifold stopped inspect
  # with an internal error (corefinement refused); now a verdict naming each pair that overlaps.
  add_test(NAME cli.inspect.realcad_as1_gets_a_verdict COMMAND bash ${EXPECT} 1 "part 'bolt-1' solid 0: parts overlap \\(overlaps 'plate-1', volume 3.38573 mm\\^3\\)"
           ${APART_BIN} inspect --strict --no-contacts ${DATA}/realcad/as1-oc-214.stp)
  set_tests_properties(cli.inspect.realcad_as1_gets_a_verdict PROPERTIES TIMEOUT 300)
  # Issue 35: the bare file is inspected as plan takes it (the defaults for a STEP input): valid, and
  # every overlap in a class: the eight threads (the hand-written ones of as1.yaml) are joints, the
  # bolts and the rod in their nominal holes slivers the clearance absorbs, none unexplained.
  add_test(NAME cli.inspect.realcad_as1_overlap_classes COMMAND bash -c "set -e; '${APART_BIN}' inspect --json --no-contacts '${DATA}/realcad/as1-oc-214.stp' 2>/dev/null | '${PYTHON3}' -c 'import json, sys\nr = json.load(sys.stdin)\nk = [c[\"class\"] for c in r[\"overlap_classes\"]]\nassert r[\"valid\"] and k.count(\"joint\") == 8 and k.count(\"sliver\") == 14 and \"unexplained\" not in k and r[\"units_planned\"] == [], k\nj = sorted(tuple(sorted(c[\"parts\"])) for c in r[\"overlap_classes\"] if c[\"class\"] == \"joint\")\nassert all(any(p.startswith(\"nut-\") for p in pair) for pair in j), j'")
  set_tests_properties(cli.inspect.realcad_as1_overlap_classes PROPERTIES TIMEOUT 300)
  # A code page apart does not know: refused before the file is read; in a file over a STEP, with its line.
  add_test(NAME cli.inspect.unknown_codepage COMMAND bash ${EXPECT} 2 "--codepage: unknown code page 'klingon' \\(known: utf8, gb,"
           ${APART_BIN} inspect --codepage klingon ${DATA}/realcad/as1-oc-214.stp)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/codepage/bad-codepage.yaml "step: ${DATA}/realcad/as1-oc-214.stp\ncodepage: utf-9\n")
  add_test(NAME cli.inspect.unknown_codepage_in_file COMMAND bash ${EXPECT} 2 "bad-codepage.yaml:2: unknown code page 'utf-9'"
           ${APART_BIN} inspect ${CMAKE_CURRENT_BINARY_DIR}/codepage/bad-codepage.yaml)
  add_test(NAME cli.plan.realcad_as1_engineers_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realcad_as1.sh ${APART_BIN} ${DATA}
           ${CMAKE_CURRENT_BINARY_DIR}/realcad-as1)
  set_tests_properties(cli.plan.realcad_as1_engineers_order PROPERTIES TIMEOUT 300)
  add_test(NAME cli.plan.realcad_din_mount_engineers_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realcad_din_mount.sh ${APART_BIN}
           ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/realcad-din-mount)
  set_tests_properties(cli.plan.realcad_din_mount_engineers_order PROPERTIES TIMEOUT 300)
  add_test(NAME cli.plan.toolhead_engineers_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/toolhead.sh ${APART_BIN} ${DATA}
           ${CMAKE_CURRENT_BINARY_DIR}/toolhead)
  set_tests_properties(cli.plan.toolhead_engineers_order PROPERTIES TIMEOUT 300)
  add_test(NAME cli.plan.realcad_mg17_engineers_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realcad_mg17.sh ${APART_BIN}
           ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/realcad-mg17)
  set_tests_properties(cli.plan.realcad_mg17_engineers_order PROPERTIES TIMEOUT 300)
  # inspect lists the units of unexplained overlaps and says what a plan does where they leave none.
  add_test(NAME cli.inspect.realcad_mg17_units COMMAND bash -c "set -e; out=$('${APART_BIN}' inspect '${DATA}/realcad/MG17-G10.step' 2>/dev/null); grep -q \"unexplained: MG17 output-1 - 42GN Input flange-1, volume .* planned as one unit\" <<<\"$out\"; grep -q 'where the units leave no plan, the plan of a bare STEP file is made again with these pairs read as passing through one another' <<<\"$out\"")
  set_tests_properties(cli.inspect.realcad_mg17_units PROPERTIES TIMEOUT 300)
  add_test(NAME cli.plan.keep_together COMMAND bash ${EXPECT} 4 "rod-assembly-1: blocked in all 6 directions by l-bracket-1 in 6, l-bracket-2 in 6"
           ${APART_BIN} plan ${CMAKE_CURRENT_SOURCE_DIR}/as1-rod-kept.yaml --axes)
  set_tests_properties(cli.plan.keep_together PROPERTIES TIMEOUT 300)
  add_test(NAME cli.plan.realcad_hall_endstop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realcad_hall_endstop.sh ${APART_BIN}
           ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/realcad-hall-endstop)
  set_tests_properties(cli.plan.realcad_hall_endstop PROPERTIES TIMEOUT 300)
endif()

# apart ndbg: golden answers a user reads.
add_test(NAME cli.ndbg.peg_blind_hole COMMAND bash ${EXPECT} 0 "^  vertex \\(0, 0, 1\\)$" ${APART_BIN} ndbg ${DATA}/peg-blind-hole/assembly.yaml)
# The generated stick maze (datasets/stick-maze): only the loose stick moves, along x and -x.
add_test(NAME cli.ndbg.stick_maze_separable COMMAND bash ${EXPECT} 0 "x_y2_z1: free in 2 of [0-9]+ cells"
         ${APART_BIN} ndbg ${DATA}/stick-maze/separable.yaml)
add_test(NAME cli.ndbg.interlocked COMMAND bash ${EXPECT} 0 "not separable" ${APART_BIN} ndbg ${DATA}/interlocked-three/assembly.yaml)
add_test(NAME cli.ndbg.meshes_axes COMMAND bash ${EXPECT} 0 "peg: free in 1 of 6 directions"
         ${APART_BIN} ndbg --engine meshes --axes ${DATA}/peg-blind-hole/assembly.yaml)
add_test(NAME cli.ndbg.region_graphs COMMAND bash -c "set -o pipefail; \"$0\" ndbg --json -q \"$1\" | python3 \"$2\""
         ${APART_BIN} ${DATA}/peg-blind-hole/assembly.yaml ${CMAKE_CURRENT_SOURCE_DIR}/ndbg_region_graphs.py)
add_test(NAME cli.ndbg.json COMMAND bash ${EXPECT} 0 "\"distinct_blocking_graphs\"" ${APART_BIN} ndbg --json ${DATA}/2d-peg-in-slot/assembly.yaml)
add_test(NAME cli.ndbg.meshes_need_directions COMMAND bash ${EXPECT} 2 "needs a finite direction set"
         ${APART_BIN} ndbg --engine meshes ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.ndbg.no_cad_directions COMMAND bash ${EXPECT} 2 "no candidate directions"
         ${APART_BIN} ndbg --cad-directions ${DATA}/box-stack/assembly.yaml)
# Issue 35: cad+cube where the model gives no CAD directions: the cube's alone, said.
add_test(NAME cli.ndbg.cad_and_cube_falls_back_to_the_cube COMMAND bash -c "out=$('${APART_BIN}' ndbg --directions cad+cube '${DATA}/box-stack/assembly.yaml' 2>&1) && grep -q 'no CAD directions .*: the 26 cube directions alone' <<< \"$out\" && grep -q '26 directions' <<< \"$out\"")
add_test(NAME cli.ndbg.overlap_is_an_error COMMAND bash ${EXPECT} 2 "overlap"
         ${APART_BIN} ndbg ${CMAKE_CURRENT_SOURCE_DIR}/overlapping.yaml)
# The mesh engine would let each box slide out of the other: plan refuses the overlap after the exact check.
add_test(NAME cli.plan.overlap_is_an_error COMMAND bash ${EXPECT} 2 "1 overlapping part pair .'a' overlaps 'b', volume 1 mm"
         ${APART_BIN} plan --axes ${CMAKE_CURRENT_SOURCE_DIR}/overlapping.yaml)
if(APART_WITH_STEP)
  add_test(NAME cli.ndbg.defective_solids_are_refused COMMAND bash ${EXPECT} 2 "Pinon-1' solid 3: open boundary"
           ${APART_BIN} ndbg --axes ${DATA}/costa2018-starter-motor/StarterMotor.step)
  set_tests_properties(cli.ndbg.defective_solids_are_refused PROPERTIES TIMEOUT 300)
endif()

# apart plan: a plan, "no plan" with exit 4, errors naming what is wrong.
add_test(NAME cli.plan.box_stack COMMAND bash ${EXPECT} 0 "proven optimal" ${APART_BIN} plan --solver exact ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.json COMMAND bash ${EXPECT} 0 "\"assembly_sequence\"" ${APART_BIN} plan --json ${DATA}/peg-through-hole/assembly.yaml)
add_test(NAME cli.plan.interlocked_has_no_plan COMMAND bash ${EXPECT} 4 "can never leave"
         ${APART_BIN} plan ${DATA}/interlocked-three/assembly.yaml)
add_test(NAME cli.plan.unknown_solver COMMAND bash ${EXPECT} 2 "valid: beam, bnb, exact, ga, greedy, mwp, pie"
         ${APART_BIN} plan --solver annealing ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.unknown_parameter COMMAND bash ${EXPECT} 2 "has no parameter 'depth'"
         ${APART_BIN} plan --param depth=3 ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.unknown_target COMMAND bash ${EXPECT} 2 "unknown target part 'lid'"
         ${APART_BIN} plan --targets lid ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.unknown_objective COMMAND bash ${EXPECT} 2 "unknown objective 'speed'"
         ${APART_BIN} plan --objective speed ${DATA}/box-stack/assembly.yaml)
# The screw is threaded into the fixed bottom plate and passes through the top plate: taking
# the top plate off needs the screw out first, two removals.
add_test(NAME cli.plan.selective COMMAND bash ${EXPECT} 0 "total cost 2.000"
         ${APART_BIN} plan --objective removals --targets top_plate --solver exact ${DATA}/screw-two-plates/assembly.yaml)

# apart run: the grid, its records, determinism; config errors name the file and line.
add_test(NAME cli.run.deterministic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.sh ${APART_BIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/configs/small.yaml ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/run-small)
add_test(NAME cli.run.unknown_key COMMAND bash ${EXPECT} 2 "bad-key.yaml:5: unknown key 'solverz'"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-key.yaml)
add_test(NAME cli.run.unknown_solver COMMAND bash ${EXPECT} 2 "bad-solver.yaml:6: unknown solver 'tabu'"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-solver.yaml)
add_test(NAME cli.run.connected_with_a_wave_solver COMMAND bash ${EXPECT} 2 "bad-connected.yaml:4: dataset 'stack' asks for connected states, which solver entry 'mwp' cannot keep"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-connected.yaml)
add_test(NAME cli.run.subassemblies_with_a_wave_solver COMMAND bash ${EXPECT} 2 "bad-subassemblies.yaml:4: dataset 'stack' allows subassembly steps, which solver entry 'pie' never takes"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-subassemblies.yaml)
add_test(NAME cli.plan.subassemblies_with_a_wave_solver COMMAND bash ${EXPECT} 2 "solver 'mwp' removes one part at a time and takes no subassembly steps"
         ${APART_BIN} plan --subassemblies --targets top --solver mwp ${DATA}/box-stack/assembly.yaml)
# Library messages name options by their keys: a config reads them as keys, the command line as flags.
add_test(NAME cli.run.options_spelled_as_a_config COMMAND bash ${EXPECT} 2 "direction set .`directions: axes`, `directions: cube`, `directions: FILE`, `directions: cad`."
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-two-step.yaml)
add_test(NAME cli.plan.options_spelled_as_flags COMMAND bash ${EXPECT} 2 "direction set .--axes, --cube, --directions FILE, --cad-directions."
         ${APART_BIN} plan --two-step ${DATA}/2d-peg-in-slot/assembly.yaml)
add_test(NAME cli.run.missing_file COMMAND bash ${EXPECT} 2 "dataset file 'no/such.yaml' not found"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/missing-file.yaml)
# Paths in configs are relative to the working directory: the repository, as for a user.
set_tests_properties(cli.run.unknown_key cli.run.unknown_solver cli.run.connected_with_a_wave_solver cli.run.subassemblies_with_a_wave_solver cli.run.options_spelled_as_a_config cli.run.missing_file PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# apart precedence: each graph from the command line; a precedence file through apart plan.
add_test(NAME cli.precedence.contact COMMAND bash ${EXPECT} 0 "middle -- top: face 100 mm\\^2"
         ${APART_BIN} precedence --graph contact ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.precedence.dbg COMMAND bash ${EXPECT} 0 "separable along it: \\{top\\}"
         ${APART_BIN} precedence --graph dbg --direction 0,0,1 ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.precedence.interference COMMAND bash ${EXPECT} 0 "x\\+  x-  y\\+  y-  z\\+  z-"
         ${APART_BIN} precedence --graph interference ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.precedence.influence COMMAND bash ${EXPECT} 0 "bottom_plate: not disassemblable; mating adjacents \\{top_plate, screw\\}; removal influence from \\{screw\\}"
         ${APART_BIN} precedence --graph influence --axes ${DATA}/screw-two-plates/assembly.yaml)
add_test(NAME cli.precedence.andor COMMAND bash ${EXPECT} 0 "top_plate: after \\{screw\\} along 5 cells"
         ${APART_BIN} precedence --graph andor --axes ${DATA}/screw-two-plates/assembly.yaml)
add_test(NAME cli.precedence.subassemblies COMMAND bash ${EXPECT} 0 "no split by one translation"
         ${APART_BIN} precedence --graph subassemblies ${DATA}/interlocked-three/assembly.yaml)
add_test(NAME cli.precedence.unknown_graph COMMAND bash ${EXPECT} 2 "unknown graph 'tree'"
         ${APART_BIN} precedence --graph tree ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.precedence.plan_from_file COMMAND bash ${EXPECT} 0 "assembly sequence \\(the reverse\\): jaw, screw, handle"
         ${APART_BIN} plan --solver bnb ${CMAKE_CURRENT_SOURCE_DIR}/vice-precedence.yaml)
add_test(NAME cli.precedence.svg COMMAND bash -c "'${APART_BIN}' precedence --graph contact --svg '${CMAKE_CURRENT_BINARY_DIR}/contact.svg' '${DATA}/box-stack/assembly.yaml' >/dev/null && grep -q '<svg' '${CMAKE_CURRENT_BINARY_DIR}/contact.svg'")
# Tools files: a malformed line and an unknown name are errors naming the file (and line).
add_test(NAME cli.plan.malformed_tools_file COMMAND bash ${EXPECT} 2 "bad-tools.txt:1: expected 'Name -> Tool'"
         ${APART_BIN} plan --tools ${CMAKE_CURRENT_SOURCE_DIR}/bad-tools.txt ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.unknown_tools_name COMMAND bash ${EXPECT} 2 "'lid' names no part or product"
         ${APART_BIN} plan --tools ${CMAKE_CURRENT_SOURCE_DIR}/unknown-tools.txt ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.run.resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh ${APART_BIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/configs/small.yaml ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/run-resume)
# Shards merged equal one run; tables from a store (golden gap table); generated datasets and a
# parameter grid in the config.
# Issue 34: merge flushed the store once per record (5,000 records took 17.5 s); now once per
# store. Two stores of 3,000 records sharing 500 keys: 5,500 in all, each key once. The timeout
# guards the hang; the speed itself is no claim of this test.
add_test(NAME cli.merge.many_records COMMAND bash -c "set -e; d='${CMAKE_CURRENT_BINARY_DIR}/merge-many'; rm -rf \"$d\"; mkdir -p \"$d\"; '${PYTHON3}' -c 'import json, sys\nfor s in range(2):\n  with open(sys.argv[1] + \"/s%d.jsonl\" % s, \"w\") as f:\n    for i in range(2500 * s, 2500 * s + 3000): f.write(json.dumps({\"key\": \"k%d\" % i, \"cost\": i}) + chr(10))' \"$d\"; '${APART_BIN}' merge \"$d/out/runs.jsonl\" \"$d/s0.jsonl\" \"$d/s1.jsonl\" | grep -q 'merged 5500 records into .* (500 already there), 5500 in all'; test $(sort -u \"$d/out/runs.jsonl\" | wc -l) -eq 5500")
set_tests_properties(cli.merge.many_records PROPERTIES TIMEOUT 60)
add_test(NAME cli.run.shard_merge_table COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge.sh ${APART_BIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/configs/grid.yaml ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/run-shards
         ${CMAKE_CURRENT_SOURCE_DIR}/grid-gap.md)
add_test(NAME cli.run.unknown_generator COMMAND bash ${EXPECT} 2 "unknown generator family 'sphere_pack'"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-generator.yaml)
add_test(NAME cli.run.plot COMMAND bash -c "set -e; '${APART_BIN}' run --fresh ${CMAKE_CURRENT_BINARY_DIR}/run-shards/one.yaml >/dev/null 2>&1; '${APART_BIN}' plot ${CMAKE_CURRENT_BINARY_DIR}/run-shards/one/grid/runs.jsonl --x parts --y gap --out ${CMAKE_CURRENT_BINARY_DIR}/gap.svg >/dev/null; grep -q '<svg' ${CMAKE_CURRENT_BINARY_DIR}/gap.svg; grep -q '</svg>' ${CMAKE_CURRENT_BINARY_DIR}/gap.svg")
set_tests_properties(cli.run.plot PROPERTIES DEPENDS cli.run.shard_merge_table)
add_test(NAME cli.run.glob COMMAND bash -c "set -e; sed 's|OUTDIR|${CMAKE_CURRENT_BINARY_DIR}/run-glob|; s|DATA|${DATA}|g' ${CMAKE_CURRENT_SOURCE_DIR}/configs/glob.yaml > ${CMAKE_CURRENT_BINARY_DIR}/glob.yaml; '${APART_BIN}' run --fresh ${CMAKE_CURRENT_BINARY_DIR}/glob.yaml 2>/dev/null | grep -q '| 2d/2d-peg-in-slot | exact | 1.000 |'; grep -q '2d/2d-interlocked' ${CMAKE_CURRENT_BINARY_DIR}/run-glob/glob/results.md")
add_test(NAME cli.plan.search_tree_svg COMMAND bash -c "'${APART_BIN}' plan --solver bnb --svg '${CMAKE_CURRENT_BINARY_DIR}/tree.svg' '${DATA}/box-stack/assembly.yaml' >/dev/null && grep -q '</svg>' '${CMAKE_CURRENT_BINARY_DIR}/tree.svg'")
add_test(NAME cli.ndbg.sphere_svg COMMAND bash -c "'${APART_BIN}' ndbg --svg '${CMAKE_CURRENT_BINARY_DIR}/sphere.svg' --part peg '${DATA}/peg-blind-hole/assembly.yaml' >/dev/null && grep -q 'free in 1 of' '${CMAKE_CURRENT_BINARY_DIR}/sphere.svg' && grep -q '</svg>' '${CMAKE_CURRENT_BINARY_DIR}/sphere.svg'")
add_test(NAME cli.ndbg.sphere_needs_part COMMAND bash ${EXPECT} 2 "give --part NAME" ${APART_BIN} ndbg --svg x.svg ${DATA}/peg-blind-hole/assembly.yaml)
# Issue 34: hostile files get a clear error and exit 2, never an internal error. A name that is
# not UTF-8 (it broke every --json with nlohmann's type_error 316) is refused at input with its byte.
set(HOSTILE ${CMAKE_CURRENT_BINARY_DIR}/hostile)
file(MAKE_DIRECTORY ${HOSTILE})
add_test(NAME cli.bad.name_not_utf8 COMMAND bash -c "printf 'units: mm\\nparts:\\n  - {name: \"b\\xff\", box: [[0,0,0],[1,1,1]]}\\n' > '${HOSTILE}/latin1.yaml'; bash '${EXPECT}' 2 'latin1.yaml:3: text is not UTF-8 \\(byte 2 of it\\)' '${APART_BIN}' inspect --json '${HOSTILE}/latin1.yaml'")
add_test(NAME cli.bad.symlink_loop COMMAND bash -c "cd '${HOSTILE}' && ln -sfn loop-b loop-a && ln -sfn loop-a loop-b && bash '${EXPECT}' 2 'loop-a: Too many levels of symbolic links' '${APART_BIN}' inspect loop-a")
if(APART_WITH_STEP)
  # Issue 35: a bare STEP input takes the defaults for one (the block, and the plan JSON's
  # input.defaults: here the block is kept as the base); --strict and any of the set's options
  # turn them off (both parts then leave).
  add_test(NAME cli.plan.bare_step_defaults COMMAND bash -c "set -e; d='${CMAKE_CURRENT_BINARY_DIR}/bare-step'; mkdir -p \"$d\"; s='${DATA}/step-multi-file/assembly.step'; '${APART_BIN}' plan --json \"$s\" > \"$d/bare.json\" 2> \"$d/bare.err\"; grep -q '^defaults: defaults for a STEP input: joints inferred' \"$d/bare.err\"; '${APART_BIN}' plan --json --strict \"$s\" > \"$d/strict.json\" 2> \"$d/strict.err\"; ! grep -q '^defaults:' \"$d/strict.err\"; '${APART_BIN}' plan --json --axes \"$s\" > \"$d/axes.json\" 2>/dev/null; '${PYTHON3}' -c 'import json, sys\nb, s, a = (json.load(open(sys.argv[1] + f)) for f in (\"/bare.json\", \"/strict.json\", \"/axes.json\"))\nassert b[\"input\"][\"defaults\"] == {\"joints\": [\"inferred\"], \"base\": [\"auto\"], \"repair\": [\"all\"], \"clearance\": [\"0\"], \"directions\": [\"cad+cube\"], \"overlaps\": [\"units\"], \"inserts\": [\"stay\"], \"connected\": [\"1\"], \"contact_gap\": [\"0\"], \"time_limit\": [\"15\"], \"params\": [\"tool_bound=1\", \"travel_bound=1\", \"dominance=1\"]}, b[\"input\"]\nassert b[\"fixed\"] == [\"block-1\"] and [x[\"part\"] for x in b[\"plan\"][\"steps\"]] == [\"pin-1\"], b\nfor x in (s, a): assert \"defaults\" not in x[\"input\"] and len(x[\"plan\"][\"steps\"]) == 2, x' \"$d\"")
  # Issue 34: fuzz_step found a file on which OpenCASCADE's translation segfaults (a LINE's vector
  # names no DIRECTION); the translation runs in a child first, and the file is refused.
  add_test(NAME cli.bad.step_crashes_opencascade COMMAND bash ${EXPECT} 2 "OpenCASCADE crashed translating this STEP file \\(Segmentation fault\\)"
           ${APART_BIN} inspect ${CMAKE_CURRENT_SOURCE_DIR}/bad/step-crashes-opencascade.step)
  # Then its reader's check of the parsed entities (an edge loop whose edge is itself recursed
  # until the stack overflowed): the reading runs in a child first too.
  add_test(NAME cli.bad.step_crashes_opencascade_reading COMMAND bash ${EXPECT} 2 "OpenCASCADE crashed reading this STEP file \\(Segmentation fault\\)"
           ${APART_BIN} inspect ${CMAKE_CURRENT_SOURCE_DIR}/bad/step-crashes-opencascade-reading.step)
  # Issue 35: three of the real products added later, from the bare STEP files (goldens argued in
  # the script).
  add_test(NAME cli.plan.realcad_bare COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realcad_bare.sh ${APART_BIN} ${DATA}
           ${CMAKE_CURRENT_BINARY_DIR}/realcad-bare)
  set_tests_properties(cli.plan.realcad_bare PROPERTIES TIMEOUT 300)
  add_test(NAME cli.plan.slanted_key_on_continuous_cells COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slanted_key.sh ${APART_BIN} ${DATA}
           ${CMAKE_CURRENT_BINARY_DIR}/slanted-key)
  add_test(NAME cli.plan.realcad_bowden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realcad_bowden.sh ${APART_BIN} ${DATA}
           ${CMAKE_CURRENT_BINARY_DIR}/realcad-bowden)
  set_tests_properties(cli.plan.realcad_bowden PROPERTIES TIMEOUT 300)
  add_test(NAME cli.bad.step_part_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/step_part_files.sh ${APART_BIN} ${DATA}
           ${CMAKE_CURRENT_BINARY_DIR}/step-part-files)
  set_tests_properties(cli.bad.step_part_files PROPERTIES TIMEOUT 300)
endif()
# Issue 34: internal errors (exit 3) on hostile files, now exit 2 naming the file: an inline mesh
# with no faces (a range check inside the topology check), a binary PLY with a NaN coordinate, and
# merge reading a device (it hung on /dev/zero).
add_test(NAME cli.bad.mesh_inline_empty COMMAND bash ${EXPECT} 2 "mesh-inline-empty.yaml:4: inline mesh has no faces: no solid"
         ${APART_BIN} inspect ${BAD}/mesh-inline-empty.yaml)
add_test(NAME cli.bad.mesh_nan_binary_ply COMMAND bash ${EXPECT} 2 "nan-binary.ply: a non-finite number \\(NaN or infinity\\) in the binary PLY body at byte 205"
         ${APART_BIN} inspect ${BAD}/mesh-nan-binary-ply.yaml)
add_test(NAME cli.bad.merge_from_a_device COMMAND bash ${EXPECT} 2 "/dev/zero: result store is not a regular file"
         ${APART_BIN} merge ${CMAKE_CURRENT_BINARY_DIR}/merged-from-device.jsonl /dev/zero)
set_tests_properties(cli.bad.merge_from_a_device PROPERTIES TIMEOUT 30)
# Issue 34: wrong answers with exit 0 and options not honoured, now refused (exit 2).
add_test(NAME cli.bad.stdout_full COMMAND bash ${EXPECT} 2 "cannot write the output: No space left on device"
         bash -c "'${APART_BIN}' plan --json '${DATA}/box-stack/assembly.yaml' > /dev/full")
add_test(NAME cli.bad.exclude_every_part COMMAND bash ${EXPECT} 2 "--exclude leaves no part"
         ${APART_BIN} plan ${DATA}/box-stack/assembly.yaml --exclude base,bottom,middle,top)
add_test(NAME cli.bad.threaded_into_itself COMMAND bash ${EXPECT} 2 "a part cannot be threaded into itself"
         ${APART_BIN} plan ${DATA}/box-stack/assembly.yaml --threaded bottom,bottom)
add_test(NAME cli.bad.plan_schema_unknown COMMAND bash ${EXPECT} 2 "plan schema \"apart-plan/999\" is not one this apart reads"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${CMAKE_CURRENT_SOURCE_DIR}/bad/plan-schema-999.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-999)
add_test(NAME cli.bad.explode_step_past_the_end COMMAND bash ${EXPECT} 2 "--step 999: the plan has 1 step \\(give 0 to 1\\)"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${CMAKE_CURRENT_SOURCE_DIR}/bad/plan-one-step.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-999 --svg x.svg --step 999)
add_test(NAME cli.bad.seed_negative COMMAND bash ${EXPECT} 2 "a seed is a whole number from 0 to 4294967295, got '-5'"
         ${APART_BIN} plan ${DATA}/box-stack/assembly.yaml --solver ga --seed -5)
add_test(NAME cli.bad.seed_fraction COMMAND bash ${EXPECT} 2 "got '1.5'" ${APART_BIN} plan ${DATA}/box-stack/assembly.yaml --solver ga --seed 1.5)
add_test(NAME cli.bad.seed_past_32_bits COMMAND bash ${EXPECT} 2 "got '18446744073709551616'"
         ${APART_BIN} plan ${DATA}/box-stack/assembly.yaml --solver ga --seed 18446744073709551616)
# A direction past a double's range prints and writes as a direction, not NaN (issue 34).
add_test(NAME cli.precedence.direction_past_doubles COMMAND bash ${EXPECT} 0 "along ~\\(1.0000, 0.0e\\+00, 0\\)"
         ${APART_BIN} precedence ${DATA}/box-stack/assembly.yaml --graph dbg --direction=1e900,1,0)
add_test(NAME cli.precedence.direction_past_doubles_json COMMAND bash -c "set -o pipefail; '${APART_BIN}' precedence '${DATA}/box-stack/assembly.yaml' --graph dbg --direction=1e900,1,0 --json 2>/dev/null | python3 -c 'import json, sys; d = json.load(sys.stdin); assert d[\"direction\"] == [1.0, 0.0, 0.0], d[\"direction\"]'")
add_test(NAME cli.plan.ball_in_a_hollow_shell COMMAND bash ${EXPECT} 4 "proven infeasible: no plan exists"
         ${APART_BIN} plan ${CMAKE_CURRENT_SOURCE_DIR}/ball-in-shell.yaml)
add_test(NAME cli.bad.config_grid_too_large COMMAND bash ${EXPECT} 2 "grid-too-large.yaml:5: the parameter grid makes 40 x 40 x 99999 = 159998400 datasets, more than 100000"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/bad/grid-too-large.yaml)
set_tests_properties(cli.bad.config_grid_too_large PROPERTIES TIMEOUT 20)
# Issue 34: data never becomes a command (gnuplot, Graphviz, Chromium start without a shell).
add_test(NAME cli.security.no_command_from_data COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/injection.sh ${APART_BIN} ${DATA}
         ${CMAKE_CURRENT_BINARY_DIR}/injection)
set_tests_properties(cli.security.no_command_from_data PROPERTIES TIMEOUT 300)
# apart explode: the exploded view of a plan as a valid glTF 2.0 scene.
find_program(PYTHON3 python3)
if(PYTHON3)
  add_test(NAME cli.explode.gltf COMMAND bash -c "set -e; '${APART_BIN}' plan --json '${DATA}/box-stack/assembly.yaml' > '${CMAKE_CURRENT_BINARY_DIR}/plan.json' 2>/dev/null; '${APART_BIN}' explode '${DATA}/box-stack/assembly.yaml' '${CMAKE_CURRENT_BINARY_DIR}/plan.json' --out '${CMAKE_CURRENT_BINARY_DIR}/explode' >/dev/null; '${PYTHON3}' '${CMAKE_CURRENT_SOURCE_DIR}/check_gltf.py' '${CMAKE_CURRENT_BINARY_DIR}/explode/exploded.gltf' 4 3")
else()
  message(STATUS "python3 not found: the glTF validation test is skipped")
endif()
# Issue 34: directions past a double's range drew NaN offsets ("explosion distance -2e+300 m").
add_test(NAME cli.explode.directions_past_doubles COMMAND bash -c "set -e; '${APART_BIN}' explode '${DATA}/box-stack/assembly.yaml' '${CMAKE_CURRENT_SOURCE_DIR}/bad/plan-directions-past-doubles.json' --out '${CMAKE_CURRENT_BINARY_DIR}/explode-far' | grep -q 'explosion distance 0.0'; '${PYTHON3}' '${CMAKE_CURRENT_SOURCE_DIR}/check_gltf.py' '${CMAKE_CURRENT_BINARY_DIR}/explode-far/exploded.gltf' 4 2")
add_test(NAME cli.explode.no_plan COMMAND bash ${EXPECT} 2 "cannot open the plan" ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml no-plan.json --out x)
# Separability names the side without fixed parts: the peg leaves the fixed block upwards.
add_test(NAME cli.ndbg.separable_names_the_free_side COMMAND bash ${EXPECT} 0 "separable: \\{peg\\} can translate away along \\(0, 0, 1\\)"
         ${APART_BIN} ndbg ${DATA}/peg-blind-hole/assembly.yaml)

# Wave propagation (Srinivasan & Gadh 2000) from the command line: the trace, the limiting time
# step, fasteners; generator grids and aggregated tables in experiments.
set(SRIN ${DATA}/srinivasan2000)
add_test(NAME cli.plan.pie_trace COMMAND bash ${EXPECT} 0 "T=1  event 3  phi2  \\{C3, C5\\} at C4  S = \\{C1, C4, C3, C5\\} \\(4\\)"
         ${APART_BIN} plan ${SRIN}/fig01-test-assembly.yaml --objective removals --targets C3,C5 --solver pie --trace)
add_test(NAME cli.plan.mwp_time_step_limit COMMAND bash ${EXPECT} 0 "events 3, n_s 4, time_steps 1"
         ${APART_BIN} plan ${SRIN}/fig01-test-assembly.yaml --objective removals --targets C3,C5 --solver mwp --param max_time_step=1)
add_test(NAME cli.plan.gear_reducer_fasteners COMMAND bash ${EXPECT} 0 "assembly sequence \\(the reverse\\): C20, C21, C22, C23, J4, C16, C15, J3, C12, C13, C14, J2, C4, C3, C2, C1, J1"
         ${APART_BIN} plan ${SRIN}/fig12-gear-reducer.yaml --objective removals --targets C2,C3,C4,C12,C13,C16,C20,C22 --solver pie)
# mwp and pie reach targets: given none, they say so and name the solvers for complete disassembly.
add_test(NAME cli.plan.wave_without_targets_says_so COMMAND bash ${EXPECT} 0 "mwp plans selective disassembly \\(Srinivasan & Gadh 2000\\): name the parts to reach with --targets.*complete disassembly: .*exact"
         ${APART_BIN} plan ${DATA}/box-stack/assembly.yaml --solver mwp)
add_test(NAME cli.plan.unknown_fastener COMMAND bash ${EXPECT} 2 "unknown fastener part 'J9'"
         ${APART_BIN} plan ${SRIN}/fig01-test-assembly.yaml --fasteners J9 --solver pie)
add_test(NAME cli.run.generator_grid COMMAND bash -c "set -e; sed 's|OUTDIR|${CMAKE_CURRENT_BINARY_DIR}/run-gengrid|' ${CMAKE_CURRENT_SOURCE_DIR}/configs/generator-grid.yaml > ${CMAKE_CURRENT_BINARY_DIR}/gengrid.yaml; '${APART_BIN}' run --fresh ${CMAKE_CURRENT_BINARY_DIR}/gengrid.yaml >/dev/null 2>&1; s=${CMAKE_CURRENT_BINARY_DIR}/run-gengrid/gengrid/runs.jsonl; test $(wc -l < $s) -eq 12; grep -q '\"dataset\":\"random seed=3 density=0.4\"' $s; '${APART_BIN}' table $s --rows group --metric found | grep -q '| random | 100.0 % (mean of 6) | 100.0 % (mean of 6) |'; '${APART_BIN}' table $s --rows group --metric gap --aggregate max | grep -q '| random | 0.0 % (max of 6) |'")
add_test(NAME cli.run.bad_range COMMAND bash ${EXPECT} 2 "bad-range.yaml:4: generator parameter 'seed': the range 3..1 is empty or too long"
         ${APART_BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad-range.yaml)
add_test(NAME cli.table.unknown_aggregate COMMAND bash -c "'${APART_BIN}' table ${CMAKE_CURRENT_BINARY_DIR}/run-gengrid/gengrid/runs.jsonl --aggregate median 2>&1 | grep -q \"unknown aggregate 'median'\"")
set_tests_properties(cli.table.unknown_aggregate PROPERTIES DEPENDS cli.run.generator_grid)

# Giri 2019 from the command line: the GA's feasible sequences, two-step moves, their errors.
add_test(NAME cli.plan.ga_cylinder COMMAND bash ${EXPECT} 0 "ga: feasible 1 \\(fitness 240\\)"
         ${APART_BIN} plan ${DATA}/giri2019-cylinder/assembly.yaml --axes --two-step --subassemblies --solver ga --trace)
add_test(NAME cli.plan.two_step_gib COMMAND bash ${EXPECT} 0 "p5 .* by \\(4, 0, 0\\), then \\(0, 1, 0\\)"
         ${APART_BIN} plan ${DATA}/giri2019-connecting-rod/assembly.yaml --axes --two-step --solver exact --objective removals)
add_test(NAME cli.plan.gib_needs_two_steps COMMAND bash ${EXPECT} 4 "\\{p1, p2, p5\\} can never leave"
         ${APART_BIN} plan ${DATA}/giri2019-connecting-rod/assembly.yaml --axes --solver exact --objective removals)
add_test(NAME cli.plan.two_step_needs_directions COMMAND bash ${EXPECT} 2 "two-step moves need a 3D assembly and a direction set"
         ${APART_BIN} plan ${DATA}/giri2019-connecting-rod/assembly.yaml --two-step)
add_test(NAME cli.precedence.giri_table1 COMMAND bash ${EXPECT} 0 "  p6                     1   0   1   0   0   0"
         ${APART_BIN} precedence ${DATA}/giri2019-connecting-rod/assembly.yaml --graph interference --axes)

# The exploded-view page end to end in headless Chromium (skips, visibly, without it).
add_test(NAME cli.explode.page_in_chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.sh ${APART_BIN} ${DATA}
         ${CMAKE_CURRENT_BINARY_DIR}/viewer-e2e)
set_tests_properties(cli.explode.page_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# A solid whose tessellation cuts itself is planned, and said (the starter motor's casing).
add_test(NAME cli.plan.realcad_says_a_solid_cuts_itself COMMAND bash ${EXPECT} 0 "'DriveGearCasing-1' solid 0 cuts itself"
         ${APART_BIN} plan ${DATA}/costa2018-starter-motor/StarterMotor.step)
add_test(NAME cli.explode.frame_needs_a_png COMMAND bash ${EXPECT} 2 "chooses what a PNG frames: give --png"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${DATA}/box-stack/assembly.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/frame-no-png --frame all)
# Real products from their bare STEP files: the product at least half the frame at every step.
add_test(NAME cli.explode.product_half_the_frame COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explode_frame.sh ${APART_BIN} ${DATA}
         ${CMAKE_CURRENT_BINARY_DIR}/explode-frame realcad/as1-oc-214.stp realcad/Hotend_Mount_Bambu_X1C.step
         realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step)
set_tests_properties(cli.explode.product_half_the_frame PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME cli.explode.no_base_every_part_in_view COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explode_no_base.sh ${APART_BIN} ${DATA}
         ${CMAKE_CURRENT_BINARY_DIR}/explode-no-base)
set_tests_properties(cli.explode.no_base_every_part_in_view PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.explode.gltf_validator COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.sh ${APART_BIN} ${DATA}
         ${PROJECT_BINARY_DIR}/viewer ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator)
set_tests_properties(cli.explode.gltf_validator PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.explode.svg_2d COMMAND bash -c "set -e; d='${CMAKE_CURRENT_BINARY_DIR}/explode-2d'; mkdir -p \"$d\"; '${APART_BIN}' plan --json '${DATA}/2d-peg-in-slot/assembly.yaml' > \"$d/plan.json\" 2>/dev/null; '${APART_BIN}' explode '${DATA}/2d-peg-in-slot/assembly.yaml' \"$d/plan.json\" --out \"$d\" --svg \"$d/exploded.svg\" >/dev/null; grep -q '>1. peg</text>' \"$d/exploded.svg\"; '${PYTHON3}' -c \"import sys, xml.dom.minidom as m; m.parse(sys.argv[1])\" \"$d/exploded.svg\"")
add_test(NAME cli.explode.svg_needs_2d COMMAND bash -c "'${APART_BIN}' plan --json '${DATA}/box-stack/assembly.yaml' > '${CMAKE_CURRENT_BINARY_DIR}/plan3d.json' 2>/dev/null; '${APART_BIN}' explode '${DATA}/box-stack/assembly.yaml' '${CMAKE_CURRENT_BINARY_DIR}/plan3d.json' --out '${CMAKE_CURRENT_BINARY_DIR}/x3d' --svg x.svg 2>&1 | grep -q -- '--svg draws 2D assemblies'")
if(APART_WITH_STEP)
  # Records name the library versions, OpenCASCADE's included.
  add_test(NAME cli.run.records_opencascade_version COMMAND bash -c "grep -q '\"opencascade\":\"7' ${CMAKE_CURRENT_BINARY_DIR}/run-gengrid/gengrid/runs.jsonl")
  set_tests_properties(cli.run.records_opencascade_version PROPERTIES DEPENDS cli.run.generator_grid)
endif()
add_test(NAME cli.precedence.visibility COMMAND bash ${EXPECT} 0 "hidden: \\{p4, p6\\}"
         ${APART_BIN} precedence ${DATA}/giri2019-cylinder/assembly.yaml --graph visibility)
add_test(NAME cli.plan.ga_finds_table2_sequences COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/experiments/giri_table2.py ${APART_BIN}
         ${DATA}/giri2019-cylinder/assembly.yaml 6)

# Solver capabilities: what a solver cannot do is refused with the reason (exit 2), not ignored.
add_test(NAME cli.plan.dot_needs_a_search_tree COMMAND bash ${EXPECT} 2 "solver 'exact' has no search tree to draw \\(solvers that do: bnb\\)"
         ${APART_BIN} plan --solver exact --dot ${CMAKE_CURRENT_BINARY_DIR}/never.dot ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.trace_needs_a_trace COMMAND bash ${EXPECT} 2 "solver 'bnb' has no trace"
         ${APART_BIN} plan --solver bnb --trace ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.solvers.capabilities COMMAND bash ${EXPECT} 0 "^  minimises removals \\(plans by its own rule otherwise\\); traces"
         ${APART_BIN} solvers)
# Non-finite numbers are refused where they enter (flags and config keys share the parser).
add_test(NAME cli.plan.start_not_finite COMMAND bash ${EXPECT} 2 "--start: a start coordinate needs a finite number, got 'nan'"
         ${APART_BIN} plan --start nan,0,0 ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.penalty_not_finite COMMAND bash ${EXPECT} 2 "--penalty: the tool change penalty needs a finite number, got '1e400'"
         ${APART_BIN} plan --penalty 1e400 ${DATA}/box-stack/assembly.yaml)
# threaded annotations from the command line, for any input (a STEP file too): with middle
# threaded into top, top (alone one removal) waits for middle to be unscrewed.
add_test(NAME cli.plan.threaded_flag COMMAND bash ${EXPECT} 0 "total cost 2.000"
         ${APART_BIN} plan --objective removals --targets top --solver exact --threaded middle,top ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.plan.threaded_unknown_part COMMAND bash ${EXPECT} 2 "threaded names unknown part 'lid'"
         ${APART_BIN} plan --threaded lid,middle ${DATA}/box-stack/assembly.yaml)

# Hardening: user mistakes get a clear message and exit 2, never an internal error or exit 0.
add_test(NAME cli.bad.duplicate_yaml_key COMMAND bash ${EXPECT} 2 "duplicate-key.yaml:6: duplicate key 'box'" ${APART_BIN} inspect ${BAD}/duplicate-key.yaml)
add_test(NAME cli.bad.huge_exponent COMMAND bash ${EXPECT} 2 "number out of range: '1e999999'" ${APART_BIN} inspect ${BAD}/huge-exponent.yaml)
add_test(NAME cli.bad.clearance_too_big COMMAND bash ${EXPECT} 2 "clearance 1000 is more than every solid can take" ${APART_BIN} inspect ${BAD}/clearance-too-big.yaml)
set_tests_properties(cli.bad.huge_exponent PROPERTIES TIMEOUT 20)
add_test(NAME cli.bad.joint_far_apart COMMAND bash ${EXPECT} 2
         "joint-far-apart.yaml:9: threaded \\[screw, lid\\]: the two parts are further apart than the smaller one's size \\(3 mm\\)"
         ${APART_BIN} plan ${BAD}/joint-far-apart.yaml --axes)
add_test(NAME cli.bad.threaded_flag_far_apart COMMAND bash ${EXPECT} 2 "threaded \\[screw, lid\\]: the two parts are further apart"
         ${APART_BIN} plan ${BAD}/screw-and-far-lid.yaml --axes --threaded screw,lid)
add_test(NAME cli.bad.fit_unknown_part COMMAND bash ${EXPECT} 2 "fit-unknown-part.yaml:7: annotation names unknown part 'plat'"
         ${APART_BIN} inspect ${BAD}/fit-unknown-part.yaml)
add_test(NAME cli.bad.generated_unknown_family COMMAND bash ${EXPECT} 2 "generated-unknown-family.yaml: unknown generator family 'stick_mace'"
         ${APART_BIN} ndbg ${BAD}/generated-unknown-family.yaml)
add_test(NAME cli.bad.generated_with_parts COMMAND bash ${EXPECT} 2 "generated-with-parts.yaml:3: unknown key 'parts' in a generated assembly file"
         ${APART_BIN} inspect ${BAD}/generated-with-parts.yaml)
add_test(NAME cli.bad.generated_bad_peg_sides COMMAND bash ${EXPECT} 2 "generator parameter 'peg_sides' needs an integer in \\[3, 32\\], got '64'"
         ${APART_BIN} ndbg ${BAD}/generated-bad-peg-sides.yaml)
add_test(NAME cli.bad.precedence_version COMMAND bash ${EXPECT} 2 "precedence-version-2.yaml:2: unknown precedence file version '2'" ${APART_BIN} plan ${BAD}/precedence-version-2.yaml)
add_test(NAME cli.bad.precedence_nan_point COMMAND bash ${EXPECT} 2 "precedence-nan-point.yaml:5: a point's coordinate \\(metres\\) must be a finite number" ${APART_BIN} plan ${BAD}/precedence-nan-point.yaml)
add_test(NAME cli.bad.assembly_is_a_folder COMMAND bash ${EXPECT} 2 "box-stack: no mesh files .* in this folder; an assembly file is given by its path: .*box-stack/assembly.yaml" ${APART_BIN} inspect ${DATA}/box-stack)
add_test(NAME cli.bad.assembly_is_proc_mem COMMAND bash ${EXPECT} 2 "mem" ${APART_BIN} inspect /proc/self/mem)
add_test(NAME cli.bad.plan_steps_not_a_list COMMAND bash ${EXPECT} 2 "the plan needs 'steps', a list" ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-steps-not-a-list.json --out ${CMAKE_CURRENT_BINARY_DIR}/bad-explode)
add_test(NAME cli.bad.plan_step_without_direction COMMAND bash ${EXPECT} 2 "step 1 needs 'direction'" ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-step-without-direction.json --out ${CMAKE_CURRENT_BINARY_DIR}/bad-explode)
add_test(NAME cli.bad.negative_time_limit COMMAND bash ${EXPECT} 2 "--time-limit: the time budget must not be negative" ${APART_BIN} plan --time-limit -1 ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.bad.negative_node_limit COMMAND bash ${EXPECT} 2 "--node-limit: the node budget needs a whole number of nodes >= 0, got -5" ${APART_BIN} plan --node-limit -5 ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.bad.nan_time_limit COMMAND bash ${EXPECT} 2 "--time-limit: the time budget \\(seconds\\) needs a finite number, got 'nan'" ${APART_BIN} plan --time-limit nan ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.bad.config_negative_budget COMMAND bash ${EXPECT} 2 "negative-budget.yaml:3: the time budget must not be negative" ${APART_BIN} run ${BAD}/negative-budget.yaml)
add_test(NAME cli.bad.unknown_start_tool COMMAND bash ${EXPECT} 2 "start tool 'ghost' is no part's tool \\(tools: gripper, suction\\)" ${APART_BIN} plan --start-tool ghost ${DATA}/box-stack/assembly.yaml)
add_test(NAME cli.bad.unwritable_output COMMAND bash ${EXPECT} 2 "cannot create the folder /proc/apart-cannot-write-here/unwritable: " ${APART_BIN} run ${BAD}/unwritable-output.yaml)
add_test(NAME cli.bad.config_name_escapes_output COMMAND bash ${EXPECT} 2 "name-escapes-output.yaml:2: experiment name '../../../escaped-run' holds a path separator '/'" ${APART_BIN} run ${BAD}/name-escapes-output.yaml)
add_test(NAME cli.bad.config_output_empty COMMAND bash ${EXPECT} 2 "empty-output.yaml:3: 'output' is empty" ${APART_BIN} run ${BAD}/empty-output.yaml)
set_tests_properties(cli.bad.config_negative_budget cli.bad.unwritable_output cli.bad.config_name_escapes_output
                     cli.bad.config_output_empty PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The merge example of docs/commands.md: an output store without a folder part.
add_test(NAME cli.bad.merge_into_a_bare_file_name COMMAND bash -c "set -e; d='${CMAKE_CURRENT_BINARY_DIR}/merge-bare'; rm -rf \"$d\"; mkdir -p \"$d\"; cd \"$d\"; sed 's|OUTDIR|out|; s|DATA|${DATA}|g' '${CMAKE_CURRENT_SOURCE_DIR}/configs/small.yaml' > small.yaml; '${APART_BIN}' run small.yaml >/dev/null 2>&1; '${APART_BIN}' merge all.jsonl out/small/runs.jsonl | grep -q 'merged 6 records into all.jsonl'")
# One writer per store: a second run on a store in use is refused, and does no work.
add_test(NAME cli.bad.store_in_use COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/store_lock.sh ${APART_BIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/configs/small.yaml ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/store-lock)
set(STEP_FOR_DISK_TEST "")
if(APART_WITH_STEP AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")  # OpenCASCADE's own leaks stop a sanitized import
  set(STEP_FOR_DISK_TEST ${DATA}/costa2018-starter-motor/StarterMotor.step)
endif()
add_test(NAME cli.bad.disk_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_errors.sh ${APART_BIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/configs/small.yaml ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/disk-errors ${STEP_FOR_DISK_TEST})
set_tests_properties(cli.bad.disk_errors PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
if(APART_WITH_STEP)
  add_test(NAME cli.bad.corrupt_step COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_step.sh ${APART_BIN}
           ${DATA}/costa2018-starter-motor/StarterMotor.step ${CMAKE_CURRENT_BINARY_DIR}/corrupt-step)
  set_tests_properties(cli.bad.corrupt_step PROPERTIES TIMEOUT 300)
endif()

# The exit-code table (docs/commands.md), and what stderr gets in a log and with --quiet.
add_test(NAME cli.exit_codes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh ${APART_BIN} ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/exit-codes)
add_test(NAME cli.progress_lines_and_quiet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_lines.sh ${APART_BIN} ${DATA}
         ${CMAKE_CURRENT_BINARY_DIR}/progress-lines)
add_test(NAME cli.mesh_folder COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh_folder.sh ${APART_BIN} ${CMAKE_CURRENT_BINARY_DIR}/mesh-folder)

# explode checks the plan against the assembly it is given.
add_test(NAME cli.explode.refuses_a_part_removed_twice COMMAND bash ${EXPECT} 2 "step 2: 'top' was removed before"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-part-twice.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-bad)
add_test(NAME cli.explode.refuses_moving_the_fixed_base COMMAND bash ${EXPECT} 2 "step 4: 'base' is fixed"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-moves-fixed-base.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-bad)
# The base: named when no part is fixed, kept with --base auto (the cylinder's body p1, its largest part), refused otherwise.
add_test(NAME cli.plan.base_auto_keeps_the_largest_part COMMAND bash -c "set -e; out=$('${APART_BIN}' plan --json --axes ${DATA}/giri2019-cylinder/assembly.yaml --base auto 2>&1); grep -q \"base: 'p1', the largest part (160000 mm^3), stays in place\" <<< \"$out\"; test $(grep -c '\"part\": \"p1\"' <<< \"$out\") -eq 0; test $(grep -c '\"part\": \"p2\"' <<< \"$out\") -eq 1")
add_test(NAME cli.plan.base_named_when_none_is_fixed COMMAND bash ${EXPECT} 0 "base: no part is fixed: every part is taken off; --base auto would keep 'p1'"
         ${APART_BIN} plan --axes ${DATA}/giri2019-cylinder/assembly.yaml)
add_test(NAME cli.plan.base_unknown_value COMMAND bash ${EXPECT} 2 "base is 'auto' or 'none', not 'plate'"
         ${APART_BIN} plan ${DATA}/peg-blind-hole/assembly.yaml --base plate)
# A budget stop prints the best plan so far with the lower bound the search proved, and exits 4 without one.
add_test(NAME cli.plan.budget_stop_prints_its_lower_bound COMMAND bash ${EXPECT} 0 "lower bound [0-9.]+ on the optimum \\(gap at most [0-9.]+ %\\)"
         ${APART_BIN} plan ${DATA}/giri2019-cylinder/assembly.yaml --axes --solver bnb --param stop_at_first=1)
add_test(NAME cli.plan.budget_stop_without_a_plan_exits_4 COMMAND bash ${EXPECT} 4 "^lower bound [0-9.]+ on the optimum$"
         ${APART_BIN} plan ${DATA}/giri2019-cylinder/assembly.yaml --axes --solver exact --param incumbent=0 --node-limit 3)
add_test(NAME cli.plan.seed_help_names_the_randomised_solvers COMMAND bash ${EXPECT} 0 "random seed \\[ga\\]"
         ${APART_BIN} plan --help)
add_test(NAME cli.explode.refuses_moving_the_plans_own_fixed_part COMMAND bash ${EXPECT} 2 "step 2: 'middle' is one of the plan's own fixed parts"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-moves-its-own-fixed-part.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-bad)
add_test(NAME cli.explode.refuses_an_unknown_fixed_part COMMAND bash ${EXPECT} 2 "fixed part 'plinth' is not in"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-fixed-part-unknown.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-bad)
add_test(NAME cli.explode.refuses_a_move_through_a_part COMMAND bash ${EXPECT} 2 "step 1: 'middle' cannot leave along \\(0, 0, 1\\) .*\\{top\\} still in its way"
         ${APART_BIN} explode ${DATA}/box-stack/assembly.yaml ${BAD}/plan-through-a-part.json --out ${CMAKE_CURRENT_BINARY_DIR}/explode-bad)
# Issue 35: explode applies the input options the plan records (here --exclude screw): nothing
# to repeat; an option given again wins, with a note (here it makes the plan unfit: refused).
add_test(NAME cli.explode.applies_the_plans_input_options COMMAND bash -c "set -e; d='${CMAKE_CURRENT_BINARY_DIR}/explode-exclude'; rm -rf \"$d\"; mkdir -p \"$d\"; '${APART_BIN}' plan --json '${DATA}/screw-two-plates/assembly.yaml' --exclude screw > \"$d/plan.json\" 2>/dev/null; '${APART_BIN}' explode '${DATA}/screw-two-plates/assembly.yaml' \"$d/plan.json\" --out \"$d/view\" 2> \"$d/applied.err\" > /dev/null; grep -q \"the plan's input options: --exclude screw\" \"$d/applied.err\"; test -e \"$d/view/exploded.gltf\"; set +e; out=$('${APART_BIN}' explode '${DATA}/screw-two-plates/assembly.yaml' \"$d/plan.json\" --exclude top_plate --out \"$d/other\" 2>&1); code=$?; set -e; echo \"$out\"; test $code -eq 2; grep -q 'the plan was made with --exclude screw; the options given now win' <<< \"$out\"; test ! -e \"$d/other/exploded.gltf\"")
add_test(NAME cli.explode.subassembly_steps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explode_subassembly.sh ${APART_BIN} ${DATA}
         ${CMAKE_CURRENT_BINARY_DIR}/explode-subassembly)
# "--subassemblies=false" turns the switch off (it was read as on).
add_test(NAME cli.plan.switch_off_is_honoured COMMAND bash ${EXPECT} 4 "can never leave"
         ${APART_BIN} plan ${DATA}/giri2019-connecting-rod/assembly.yaml --axes --solver exact --objective removals --subassemblies=false)
# Every JSON output validates against its JSON Schema in schemas/.
add_test(NAME cli.run.large_problems COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/large_run.sh ${APART_BIN} ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/large-run)
set_tests_properties(cli.run.large_problems PROPERTIES TIMEOUT 300)
add_test(NAME cli.json_schemas COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/json_schemas.sh ${APART_BIN} ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/json-schemas)
set_tests_properties(cli.json_schemas PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.export_ompl COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ompl_export.sh ${APART_BIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/configs/small.yaml ${DATA} ${CMAKE_CURRENT_BINARY_DIR}/export-ompl)
set_tests_properties(cli.export_ompl PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The documentation: the option reference is what the schema gives, and the site builds with
# MkDocs with warnings as errors (a broken link fails it).
add_test(NAME docs.benchmark_tables COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_tables.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/benchmark-tables)
add_test(NAME docs.site_builds COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/docs.sh --check $<TARGET_FILE:option-reference>)

# A cap (a zero-area triangle of three collinear corners sealing a T-junction): a defect as read,
# a sound solid after --repair caps, which says what it did.
add_test(NAME cli.inspect.cap_is_a_defect COMMAND bash ${EXPECT} 1 "degenerate faces" ${APART_BIN} inspect ${BAD}/capped-box.yaml)
add_test(NAME cli.inspect.repair_caps COMMAND bash ${EXPECT} 0 "solid 0: 1 caps removed .neighbour split at the middle corner." ${APART_BIN} inspect ${BAD}/capped-box.yaml --repair caps)
# A pinched vertex (two lobes of one solid touching at a corner): a defect as read; after
# --repair pinches one vertex per fan, and the touch at that point is no self-intersection.
add_test(NAME cli.inspect.pinch_is_a_defect COMMAND bash ${EXPECT} 1 "non-manifold vertex .1 vertices where separate fans of faces meet. at vertex .1, 1, 1." ${APART_BIN} inspect ${BAD}/pinched-blocks.yaml)
add_test(NAME cli.inspect.repair_pinches COMMAND bash ${EXPECT} 0 "solid 0: 1 pinched vertices split .one per fan of triangles." ${APART_BIN} inspect ${BAD}/pinched-blocks.yaml --repair pinches)
# An edge held by four faces (two cubes of one solid touching along it): a defect as read; after
# --repair pinches one edge per wedge of solid (its two ends split), and the touch along the
# line is no self-intersection.
add_test(NAME cli.inspect.edge_pinch_is_a_defect COMMAND bash ${EXPECT} 1 "non-manifold edge .1 non-manifold edges. at edge .1, 1, 0.-.1, 1, 1." ${APART_BIN} inspect ${BAD}/edge-pinched-blocks.yaml)
add_test(NAME cli.inspect.repair_edge_pinches COMMAND bash ${EXPECT} 0 "2 pinched vertices split .one per fan of triangles., 1 non-manifold edges split .one per wedge of solid." ${APART_BIN} inspect ${BAD}/edge-pinched-blocks.yaml --repair pinches)
# A face the tessellation lost (24 edges, planar): open as read; `--repair holes` closes it with
# that face, triangulated exactly (the volume is the comb's, 1050).
add_test(NAME cli.inspect.lost_face_is_a_defect COMMAND bash ${EXPECT} 1 "open boundary .24 boundary edges. at edge" ${APART_BIN} inspect ${BAD}/lost-top-face.yaml)
add_test(NAME cli.inspect.repair_lost_face COMMAND bash ${EXPECT} 0 "1 holes filled .the largest of 24 edges." ${APART_BIN} inspect ${BAD}/lost-top-face.yaml --repair holes)
add_test(NAME cli.inspect.repair_lost_face_volume COMMAND bash ${EXPECT} 0 "comb +1 +92 +1050 " ${APART_BIN} inspect ${BAD}/lost-top-face.yaml --repair holes)
