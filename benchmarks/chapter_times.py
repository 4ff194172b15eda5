#!/usr/bin/env python3
"""Time the execution of the chapter notebooks, whole and cell by cell.

Each notebook is executed in a fresh kernel from its own folder (as nbval does); nothing is written
back. The report gives, per chapter, the wall time from kernel start to the last cell, the time
spent in cells, and the slowest cells; then the totals for chapters 00-04 and 00-08.

    python benchmarks/chapter_times.py                 # every solutions/NN_*/NN_*.ipynb
    python benchmarks/chapter_times.py --slowest 10 solutions/05_rational_bezier/05_rational_bezier.ipynb
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
import time

import nbformat

ROOT = pathlib.Path(__file__).resolve().parents[1]


def time_notebook(path: pathlib.Path):
    """Return (wall seconds including kernel start, [(seconds, cell index, first line)])."""
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}})
    cells = []
    start = time.perf_counter()
    with client.setup_kernel():
        for index, cell in enumerate(nb.cells):
            if cell.cell_type != "code":
                continue
            t0 = time.perf_counter()
            client.execute_cell(cell, index)
            lines = [ln for ln in cell.source.splitlines() if ln.strip() and not ln.startswith("#")]
            cells.append((time.perf_counter() - t0, index, (lines[0] if lines else cell.source.splitlines()[0])[:70]))
    return time.perf_counter() - start, cells


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*", type=pathlib.Path)
    ap.add_argument("--slowest", type=int, default=3, help="slowest cells listed per notebook")
    args = ap.parse_args(argv)
    files = args.files or sorted((ROOT / "solutions").glob("[0-9][0-9]_*/[0-9][0-9]_*.ipynb"))
    totals = {}
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    for path in files:
        wall, cells = time_notebook(path)
        in_cells = sum(c[0] for c in cells)
        totals[path.parent.name] = wall
        print(f"{path.parent.name:34s} wall {wall:6.1f} s   in cells {in_cells:6.1f} s   ({len(cells)} code cells)")
        for seconds, index, first in sorted(cells, reverse=True)[: args.slowest]:
            print(f"    {seconds:6.2f} s  cell {index:3d}  {first}")
    first_five = sum(v for k, v in totals.items() if k[:2] in {"00", "01", "02", "03", "04"})
    nine = sum(v for k, v in totals.items() if k[:2].isdigit() and int(k[:2]) <= 8)
    print(f"chapters 00-04: {first_five:.1f} s   chapters 00-08: {nine:.1f} s   (wall, kernel start included)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
