"""Reading Google Benchmark JSON and writing its figures as text: shared by benchmark_tables.py
(every family of a run as a table) and doc_tables.py (the tables inside the docs' pages)."""
import json
import pathlib
import re

STANDARD = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
            "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
            "aggregate_unit", "label", "error_occurred", "error_message"}


def seconds(value, unit):
    return value * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[unit]


def time_text(s):
    return f"{s:.3g} s" if s >= 1 else f"{s * 1e3:.3g} ms"


def number_text(x):
    return str(int(x)) if float(x).is_integer() else f"{x:.4g}"


def count_text(x):
    """A count as a reader takes it in: 23,220 below a million, 1.2M above."""
    x = int(round(x))
    return f"{x:,}" if abs(x) < 10**6 else f"{x / 1e6:.3g}M"


def cell(text):
    """Text from a run (a name, an error, a host) as one Markdown table cell: no '|' or line break
    ends it and no '<' opens HTML (or a comment, which would hide the page and its table marks)."""
    return str(text).replace("\\", "\\\\").replace("|", "\\|").replace("\r", " ").replace("\n", " ").replace("<", "&lt;")


def key(name):
    """A benchmark's name without the run settings Google Benchmark appends."""
    return "/".join(part for part in name.split("/") if not re.fullmatch(r"iterations:\d+|real_time|manual_time", part))


def runs(document):
    return [b for b in document.get("benchmarks", []) if b.get("run_type") != "aggregate"]


def wall(b):
    return seconds(b["real_time"], b["time_unit"])


def cpu(b):
    return seconds(b["cpu_time"], b["time_unit"])


def load_dir(directory):
    """PROGRAM.json and PROGRAM.CASE.json of a folder as {program: {"context": ..., "runs": {key: run}}}.
    A case file (one benchmark in a process of its own, for its peak memory) overrides the same
    benchmark of the program's whole run."""
    data = {}
    for path in sorted(pathlib.Path(directory).glob("*.json"), key=lambda p: (p.name.count("."), p.name)):
        program = path.name.split(".")[0]
        document = json.loads(path.read_text(encoding="utf-8"))
        entry = data.setdefault(program, {"context": document.get("context", {}), "runs": {}})
        for b in runs(document):
            b["__program"], b["__context"] = program, document.get("context", {})
            entry["runs"][key(b["name"])] = b
    return data
