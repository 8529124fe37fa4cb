"""Google Benchmark JSON (what `bash scripts/benchmarks.sh` writes) as Markdown tables: one table
per program and benchmark family (the name before its first '/'), a row per benchmark with its
wall and CPU time and the counters it reports, so timings in the docs are generated, not typed.

    python3 scripts/benchmark_tables.py OUT.md TITLE FILE.json [FILE.json ...]
"""
import json
import pathlib
import sys

from benchmark_data import STANDARD, cell, cpu, key, number_text, runs, time_text, wall


def family_table(family, rows):
    """One family's runs as a table: wall, CPU and every numeric counter any of them reports."""
    counters = []
    for b in rows:
        for k in b:
            if k not in STANDARD and k not in counters and isinstance(b[k], (int, float)):
                counters.append(k)
    out = ["| benchmark | wall | CPU | " + " | ".join(counters) + " |", "|---|---|---|" + "---|" * len(counters)]
    for b in rows:
        if b.get("error_occurred"):
            out.append(f"| {cell(key(b['name']))} | error: {cell(b.get('error_message', ''))} | | " + " | " * len(counters))
            continue
        cells = [cell(key(b["name"])), time_text(wall(b)), time_text(cpu(b))]
        cells += [number_text(b[k]) if k in b else "" for k in counters]
        out.append("| " + " | ".join(cells) + " |")
    return out


def families(document):
    grouped = {}
    for b in runs(document):
        grouped.setdefault(b["name"].split("/")[0], []).append(b)
    return grouped


def tables(path):
    document = json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    context = document.get("context", {})
    out = [f"## {pathlib.Path(path).name.removesuffix('.json')}", "",
           f"{cell(context.get('date', '?'))} on {cell(context.get('host_name', '?'))}, {context.get('num_cpus', '?')} CPUs"
           + (f", revision {context['revision']}." if "revision" in context else "."), ""]
    for family, rows in families(document).items():
        out += [f"### {family}", ""] + family_table(family, rows) + [""]
    return out


def main():
    target, title, files = sys.argv[1], sys.argv[2], sys.argv[3:]
    lines = [f"# {title}", "", "Written by `python3 scripts/benchmark_tables.py` from Google Benchmark's JSON "
             "(`bash scripts/benchmarks.sh` writes it); every time below is from one run on the machine named.", ""]
    for f in files:
        lines += tables(f)
    pathlib.Path(target).write_text("\n".join(lines).rstrip() + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
