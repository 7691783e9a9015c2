#!/usr/bin/env python3
"""Turns flatten_bench's JSON (and hyperfine's, for the export) into the Markdown table of docs/benchmarks.md."""
import json
import sys

NAMES = {
    "BM_Ours": "splinelab `flattenBezier` (density + proof)",
    "BM_WangUniform": "uniform, segment count from Wang's formula",
    "BM_Cairo": "Cairo 1.16 `cairo_copy_path_flat`",
    "BM_AggCurve4Div": "AGG 2.6 `curve4_div`, approximation_scale 8/9",
    "BM_AggCurve4DivScale1": "AGG 2.6 `curve4_div`, approximation_scale 1",
}


def main():
    data = json.load(open(sys.argv[1]))
    rows = {}
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"]).split("/")[0]
        if b.get("aggregate_name", "median") != "median":
            continue
        rows[name] = b
    wang = rows["BM_WangUniform"]["per_curve"]
    print("| method | segments / optimum | tolerance kept | worst deviation | time per curve |")
    print("|---|---|---|---|---|")
    for key, label in NAMES.items():
        if key not in rows:
            continue
        r = rows[key]
        misses = int(r["misses"])
        kept = "always" if misses == 0 else f"missed on {misses} of 10,000 curves"
        ns = r["per_curve"] * 1e9
        print(f"| {label} | {r['seg_per_opt']:.3f} | {kept} | {r['worst_dev']:.4f} | "
              f"{r['per_curve'] / wang:.1f}x ({ns:.0f} ns) |")
    print(f"\nOptimum (integral of sqrt(|curvature| / (8 T)) ds): {rows['BM_Ours']['optimum']:.0f} segments; "
          f"ours {rows['BM_Ours']['segments']:.0f}, Wang {rows['BM_WangUniform']['segments']:.0f}.")
    if len(sys.argv) > 2:
        h = json.load(open(sys.argv[2]))
        results = h["results"]
        cairo = next((r for r in results if "cairo_export_csv" in r["command"]), None)
        start = next((r for r in results if r["command"].endswith("--version")), None)
        print("\n| whole process, hyperfine | median | mean +- sd | user + system CPU | median / Cairo's |")
        print("|---|---|---|---|---|")
        for r in results:
            ratio = f"{r['median'] / cairo['median']:.2f}" if cairo else ""
            print(f"| `{r['command']}` | {r['median'] * 1e3:.0f} ms | {r['mean'] * 1e3:.0f} +- {r['stddev'] * 1e3:.0f} ms | "
                  f"{(r['user'] + r['system']) * 1e3:.0f} ms | {ratio} |")
        if cairo and start:
            ours = next(r for r in results if "splinelab export" in r["command"])
            work = ours["median"] - start["median"]
            print(f"\nWithout splinelab's process start (the `--version` median): {work * 1e3:.0f} ms, "
                  f"{work / cairo['median']:.2f} of the Cairo program's whole process.")

if __name__ == "__main__":
    main()
