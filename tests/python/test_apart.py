"""The Python module against the library's own answers: loading, checking, blocking tables,
problems, every solver, validation, experiment configs, NumPy meshes in and out, errors."""
import os
import pathlib
from fractions import Fraction

import numpy as np
import pytest

import apart

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "datasets"


def box(lo, hi):
    """An axis-aligned box as (vertices, triangles), outward."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = np.array([[x0, y0, z0], [x1, y0, z0], [x1, y1, z0], [x0, y1, z0],
                  [x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]], dtype=float)
    t = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
    return v, t


def test_load_and_inspect_box_stack():
    a = apart.load(str(DATA / "box-stack/assembly.yaml"))
    assert a.part_names == ["base", "bottom", "middle", "top"]
    report = apart.inspect(a)
    assert report["valid"] and report["defects"] == []
    assert sorted(c["parts"] for c in report["contacts"]) == [["base", "bottom"], ["bottom", "middle"], ["middle", "top"]]
    assert all(c["kind"] == "face" for c in report["contacts"])


def test_meshes_in_and_out_as_numpy_arrays():
    v, t = box((0, 0, 0), (1, 1, 1))
    a = apart.assembly_from_meshes([
        {"name": "base", "vertices": v * 4 - [0, 0, 4], "triangles": t, "fixed": True},
        {"name": "cube", "vertices": v, "triangles": t},
    ])
    out_v, out_t = a.meshes("cube")[0]
    assert out_v.dtype == np.float64 and out_v.shape == (8, 3)
    np.testing.assert_array_equal(out_v, v)
    np.testing.assert_array_equal(out_t, t)
    table = apart.blocking_table(a, directions="axes")
    free = sorted(table.cell(c)["direction"] for c in table.removable("cube"))
    assert free == sorted([(1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0)])
    # It rests on the base: blocked downward by it, locally too.
    down = [c for c in range(table.cell_count) if table.cell(c)["direction"] == (0.0, 0.0, -1.0)][0]
    assert table.blockers("cube", down) == ["base"]
    assert table.blockers("cube", down, scope="local") == ["base"]


def test_hostile_assemblies_from_meshes_are_refused():
    # Issue 34: the checks of an assembly file hold for Python's assemblies too.
    v, t = box((0, 0, 0), (1, 1, 1))
    with pytest.raises(apart.InputError, match="duplicate part name 'a'"):
        apart.assembly_from_meshes([{"name": "a", "vertices": v, "triangles": t}, {"name": "a", "vertices": v + 2, "triangles": t}])
    with pytest.raises(apart.InputError, match="part 'a': no triangles: no solid"):  # was an IndexError inside
        apart.assembly_from_meshes([{"name": "a", "vertices": np.zeros((0, 3)), "triangles": np.zeros((0, 3), dtype=np.int64)}])
    with pytest.raises(apart.InputError, match="unknown units 'parsec'"):
        apart.assembly_from_meshes([{"name": "a", "vertices": v, "triangles": t}], units="parsec")
    one = apart.assembly_from_meshes([{"name": "a", "vertices": v, "triangles": t}, {"name": "b", "vertices": v + [0, 0, 1], "triangles": t}])
    other = apart.assembly_from_meshes([{"name": "x", "vertices": v, "triangles": t}, {"name": "y", "vertices": v + [0, 0, 1], "triangles": t}])
    with pytest.raises(apart.InputError, match="the table is not this assembly's"):
        apart.problem(one, apart.blocking_table(other, directions="axes"))


def test_doubles_convert_exactly_and_overlaps_have_exact_volumes():
    v, t = box((0, 0, 0), (1, 1, 1))
    a = apart.assembly_from_meshes([
        {"name": "a", "vertices": v, "triangles": t},
        {"name": "b", "vertices": v + [0.1, 0, 0], "triangles": t},
    ])
    report = apart.inspect(a)
    assert not report["valid"]
    # The overlap is 1 x 1 x (1 - 0.1) with 0.1 the double it really is, not a tenth.
    assert Fraction(report["overlaps"][0]["measure_exact"]) == 1 - Fraction(0.1)
    assert Fraction(report["overlaps"][0]["measure_exact"]) != Fraction(9, 10)


def test_unsound_solids_raise_naming_the_part_instead_of_crashing():
    v, t = box((0, 0, 0), (1, 1, 1))
    flipped = t.copy()
    flipped[0] = flipped[0][::-1]
    a = apart.assembly_from_meshes([{"name": "lid", "vertices": v, "triangles": flipped},
                                    {"name": "cube", "vertices": v + 5, "triangles": t}])
    with pytest.raises(apart.InputError, match="part 'lid' solid 0"):
        apart.blocking_table(a)
    with pytest.raises(apart.InputError, match="triangle 0 names vertex 9 of 8"):
        apart.assembly_from_meshes([{"name": "x", "vertices": v, "triangles": t + 9 - t[0, 0]}])


def test_every_solver_plans_and_none_beats_the_exact_optimum():
    loaded = apart.load_problem(str(DATA / "screw-two-plates/assembly.yaml"), directions="cube", objective="removals",
                                targets=["top_plate"])
    problem = loaded["problem"]
    assert problem.part_names == ["bottom_plate", "top_plate", "screw"]
    exact = apart.solve(problem, "exact")
    assert exact.found and exact.proven_optimal and exact.cost == 2.0
    assert exact.sequence == ["screw", "top_plate"]
    assert exact.lower_bound == 2.0  # proven: the bound is the cost
    stopped = apart.solve(problem, "bnb", nodes=1)
    assert not stopped.proven_optimal and stopped.stopped_by == "nodes" and 0 <= stopped.lower_bound <= 2.0
    assert apart.solve(problem, "greedy").lower_bound is None  # a heuristic proves no bound
    for solver in apart.solvers():
        r = apart.solve(problem, solver["name"], seed=3)
        assert r.found, solver["name"]
        assert r.cost >= exact.cost, solver["name"]
        assert apart.validate(problem, r.sequence) == "", solver["name"]
    assert apart.validate(problem, ["top_plate"]) == "step 1: top_plate cannot leave"
    plan = exact.json()
    assert [s["part"] for s in plan["plan"]["steps"]] == ["screw", "top_plate"]


def test_solver_registry_declares_parameters_and_capabilities():
    solvers = {s["name"]: s for s in apart.solvers()}
    assert set(solvers) == {"beam", "bnb", "exact", "ga", "greedy", "mwp", "pie"}
    assert solvers["exact"]["capabilities"]["proves_optimality"]
    assert solvers["bnb"]["capabilities"]["search_tree"]
    assert solvers["mwp"]["capabilities"]["minimises"] == ["removals"]
    assert solvers["exact"]["capabilities"]["connected"] and not solvers["mwp"]["capabilities"]["connected"]
    assert {p["name"] for p in solvers["beam"]["params"]} == {"width", "bound"}


def test_errors_carry_the_librarys_messages():
    path = str(DATA / "box-stack/assembly.yaml")
    with pytest.raises(apart.InputError, match="clearance must not be negative"):
        apart.load_problem(path, clearance="-1")
    with pytest.raises(apart.InputError, match="unknown option 'clearence'"):
        apart.load_problem(path, clearence="1")
    with pytest.raises(apart.InputError, match="a start coordinate needs a finite number, got 'nan'"):
        apart.load_problem(path, start=[float("nan"), 0, 0])
    with pytest.raises(apart.InputError, match="unknown target part 'lid'"):
        apart.load_problem(path, targets="lid")
    with pytest.raises(apart.InputError, match="assembly file not found"):
        apart.load(str(DATA / "nowhere.yaml"))
    # Options named in a message read as keyword arguments, not as the command line's flags.
    with pytest.raises(apart.InputError, match=r"a direction set \(directions=axes, directions=cube, directions=FILE, directions=cad\)"):
        apart.load_problem(str(DATA / "2d-peg-in-slot/assembly.yaml"), two_step=True)
    problem = apart.load_problem(path, directions="axes")["problem"]
    with pytest.raises(apart.InputError, match="has no parameter 'depth'"):
        apart.solve(problem, "beam", params={"depth": "3"})
    with pytest.raises(apart.InputError, match="unknown solver 'tabu'"):
        apart.solve(problem, "tabu")


def test_a_clearance_is_a_number_a_fraction_or_a_rational_string():
    path = str(DATA / "box-stack/assembly.yaml")
    said = {}
    for value in (0.01, Fraction(1, 100), "1/100", "0.01"):
        seen = []
        apart.load_problem(path, directions="axes", clearance=value, on_message=lambda stage, text: seen.append((stage, text)))
        said[str(value)] = [t for s, t in seen if s == "clearance"]
    assert said["0.01"] and all(v == said["0.01"] for v in said.values()), said
    with pytest.raises(apart.InputError, match="clearance must not be negative"):
        apart.load_problem(path, clearance=-0.5)


def test_messages_go_to_the_callback():
    seen = []
    apart.load_problem(str(DATA / "box-stack/assembly.yaml"), directions="axes", clearance="1/100",
                       on_message=lambda stage, text: seen.append(stage))
    assert "clearance" in seen and "mesh engine" in seen


def test_run_a_config_into_a_store(tmp_path):
    config = (ROOT / "tests/tools/configs/small.yaml").read_text()
    config = config.replace("OUTDIR", str(tmp_path / "out")).replace("DATA", str(DATA))
    path = tmp_path / "small.yaml"
    path.write_text(config)
    first = apart.run(str(path))
    assert first["ran"] == 6 and len(first["records"]) == 6
    assert first["records"][0]["dataset"] == "stack" and first["records"][0]["solver"] == "exact"
    assert os.path.exists(os.path.join(first["directory"], "runs.jsonl"))
    again = apart.run(str(path))
    assert again["ran"] == 0 and again["resumed"] == 6
    assert [r["key"] for r in again["records"]] == [r["key"] for r in first["records"]]


def test_a_bare_step_file_takes_the_defaults_for_one_unless_strict():
    # Issue 35: as `apart plan FILE.step`: the pin leaves, the block (the largest part) stays.
    step = str(DATA / "step-multi-file/assembly.step")
    messages = []
    loaded = apart.load_problem(step, on_message=lambda stage, text: messages.append((stage, text)))
    assert loaded["defaults"] == ["joints", "base", "repair", "clearance", "directions", "overlaps", "inserts", "connected", "contact_gap"]
    # The library names options by their keys; Python spells them as its keyword arguments.
    assert any(stage == "defaults" and "strict=True" in text and "--" not in text for stage, text in messages)
    assert apart.solve(loaded["problem"], "exact").sequence == ["pin-1"]
    for strict in (apart.load_problem(step, strict=True), apart.load_problem(step, directions="cube")):
        assert strict["defaults"] == []
        assert len(apart.solve(strict["problem"], "exact").sequence) == 2
    # A solver that plans by its own rules gets no connected states (it would refuse them).
    assert "connected" in apart.plan(step, "bnb").json()["input"]["defaults"]
    assert "connected" not in apart.plan(step, "ga", seconds=5).json()["input"]["defaults"]


def test_parts_that_interpenetrate_with_no_joint_are_planned_as_one_unit(tmp_path):
    # Issue 35: overlaps="units" (a bare STEP input's default) plans the two boxes as one part.
    boxes = tmp_path / "boxes.yaml"
    boxes.write_text("units: mm\nparts:\n  - {name: a, box: [[0,0,0],[2,2,2]]}\n  - {name: b, box: [[1,1,1],[3,3,3]]}\n"
                     "  - {name: c, box: [[0,0,-1],[3,3,0]]}\n")
    with pytest.raises(apart.InputError, match="overlapping part pair"):
        apart.load_problem(str(boxes), directions="cube")
    loaded = apart.load_problem(str(boxes), directions="cube", overlaps="units", fixed=["c"])
    assert loaded["units"] == [{"name": "a+b", "parts": ["a", "b"], "overlap_volume": "1"}]
    assert apart.solve(loaded["problem"], "exact").sequence == ["a+b"]


def test_where_the_units_leave_no_plan_the_passing_reading_has_one(tmp_path):
    # A cover x seated in the frame f (leaves along +y only) and drawn into the block y: as a unit
    # with y it can leave neither way (g holds y from above); read as passing through, x lifts off
    # along +y and y slides out along +x: what `apart plan` falls back to.
    cover = tmp_path / "cover.yaml"
    cover.write_text("units: mm\nparts:\n  - {name: f, box: [[0,0,0],[10,10,10]]}\n  - {name: y, box: [[10,0,0],[20,10,10]]}\n"
                     "  - {name: x, box: [[-5,8,0],[15,12,10]]}\n  - {name: g, box: [[15,10,0],[25,12,10]]}\n"
                     "annotations:\n  - {fit: [x, f], axis: [0, 1, 0]}\n")
    loaded = apart.load_problem(str(cover), directions="axes", overlaps="units", fixed=["f", "g"], objective="removals")
    assert [u["name"] for u in loaded["units"]] == ["y+x"]
    assert apart.solve(loaded["problem"], "exact").sequence == []
    assert sorted(apart.solve(loaded["passing"], "exact").sequence) == ["x", "y"]
    assert apart.load_problem(str(cover), directions="axes", fixed=["f", "g"], overlaps="pass")["passing"] is None


def test_ndbg_is_the_report_the_command_line_prints():
    """apart.ndbg returns what `apart ndbg --json` prints (one report, built by the library)."""
    import json
    import subprocess
    path = str(DATA / "box-stack/assembly.yaml")
    report = apart.ndbg(apart.load(path))
    apart_bin = ROOT / "build" / "tools" / "apart"
    if "APART_BIN" in os.environ:
        apart_bin = pathlib.Path(os.environ["APART_BIN"])
    printed = json.loads(subprocess.run([str(apart_bin), "ndbg", "--json", path], check=True, capture_output=True, text=True).stdout)
    assert report == printed
    assert report["schema"].startswith("apart-ndbg/") and report["separable"] is not None
    assert [p["name"] for p in report["parts"]] == ["base", "bottom", "middle", "top"]


def test_inspect_is_the_report_the_command_line_prints():
    """apart.inspect returns what `apart inspect --json` prints (one report, built by the library)."""
    import json
    import subprocess
    path = str(DATA / "screw-two-plates/assembly.yaml")
    apart_bin = pathlib.Path(os.environ.get("APART_BIN", ROOT / "build" / "tools" / "apart"))
    printed = json.loads(subprocess.run([str(apart_bin), "inspect", "--json", path], check=True, capture_output=True, text=True).stdout)
    assert apart.inspect(apart.load(path)) == printed


def test_a_python_plan_is_the_command_lines_plan_file_and_explodes(tmp_path):
    """Result.json() is what `apart plan --json` prints, with how the plan was made, so that
    `apart explode` reads a plan made in Python back with the options it was made with."""
    import json
    import subprocess
    path = str(DATA / "box-stack/assembly.yaml")
    apart_bin = ROOT / "build" / "tools" / "apart"
    if "APART_BIN" in os.environ:
        apart_bin = pathlib.Path(os.environ["APART_BIN"])
    plan = apart.solve(apart.load_problem(path, directions="axes", objective="removals")["problem"], "exact").json()
    printed = json.loads(subprocess.run([str(apart_bin), "plan", "--json", "--axes", "--objective", "removals", "--solver", "exact", path],
                                        check=True, capture_output=True, text=True).stdout)
    for document in (plan, printed):
        del document["stats"]  # timings differ from run to run
    # The command line records --axes as the option it is (directions), as Python does.
    assert plan["input"]["options"] == {"directions": ["axes"], "objective": ["removals"], "solver": ["exact"]}
    assert plan == printed
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    done = subprocess.run([str(apart_bin), "explode", path, str(tmp_path / "plan.json"), "--out", str(tmp_path / "view")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_plan_of_a_bare_step_file_is_the_command_lines_with_its_fallback():
    """apart.plan(FILE.step) is `apart plan FILE.step`: the defaults, then, after the proof that
    no plan exists along the finite directions (the slanted key leaves only between them), the
    plan on continuous cells, recorded the same way; load_problem + solve alone stops at the proof."""
    import json
    import subprocess
    path = str(DATA / "slanted-key/slanted-key.step")
    apart_bin = pathlib.Path(os.environ.get("APART_BIN", ROOT / "build" / "tools" / "apart"))
    messages = []
    result = apart.plan(path, on_message=lambda stage, text: messages.append((stage, text)))
    assert result.found and result.proven_optimal
    assert result.sequence == ["cover-1", "slanted key-1"]  # the block is the base
    plan = result.json()
    assert plan["input"]["defaults"]["directions"] == ["continuous"]
    assert any(stage == "defaults" for stage, _ in messages)
    printed = json.loads(subprocess.run([str(apart_bin), "plan", "--json", path], check=True, capture_output=True, text=True).stdout)
    for document in (plan, printed):
        del document["stats"]  # timings differ from run to run
    assert plan == printed
    alone = apart.solve(apart.load_problem(path)["problem"], "bnb")
    assert not alone.found and alone.proven_optimal  # the finite directions' proof, which plan() goes past
    with pytest.raises(apart.InputError, match="unknown option"):
        apart.plan(path, no_such_option=1)
