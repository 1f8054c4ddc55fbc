#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Markdown table of ridgevalley-benchmark's JSON lines (stdin or a file), for
Documentation/performance.md:  ridgevalley-benchmark --sizes 1e5,5e5,2e6 --threads 1,2 | benchmark-table.py"""
import json
import sys


def main():
    source = open(sys.argv[1]) if len(sys.argv) > 1 else sys.stdin
    print("| vertices | threads | fit | curvature | tracing | total | vertices/s | CG iterations | peak RSS |")
    print("|---|---|---|---|---|---|---|---|---|")
    for line in source:
        line = line.strip()
        if not line.startswith("{"):
            continue
        r = json.loads(line)
        tracing = r["extract_seconds"] + r["strength_seconds"]
        print(f"| {int(r['vertices']):,} | {r['threads']} | {r['fit_seconds']:.2f} s | "
              f"{r['curvature_seconds']:.2f} s | {tracing:.2f} s | {r['total_seconds']:.2f} s | "
              f"{int(r['vertices_per_second']):,} | {int(r['cg_iterations'])} | "
              f"{r['peak_rss_mb'] / 1024:.2f} GB |" if r['peak_rss_mb'] >= 1024 else
              f"| {int(r['vertices']):,} | {r['threads']} | {r['fit_seconds']:.2f} s | "
              f"{r['curvature_seconds']:.2f} s | {tracing:.2f} s | {r['total_seconds']:.2f} s | "
              f"{int(r['vertices_per_second']):,} | {int(r['cg_iterations'])} | "
              f"{r['peak_rss_mb']:.0f} MB |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
