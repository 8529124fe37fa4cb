# Type stubs of the module `apart` (python/apart_module.cpp). Kept beside the module and installed
# with it by `pip install .`; tests/python/test_stubs.py checks that every public name of the module
# is here, and nothing else. Keyword options (**options) are the config keys of the option schema
# (`apart.options()`, docs/reference/options.md): e.g. clearance (a number, a fractions.Fraction or
# an exact rational string), directions, exclude, fixed, tools, objective.
from fractions import Fraction
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy
import numpy.typing

OnMessage = Optional[Callable[[str, str], None]]
Option = Union[str, int, float, bool, Fraction, Sequence[str]]

class InputError(ValueError):
    """Bad input: the message names the file, line, part or option."""

class Assembly:
    """Parts with exact solids, placements and metadata."""
    @property
    def source(self) -> str: ...
    @property
    def dimension(self) -> int: ...
    @property
    def units(self) -> str: ...
    @property
    def part_names(self) -> List[str]: ...
    @property
    def parts(self) -> List[Dict[str, Any]]: ...
    def meshes(self, part: str) -> List[Tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int64]]]:
        """The part's placed solids as (vertices N x 3 float64, triangles M x 3 int64) pairs."""

class BlockingTable:
    """For every part and direction cell, the parts that block it."""
    @property
    def part_names(self) -> List[str]: ...
    @property
    def cell_count(self) -> int: ...
    @property
    def continuous(self) -> bool: ...
    def cell(self, cell: int) -> Dict[str, Any]:
        """A cell's dimension and representative direction (floats, and exact rationals as strings)."""
    def blockers(self, part: str, cell: int, scope: str = "global") -> List[str]: ...
    def removable(self, part: str, remaining: Optional[Sequence[str]] = None, scope: str = "global") -> List[int]: ...
    def separable(self, subset: Sequence[str], remaining: Optional[Sequence[str]] = None, scope: str = "global") -> List[int]: ...

class Problem:
    """A planning problem on a blocking table: objective, fixed parts, targets, tools."""
    @property
    def part_names(self) -> List[str]: ...
    @property
    def table(self) -> BlockingTable: ...
    @property
    def objective(self) -> str: ...
    @property
    def fixed(self) -> List[str]: ...
    @property
    def targets(self) -> List[str]: ...
    @property
    def never_removable(self) -> List[str]: ...

class Result:
    """A solver's plan (or none) and statistics."""
    @property
    def found(self) -> bool: ...
    @property
    def cost(self) -> Optional[float]: ...
    @property
    def sequence(self) -> List[str]: ...
    @property
    def proven_optimal(self) -> bool: ...
    @property
    def stopped_by(self) -> str: ...
    @property
    def lower_bound(self) -> float: ...
    @property
    def stats(self) -> Dict[str, Any]: ...
    def json(self) -> Dict[str, Any]:
        """The plan as `apart plan --json` prints it, with how it was made (the input, its options
        by key, the solver): a file `apart explode` reads back."""

def assembly_from_meshes(parts: Sequence[Mapping[str, Any]], units: str = "mm") -> Assembly:
    """An assembly from [{'name', 'vertices' (N x 3), 'triangles' (M x 3), 'fixed'?, 'tool'?}, ...]."""
def load(path: str, on_message: OnMessage = None, **options: Option) -> Assembly:
    """Load an assembly file, a STEP file, a folder of meshes or a generated family."""
def inspect(assembly: Assembly, contacts: bool = True) -> Dict[str, Any]:
    """What `apart inspect --json` prints: parts, contacts, fits, inferred joints, defects, overlaps and their classes."""
def blocking_table(assembly: Assembly, **options: Option) -> BlockingTable:
    """The blocking table with the table options (directions, engine, two_step)."""
def ndbg(assembly: Assembly, **options: Option) -> Dict[str, Any]:
    """What `apart ndbg --json` prints: cells, distinct graphs, NDBG regions, free cells, separability, the certificate."""
def problem(assembly: Assembly, table: BlockingTable, **options: Option) -> Problem:
    """A Problem with the planning options (objective, targets, fixed, tools, ...)."""
def load_problem(path: str, on_message: OnMessage = None, **options: Option) -> Dict[str, Any]:
    """Load, check, build the table and the Problem: {'problem', 'table', 'assembly', 'defaults', 'units', 'passing', 'table_seconds'}."""
def options() -> List[Dict[str, str]]:
    """Every option: its config key (the keyword), flag and help."""
def solvers() -> List[Dict[str, Any]]:
    """Every registered solver: name, summary, parameters, capabilities."""
def solve(problem: Problem, solver: str = "bnb", params: Mapping[str, str] = ..., seconds: float = 0.0, nodes: int = 0,
          seed: int = 1) -> Result:
    """Solve with a registered solver; the plan is re-checked (an invalid plan raises RuntimeError)."""
def plan(path: str, solver: str = "bnb", params: Mapping[str, str] = ..., seconds: Optional[float] = None, nodes: int = 0,
         seed: int = 1, on_message: OnMessage = None, **options: Option) -> Result:
    """What `apart plan PATH` does: load (a bare STEP file with its defaults), solve, and for a bare STEP file the
    default budget (seconds=None: 15 s, 0: none), bounds and fallbacks after a proof that no plan exists; certified;
    each subassembly a step takes out planned apart on the bench (json()["bench"])."""
def validate(problem: Problem, sequence: Sequence[str]) -> str:
    """'' when removing the parts in this order is a valid plan, else the first problem."""
def run(config: str, fresh: bool = False, jobs: int = 1, shard: str = "", on_message: OnMessage = None) -> Dict[str, Any]:
    """Run an experiment config into its durable store; the grid's records in grid order."""
