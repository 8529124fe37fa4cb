#!/usr/bin/env python3
"""Which of Giri 2019's Table 2 sequences the GA finds on the double-acting cylinder.

Runs `apart plan ... --solver ga --trace` for each seed, reads the distinct feasible sequences it
prints (Table 2's form: "p2", "p3,p4", "Sa{p1,p2} & Sa{p3,p4}"), replays each to the splits it
makes (which parts separate from which), and compares them with the paper's six sequences.
usage: giri_table2.py APART DATASET SEEDS  -> a Markdown table on stdout; exit 1 if none is found.
"""
import subprocess
import sys

TABLE2 = [  # (moving, from): Table 2 of the paper, as in tests/planning/giri_examples_test.cpp
    [("p2", "p1 p2 p3 p4 p5 p6 p7"), ("p1", "p1 p3 p4 p5 p6 p7"), ("p4", "p3 p4 p5 p6 p7"), ("p3", "p3 p5 p6 p7"),
     ("p7", "p5 p6 p7"), ("p6", "p5 p6")],
    [("p7", "p1 p2 p3 p4 p5 p6 p7"), ("p6", "p1 p2 p3 p4 p5 p6"), ("p5", "p1 p2 p3 p4 p5"), ("p3 p4", "p1 p2 p3 p4"),
     ("p4", "p3 p4"), ("p2", "p1 p2")],
    [("p7", "p1 p2 p3 p4 p5 p6 p7"), ("p6", "p1 p2 p3 p4 p5 p6"), ("p5", "p1 p2 p3 p4 p5"), ("p1 p2", "p1 p2 p3 p4"),
     ("p2", "p1 p2"), ("p4", "p3 p4")],
    [("p1 p2", "p1 p2 p3 p4 p5 p6 p7"), ("p4", "p3 p4 p5 p6 p7"), ("p3", "p3 p5 p6 p7"), ("p7", "p5 p6 p7"),
     ("p6", "p5 p6"), ("p2", "p1 p2")],
    [("p2", "p1 p2 p3 p4 p5 p6 p7"), ("p3 p4", "p1 p3 p4 p5 p6 p7"), ("p4", "p3 p4"), ("p1", "p1 p5 p6 p7"),
     ("p7", "p5 p6 p7"), ("p6", "p5 p6")],
    [("p2", "p1 p2 p3 p4 p5 p6 p7"), ("p3 p4", "p1 p3 p4 p5 p6 p7"), ("p1", "p1 p5 p6 p7"), ("p7", "p5 p6 p7"),
     ("p6", "p5 p6"), ("p4", "p3 p4")],
]
PARTS = frozenset("p1 p2 p3 p4 p5 p6 p7".split())


def split(moving, whole):
    return frozenset({frozenset(moving), frozenset(whole - frozenset(moving))})


def paper(sequence):
    return tuple(split(m.split(), frozenset(f.split())) for m, f in sequence)


def replay(text):
    """The splits a printed sequence makes, replaying its components."""
    pieces, out = [PARTS], []
    for op in text.split(" -> "):
        if op.startswith("Sa{"):
            left, right = op.split(" & ")
            a = frozenset(left[3:-1].split(","))
            b = frozenset(right[3:-1].split(",")) if right.startswith("Sa{") else frozenset([right])
            whole = a | b
        elif "," in op:
            whole = frozenset(op.split(","))
            a = frozenset([sorted(whole)[0]])
        else:
            a = frozenset([op])
            whole = next(p for p in pieces if op in p)
        pieces = [p for p in pieces if p != whole] + [a, whole - a]
        out.append(split(a, whole))
    return tuple(out)


def main():
    apart, dataset, seeds = sys.argv[1], sys.argv[2], int(sys.argv[3])
    wanted = [paper(s) for s in TABLE2]
    found_by = [0] * len(wanted)
    distinct = set()
    for seed in range(1, seeds + 1):
        run = subprocess.run([apart, "plan", dataset, "--axes", "--two-step", "--subassemblies", "--solver", "ga", "--param", "repair=0", "--trace",
                              "--seed", str(seed)], capture_output=True, text=True)
        found = set()
        for line in run.stdout.splitlines():
            if line.startswith("ga: feasible "):
                found.add(replay(line.split("): ", 1)[1]))
        distinct |= found
        for k, w in enumerate(wanted):
            found_by[k] += w in found
    print(f"| Table 2 sequence | seeds (of {seeds}) whose run found it |")
    print("|---|---|")
    for k, n in enumerate(found_by):
        print(f"| {k + 1} | {n} |")
    print(f"\n{sum(1 for n in found_by if n)} of 6 found by some run; {len(distinct)} distinct feasible sequences in all.")
    return 0 if any(found_by) else 1


if __name__ == "__main__":
    sys.exit(main())
