"""Plan the Costa 2018 starter motor from its STEP file through the Python module, with two
solvers, as papers/costa2018's configuration 1 does (repairs, 0.2 mm clearance, the CAD's
candidate directions, the tools file).

    PYTHONPATH=build/python python3 examples/python/plan_starter_motor.py
"""
import pathlib
import sys

import apart

data = pathlib.Path(__file__).resolve().parents[2] / "datasets" / "costa2018-starter-motor"
loaded = apart.load_problem(
    str(data / "StarterMotor.step"),
    deflection=0.1, repair=["all"], clearance="0.2", directions="cad",
    exclude=["Shaft-1", "Pinon-1", "RubberStopper-1"], fixed=["DriveGearCasing-1"],
    tools=str(data / "tools.txt"),
    on_message=lambda stage, text: print(f"{stage}: {text}", file=sys.stderr))
problem = loaded["problem"]
print(f"{len(problem.part_names)} parts, {loaded['table'].cell_count} directions, table {loaded['table_seconds']:.2f} s")
for solver in ("bnb", "exact"):
    result = apart.solve(problem, solver)
    proven = " (proven optimal)" if result.proven_optimal else ""
    print(f"{solver}: cost {result.cost:.3f}{proven}: {', '.join(result.sequence)}")
