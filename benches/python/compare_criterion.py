"""Before/after criterion comparison of two checkouts in one run, alternating their binaries.

Build the bench binaries in both checkouts first (``cargo bench -p marine-benches --bench models
--bench models_auv --bench models_usv --bench craft --no-run``), then run::

    python benches/python/compare_criterion.py --old ../before --new . --rounds 3

Each round runs every selected bench binary of the old checkout, then of the new one (pinned to
one CPU with ``taskset`` when it exists), so a drift of the machine affects both alike. The
table gives, per benchmark, the median over the rounds of criterion's point estimate (ns), the
relative change and the spread (min–max) of the new side.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
from pathlib import Path

UNITS = {"ps": 1e-3, "ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6, "s": 1e9}
TIME = re.compile(r"time:\s*\[\S+ \S+ (\S+) (\S+) \S+ \S+\]")


def binary(root: Path, bench: str) -> Path:
    """The newest criterion binary of ``bench`` under ``root``'s release target."""
    found = [
        p
        for p in (root / "target" / "release" / "deps").glob(f"{bench}-*")
        if re.fullmatch(rf"{re.escape(bench)}-[0-9a-f]{{16}}", p.name) and os.access(p, os.X_OK)
    ]
    if not found:
        raise SystemExit(f"no built bench binary {bench!r} under {root} (build it first)")
    return max(found, key=lambda p: p.stat().st_mtime)


def run(path: Path, pattern: str, cpu: str | None) -> dict[str, float]:
    """Criterion's point estimates (ns) of the benchmarks matching ``pattern``."""
    cmd = [str(path), "--bench", "--noplot", "--warm-up-time", "0.5"]
    cmd += ["--measurement-time", "1.5", pattern]
    if cpu is not None and shutil.which("taskset"):
        cmd = ["taskset", "-c", cpu, *cmd]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    result: dict[str, float] = {}
    name = None
    for line in out.splitlines():
        if line and not line.startswith(" "):
            name = line.split("time:")[0].strip()
        t = TIME.search(line)
        if t and name:
            result[name] = float(t.group(1)) * UNITS[t.group(2)]
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--old", type=Path, required=True, help="the checkout before")
    parser.add_argument("--new", type=Path, default=Path("."), help="the checkout after")
    parser.add_argument("--filter", default="derivative|rk4|RK4", help="criterion filter")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--benches", default="models,models_auv,models_usv,craft")
    parser.add_argument("--cpu", default="1", help="CPU to pin to ('' for none)")
    args = parser.parse_args()
    if args.rounds < 1:
        parser.error("--rounds must be >= 1")
    cpu = args.cpu or None
    data: dict[str, dict[str, list[float]]] = {}
    for bench in args.benches.split(","):
        old, new = binary(args.old, bench), binary(args.new, bench)
        for _ in range(args.rounds):
            for side, path in (("old", old), ("new", new)):
                for k, v in run(path, args.filter, cpu).items():
                    data.setdefault(k, {"old": [], "new": []})[side].append(v)
    print(f"{'benchmark':58s} {'old ns':>9s} {'new ns':>9s} {'change':>8s}  spread (new)")
    for k, d in sorted(data.items()):
        if d["old"] and d["new"]:
            mo, mn = statistics.median(d["old"]), statistics.median(d["new"])
            spread = f"[{min(d['new']):.1f}–{max(d['new']):.1f}]"
            print(f"{k:58s} {mo:9.1f} {mn:9.1f} {100 * (mn / mo - 1):+7.1f}%  {spread}")
        else:
            print(f"{k:58s} only in the {'old' if d['old'] else 'new'} checkout")


if __name__ == "__main__":
    main()
