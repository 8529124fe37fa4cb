"""The timing tables inside the docs' pages, generated from the benchmark runs kept in
docs/reference/data/ (what `bash scripts/benchmarks.sh --docs` writes there), so that no page
types a time by hand and none drifts from the run it cites.

A page marks each generated table:

    <!-- benchmark table: NAME -->
    (written by this script)
    <!-- end benchmark table -->

NAME is a layout below, or `family PROGRAM FAMILY` for a family's runs as they come (every
counter a column).

    python3 scripts/doc_tables.py fill DATA_DIR PAGE.md [PAGE.md ...]
    python3 scripts/doc_tables.py check DATA_DIR PAGE.md [PAGE.md ...]

`check` fails when a marked table is not what the data gives, when a layout finds a benchmark
missing from the data, or when a table row outside the marks holds a time (a typed timing).
"""
import pathlib
import re
import sys

from benchmark_data import cell, count_text, cpu, load_dir, time_text, wall
from benchmark_tables import family_table

BEGIN = re.compile(r"<!-- benchmark table: (.+?) -->")
END = "<!-- end benchmark table -->"
# A table cell holding a time: digits then a unit, as the docs write them.
TIMED_CELL = re.compile(r"\|[^|]*\d(\.\d+)? ?(ns|us|ms|s|min|h)\b[^|]*(?=\|)")
BUDGET_SECONDS = 60  # solver_benchmark's budget per run


class MissingRun(Exception):
    pass


USED = []  # the runs a table read, for its caption


def run(data, program, name):
    try:
        found = runs_of(data, program)[name]
        USED.append(found)
        return found
    except KeyError:
        raise MissingRun(f"{program} has no run '{name}' in the data") from None


def runs_of(data, program):
    if program not in data:
        raise MissingRun(f"no data of {program}")
    return data[program]["runs"]


def optional_run(data, program, name):
    found = data.get(program, {}).get("runs", {}).get(name)
    if found:
        USED.append(found)
    return found


def table(header, rows):
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]


def caption(runs):
    """Where the figures below come from: each program's run (a case run in its own process may
    be of another revision than its program's whole run)."""
    seen = []
    for b in runs:
        c = b.get("__context", {})
        revision = f", revision {c['revision']}" if "revision" in c else ""
        text = f"`{b['__program']}`, {cell(str(c.get('date', '?'))[:10])} on {cell(c.get('host_name', '?'))} ({cell(c.get('num_cpus', '?'))} CPUs{cell(revision)})"
        if text not in seen:
            seen.append(text)
    return ["Generated from " + "; ".join(seen) + " (`bash scripts/benchmarks.sh --docs`).", ""]


def pairs_text(b):
    pairs, coned = b["piece_pairs"], b.get("coned_pairs", b["piece_pairs"])
    return count_text(pairs) if coned == pairs else f"{count_text(pairs)} ({count_text(coned)})"


CONE_FAMILIES = [
    ("cube grid 4 x 4 x 4", "CubeGrid/4"), ("cube grid 6 x 6 x 6", "CubeGrid/6"), ("cube grid 8 x 8 x 8", "CubeGrid/8"),
    ("3 plates and 3 bolts on a base", "PlateStack/3"), ("4 plates and 4 bolts on a base", "PlateStack/4"),
    ("8 plates and 8 bolts", "PlateStack/8"), ("16 plates and 16 bolts", "PlateStack/16"),
    ("32 plates and 32 bolts", "PlateStack/32"), ("woodpile, 18 sticks of 6 boxes (108 boxes)", "Woodpile/18"),
    ("log cabin, 18 interlocking notched sticks (126 boxes)", "LogCabin/18"), ("log cabin, 24 sticks (168 boxes)", "LogCabin/24"),
]


def cone_families(data):
    p = "blocking_benchmark"
    rows = []
    for label, case in CONE_FAMILIES:
        new = run(data, p, f"BM_Cones_{case}")
        old = optional_run(data, p, f"BM_ConesAllCircles_{case}")
        every = optional_run(data, p, f"BM_ConesEveryPair_{case}")
        rows.append([label, count_text(new["parts"]), pairs_text(new),
                     count_text(old["cells"]) if old else "", time_text(wall(old)) if old else "",
                     count_text(new["cells"]), time_text(wall(new)), time_text(wall(every)) if every else ""])
    return table(["family", "parts", "piece pairs (coned)", "cells, every circle", "time",
                                     "cells, region boundaries", "time", "time, every piece pair coned"], rows)


STICK_MAZES = [("squares (4), interlocked", "4/1"), ("squares (4), separable", "4/0"), ("octagons (8)", "8/1"),
               ("16-gons", "16/1"), ("32-gons", "32/1")]


def stick_maze(data):
    p = "blocking_benchmark"
    rows = []
    for label, case in STICK_MAZES:
        b = run(data, p, f"BM_Cones_StickMaze/{case}")
        moving = int(b["separable_cells"])
        verdict = f"separable in {moving} cells" if moving else "interlocked"
        rows.append([label, count_text(b["pieces"]), pairs_text(b), count_text(b["kept_cones"]), count_text(b["cells"]),
                     count_text(b["regions"]), verdict, time_text(wall(b)), f"{b['max_rss_mib']:.0f} MiB"])
    return table(["pegs", "convex pieces", "piece pairs (coned)", "cones kept", "cells",
                                     "NDBG regions", "verdict", "time", "peak memory"], rows)


def stick_maze_premask(data):
    p = "blocking_benchmark"
    rows = []
    for label, case in [("squares (4)", "4/1"), ("32-gons", "32/1")]:
        far = run(data, p, f"BM_Cones_StickMaze/{case}")
        every = run(data, p, f"BM_ConesEveryPiecePair_StickMaze/{case}")
        rows.append([label, f"{time_text(wall(far))} (cones {time_text(far['cones_s'])})",
                     f"{time_text(wall(every))} (cones {time_text(every['cones_s'])})", f"{wall(every) / wall(far):.2f}x"])
    return table(["interlocked maze", "far piece pairs left unconed", "every piece pair coned",
                                     "ratio"], rows)


MESH_FAMILIES = [("cube grid {k} x {k} x {k}", "CubeGrid", [2, 3, 4, 6, 10]), ("log cabin, {k} sticks", "LogCabin", [6, 12, 18, 24]),
                 ("woodpile, {k} sticks", "Woodpile", [6, 12, 18]), ("{k} plates of 8 bolts on a base", "BoltedPlates", [11])]


def mesh_engine(data):
    p = "blocking_benchmark"
    rows = []
    for label, family, sizes in MESH_FAMILIES:
        for k in sizes:
            fast = run(data, p, f"BM_Meshes26_{family}/{k}")
            slow = run(data, p, f"BM_Meshes26Filter_{family}/{k}")
            rows.append([label.format(k=k), count_text(fast["parts"]), count_text(fast["face_pairs"]), time_text(wall(fast)),
                         f"{wall(fast) / fast['face_pairs'] * 1e9:.0f} ns", time_text(wall(slow)),
                         f"{wall(slow) / wall(fast):.1f}x"])
    return table(["assembly", "parts", "face pairs", "time", "per face pair",
                                     "interval filter and GMP", "ratio"], rows)


def solver_cell(b):
    nodes = f"{count_text(b['nodes'])} nodes"
    if b.get("proven"):
        return f"{time_text(wall(b))} ({nodes})"
    return f"not proven in {BUDGET_SECONDS} s ({nodes})"


def proven_cost(data, p, names):
    """The optimum of a problem, from the solvers that proved it; they must agree."""
    costs = {round(b["cost"], 9) for n in names if (b := optional_run(data, p, n)) and b.get("proven")}
    if len(costs) > 1:
        raise MissingRun(f"solvers proved different optima: {sorted(costs)} for {names}")
    return costs.pop() if costs else None


def solver_random(data):
    p = "solver_benchmark"
    columns = [("exact", ["exact", "exact_large"]), ("exact plain", ["exact_plain", "exact_plain_large"]),
               ("bnb (Algorithm 1)", ["bnb"]), ("bnb + tool/travel bounds + dominance", ["bnb_bounds", "bnb_bounds_large"])]
    sizes = sorted({int(k.split("/")[2]) for k in runs_of(data, p) if k.startswith("BM_Random/")})
    rows = []
    for n in sizes:
        names = [f"BM_Random/{v}/{n}" for _, variants in columns for v in variants]
        row = [str(n)]
        for _, variants in columns:
            b = next((b for v in variants if (b := optional_run(data, p, f"BM_Random/{v}/{n}"))), None)
            row.append(solver_cell(b) if b else "")
        greedy = optional_run(data, p, f"BM_Random/greedy/{n}")
        best = proven_cost(data, p, names)
        row.append(f"{greedy['cost']:.2f} / {best:.2f}" if greedy and best is not None else "")
        rows.append(row)
    largest = []
    for label, variants in columns:
        proven = [n for n in sizes for v in variants if (b := optional_run(data, p, f"BM_Random/{v}/{n}")) and b.get("proven")]
        largest.append(f"{label} {max(proven)} parts" if proven else f"{label} none")
    return table(["parts"] + [c for c, _ in columns] + ["greedy cost / optimum"], rows) + [
        "", f"Largest proven optimal within {BUDGET_SECONDS} s in this run: " + "; ".join(largest) + "."]


def solver_bolted(data):
    p = "solver_benchmark"
    columns = [("exact", "exact"), ("exact, no symmetry", "exact_nosym"), ("bnb", "bnb"), ("bnb, no symmetry", "bnb_nosym")]
    rows = []
    for plates in [3, 7, 11]:
        first = run(data, p, f"BM_BoltedPlates/exact/{plates}")
        rows.append([f"{plates} ({count_text(first['parts'])})"] +
                    [solver_cell(run(data, p, f"BM_BoltedPlates/{v}/{plates}")) for _, v in columns])
    return table(["plates (parts)"] + [c for c, _ in columns], rows)


def solver_selective(data):
    p = "solver_benchmark"
    columns = [("exact", "exact"), ("mwp", "mwp"), ("pie", "pie"), ("ga", "ga"), ("ga, the paper's decoding", "ga_paper")]
    rows = []
    for n in [8, 16, 24, 32, 40]:
        row = [str(n)]
        for _, v in columns:
            b = run(data, p, f"BM_Selective/{v}/{n}")
            removals = int(b["removals"])
            row.append(f"{removals} in {time_text(wall(b))}" if removals >= 0 else f"no plan ({time_text(wall(b))})")
        rows.append(row)
    return table(["parts"] + [c for c, _ in columns], rows)


def precedence(data):
    p = "precedence_benchmark"
    rows = []
    for k in [6, 12, 18]:
        and_or = run(data, p, f"BM_AndOr_LogCabin/{k}")
        rows.append([f"log cabin, {k} sticks", count_text(and_or["cells"]), time_text(wall(and_or)),
                     time_text(wall(run(data, p, f"BM_Ndbg_LogCabin/{k}"))),
                     time_text(wall(run(data, p, f"BM_SeparableAllCells_LogCabin/{k}")))])
    return table(["assembly", "cells (region boundaries)", "AND/OR families", "NDBG",
                                     "minimal separable subassemblies in every cell"], rows)


# Issue 36's targets for the continuous cells, beside the case they are for.
CAD_CELL_CASES = [("eight tessellated cylinders (`cylinders` family)", "EightCylinders", "< 1 s"),
                  ("as1 (18 parts, bare-STEP defaults)", "As1", "< 10 s"), ("ADXL mount (11 parts)", "MiniSBAdxlMount", "< 10 s"),
                  ("DIN mount (8 parts)", "DinMount", "< 10 s"), ("slanted key (3 parts)", "SlantedKey", "")]


def cad_cells(data):
    p = "cad_cells_benchmark"
    rows = []
    for label, case, target in CAD_CELL_CASES:
        cells = run(data, p, f"continuous_cells/{case}")
        mesh = optional_run(data, p, f"cad_directions/{case}")
        stages = ", ".join(f"{name} {time_text(cells[k])}" for name, k in
                           [("patch cones", "patch_s"), ("masking", "mask_s"), ("unions", "union_s"), ("fill", "fill_s")]
                           if cells.get(k))
        rows.append([label, time_text(wall(cells)), count_text(cells["cells"]), stages,
                     f"{time_text(wall(mesh))} ({count_text(mesh['cells'])})" if mesh else "",
                     f"{wall(cells) / wall(mesh):.0f}x" if mesh else "", target])
    return table(["case", "continuous cells", "cells", "stages (CPU over both cores)",
                                     "mesh engine, CAD + cube directions", "ratio", "issue 36 target"], rows)


BARE_STEP_FILES = [("As1", "`realcad/as1-oc-214.stp`"), ("MG17", "`realcad/MG17-G10.step`"),
                   ("DinMount", "`realcad/SKR_E3_V3_Din_Mount.step`"), ("HallEndstop", "`realcad/Hall_Effect_XY_Endstop.step`"),
                   ("MiniSBAdxlMount", "`realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step`"),
                   ("DaylightBoard", "`realcad/Daylight_Disco_XXL.step`"), ("HotendMountBambu", "`realcad/Hotend_Mount_Bambu_X1C.step`"),
                   ("BowdenModule", "`realcad/Stealthburner_Bowden_Module.step`"),
                   ("StarterMotor", "`costa2018-starter-motor/StarterMotor.step`"), ("Toolhead33", "`toolhead-33/toolhead.step`"),
                   ("SlantedKey", "`slanted-key/slanted-key.step`")]


def yes_no(x):
    return "yes" if x else "no"


def bare_step(data, suffix="", files=BARE_STEP_FILES):
    p = "realcad_benchmark"
    rows = []
    for case, label in files:
        b = run(data, p, f"bare_step/{case}{suffix}")
        steps = int(b["steps"])
        taken = [name for name, k in [("units planned as one part", "units"), ("subassembly steps", "subassemblies"),
                                      ("parts passing through", "passing"), ("continuous cells", "fallback_cells"),
                                      ("connected states dropped", "unconnected")] if b.get(k)]
        plan = f"{steps} steps" if steps >= 0 else "no plan"
        if b.get("bench_steps"):  # older runs have no bench counters
            plan += f" + {int(b['bench_steps'])} on the bench"
        rows.append([label, count_text(b["parts"]), plan, yes_no(b["proven"]),
                     f"{b['cost']:.4g}" if steps >= 0 else "", count_text(b["cells"]), ", ".join(taken) or "none",
                     time_text(b["table_s"]), time_text(wall(b))])
    return table(["file", "parts planned", "plan", "proven optimal", "cost", "directions (cells)",
                                     "what the defaults did", "blocking table", "time"], rows)


def bare_step_cells(data):
    return bare_step(data, "OnContinuousCells", [(c, f) for c, f in BARE_STEP_FILES
                                                  if optional_run(data, "realcad_benchmark", f"bare_step/{c}OnContinuousCells")])


CONFIG_CASES = [("As1", "as1 (`as1.yaml`, axes)"), ("DinMount", "DIN mount (`din-mount.yaml`, CAD)"),
                ("MG17", "MG17 gearbox (`mg17.yaml`, CAD)"), ("HallEndstop", "Hall-effect board (`hall-endstop.yaml`, CAD, `removals`)"),
                ("StarterMotorInferredJoints", "starter motor (config 1, joints inferred, 0.1 mm tessellation, CAD)"),
                ("Toolhead33", "toolhead (`toolhead-33/toolhead.yaml`, CAD, beam search)")]


def step_to_plan(data):
    p = "realcad_benchmark"
    rows = []
    for case, label in CONFIG_CASES:
        b = run(data, p, f"step_to_plan/{case}")
        steps = int(b["steps"])
        rows.append([label, count_text(b["parts"]), f"{steps} steps" if steps >= 0 else "no plan",
                     yes_no(b["proven_optimal"]), count_text(b["cells"]), time_text(b["table_s"]), time_text(wall(b))])
    return table(["assembly", "parts", "plan", "proven optimal", "directions", "blocking table", "time"], rows)


def inspect_step(data):
    p = "realcad_benchmark"
    rows = []
    for case, label in [("StarterMotorAt0_03mm", "starter motor at 0.03 mm"), ("Toolhead33At50kTriangles", "toolhead at 0.01 mm, 0.1 rad")]:
        b = run(data, p, f"inspect_step/{case}")
        rows.append([label, count_text(b["parts"]), count_text(b["triangles"]), count_text(b["contacts"]),
                     count_text(b["defects"]), time_text(wall(b))])
    return table(["assembly", "parts", "triangles", "contacts", "findings", "time"], rows)


MOTOR_STAGES = [("BM_Motor_Import", "read and import the STEP file"), ("BM_Motor_RepairAndClearance", "repairs and 0.2 mm clearance"),
                ("BM_Motor_Table_Axes", "mesh engine, 6 axis directions"), ("BM_Motor_Table_Cube26", "mesh engine, 26 cube directions"),
                ("BM_Motor_Table_CadDirections", "mesh engine, CAD candidate directions"),
                ("BM_Motor_Pipeline_Axes", "the pipeline, STEP file to problem, axes"),
                ("BM_Motor_Pipeline_CadDirections", "the pipeline, STEP file to problem, CAD directions")]


def starter_motor(data):
    p = "starter_motor_benchmark"
    rows = [[label, time_text(wall(run(data, p, name))), time_text(cpu(run(data, p, name)))] for name, label in MOTOR_STAGES]
    return table(["stage", "wall", "CPU"], rows)


def mesh_check(data):
    p = "mesh_check_benchmark"
    rows = []
    for rings in [100, 300, 1000]:
        fast = run(data, p, f"BM_Check_Decimal/{rings}")
        slow = optional_run(data, p, f"BM_Check_Rational/{rings}")
        rows.append([count_text(fast["triangles"]), time_text(wall(fast)), time_text(wall(slow)) if slow else "",
                     f"{wall(slow) / wall(fast):.1f}x" if slow else ""])
    return table(["sphere, triangles", "integer paths", "rational paths", "ratio"], rows)


LAYOUTS = {"cone-families": cone_families, "stick-maze": stick_maze, "stick-maze-premask": stick_maze_premask,
           "mesh-engine": mesh_engine, "precedence": precedence, "bare-step": bare_step, "bare-step-cells": bare_step_cells,
           "step-to-plan": step_to_plan, "inspect-step": inspect_step, "cad-cells": cad_cells, "starter-motor": starter_motor, "mesh-check": mesh_check, "solver-random": solver_random, "solver-bolted": solver_bolted,
           "solver-selective": solver_selective}


def render(name, data):
    USED.clear()
    lines = layout(name, data)
    return caption(USED) + lines


def layout(name, data):
    words = name.split()
    if words[0] == "family" and len(words) == 3:
        program, family = words[1], words[2]
        rows = [b for k, b in runs_of(data, program).items() if k.split("/")[0] == family]
        if not rows:
            raise MissingRun(f"{program} has no runs of {family}")
        USED.extend(rows)
        return family_table(family, rows)
    if name not in LAYOUTS:
        raise MissingRun(f"unknown table '{name}' (known: {', '.join(LAYOUTS)}, or 'family PROGRAM FAMILY')")
    return LAYOUTS[name](data)


def rewrite(text, data, page):
    """The page with every marked table generated again; the typed timings found outside marks."""
    out, typed, lines, i = [], [], text.split("\n"), 0
    while i < len(lines):
        line = lines[i]
        m = BEGIN.fullmatch(line.strip())
        if m:
            end = next((j for j in range(i + 1, len(lines)) if lines[j].strip() == END), None)
            if end is None:
                raise MissingRun(f"{page}:{i + 1}: '{line.strip()}' has no '{END}'")
            out += [line] + render(m.group(1), data) + [END]
            i = end + 1
            continue
        if line.startswith("|") and TIMED_CELL.search(line):
            typed.append(f"{page}:{i + 1}: a typed timing in a table (generate it: scripts/doc_tables.py): {line[:100]}")
        out.append(line)
        i += 1
    return "\n".join(out), typed


def main():
    mode, directory, pages = sys.argv[1], sys.argv[2], sys.argv[3:]
    data = load_dir(directory)
    failures = []
    for page in pages:
        path = pathlib.Path(page)
        text = path.read_text(encoding="utf-8")
        try:
            new, typed = rewrite(text, data, page)
        except MissingRun as e:
            failures.append(f"{page}: {e}")
            continue
        failures += typed
        if mode == "fill":
            if new != text:
                path.write_text(new, encoding="utf-8")
                print(f"doc_tables: wrote {page}", file=sys.stderr)
        elif new != text:
            failures.append(f"{page}: its generated tables are not what {directory} gives: "
                            "run python3 scripts/doc_tables.py fill")
    for f in failures:
        print(f"doc_tables: {f}", file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
