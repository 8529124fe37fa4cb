"""Google Benchmark JSON (what `bash scripts/benchmarks.sh` writes) as Markdown tables: one table
per program and benchmark family (the name before its first '/'), a row per benchmark with its
wall and CPU time and the counters it reports, so timings in the docs are generated, not typed.

    python3 scripts/benchmark_tables.py OUT.md TITLE FILE.json [FILE.json ...]
"""
import json
import pathlib
import sys


def seconds(value, unit):
    return value * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[unit]


def time_text(s):
    return f"{s:.3g} s" if s >= 1 else f"{s * 1e3:.3g} ms"


def number_text(x):
    return str(int(x)) if float(x).is_integer() else f"{x:.4g}"


STANDARD = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
            "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
            "aggregate_unit", "label", "error_occurred", "error_message"}


def tables(path):
    document = json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    context = document.get("context", {})
    families = {}
    for b in document.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            continue
        families.setdefault(b["name"].split("/")[0], []).append(b)
    out = [f"## {pathlib.Path(path).stem}", "",
           f"{context.get('date', '?')} on {context.get('host_name', '?')}, {context.get('num_cpus', '?')} CPUs.", ""]
    for family, rows in families.items():
        counters = []
        for b in rows:
            for k in b:
                if k not in STANDARD and k not in counters and isinstance(b[k], (int, float)):
                    counters.append(k)
        out += [f"### {family}", "", "| benchmark | wall | CPU | " + " | ".join(counters) + " |",
                "|---|---|---|" + "---|" * len(counters)]
        for b in rows:
            if b.get("error_occurred"):
                out.append(f"| {b['name']} | error: {b.get('error_message', '')} | | " + " | " * len(counters))
                continue
            cells = [b["name"], time_text(seconds(b["real_time"], b["time_unit"])), time_text(seconds(b["cpu_time"], b["time_unit"]))]
            cells += [number_text(b[k]) if k in b else "" for k in counters]
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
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
