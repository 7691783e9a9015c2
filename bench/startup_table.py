#!/usr/bin/env python3
"""Turns hyperfine's JSON files of the startup benchmark (in order) into the Markdown table of docs/benchmarks-startup.md."""
import json
import sys

# hyperfine's commands in scripts/bench.sh's order, and what the table calls them.
LABELS = ["`/bin/true`", "C++ hello-world (`bench/hello.cpp`)", "`splinelab --version`",
          "`splinelab export` of a two-point document", "`splinelab render` of a two-point document"]


def main():
    results = [r for path in sys.argv[1:] for r in json.load(open(path))["results"]]
    hello = results[1]["median"]
    print("| command | median | min | user + system | / hello-world (median) |")
    print("|---|---|---|---|---|")
    for label, r in zip(LABELS, results):
        cpu = r["user"] + r["system"]
        print(f"| {label} | {r['median'] * 1e3:.1f} ms | {r['min'] * 1e3:.1f} ms | {cpu * 1e3:.1f} ms "
              f"| {r['median'] / hello:.2f}x |")


if __name__ == "__main__":
    main()
