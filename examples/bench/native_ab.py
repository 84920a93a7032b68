"""Two or more builds of the FMI 2.0 FMU side by side in the C loop of
compare.py (examples/bench/native_loop.c): the 60 s sweep of issue 5 at 1 ms
(and 0.1 / 10 ms with --steps), interpolating, landing and interpolating
with DOP853 (rtol 1e-8 throughout: builds without DOP853 fail its cases), doStep only and
with all 20 outputs read; the builds run alternately, one run each in turn, so
that the host's load falls on all of them alike. Prints the median CPU time
of each case per build and its ratio to the first build.

    .venv/bin/python examples/bench/native_ab.py before.fmu dist/fmi2/CoupledIsolator.fmu --runs 5

This is for judging a change (the ratio within one run); compare.py is the
measurement of issue 5.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import compare  # noqa: E402
from fmpy import read_model_description  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("fmus", nargs="+", type=pathlib.Path, help="FMI 2.0 .fmu files; the first is the baseline")
    parser.add_argument("--runs", type=int, default=5, help="runs of each case per build (default 5)")
    parser.add_argument("--steps", action="store_true", help="also 0.1 ms and 10 ms, doStep only")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        exe = compare.build_native_loop(tmp)
        builds = []
        for k, fmu in enumerate(args.fmus):
            unzip = tmp / f"build{k}"
            with zipfile.ZipFile(fmu) as archive:
                archive.extractall(unzip)
            builds.append((fmu, unzip, read_model_description(str(unzip))))
        cases = [
            (f"{mode}, 1 ms, {'all 20 outputs' if outputs else 'doStep only'}", mode, 1e-3, outputs)
            for mode in ("interpolating", "landing", "interpolating, DOP853")
            for outputs in (False, True)
        ]
        if args.steps:
            cases += [(f"interpolating, {step * 1e3:g} ms, doStep only", "interpolating", step, False)
                      for step in (1e-4, 1e-2)]
        cpu = {(case[0], k): [] for case in cases for k in range(len(builds))}
        for _ in range(args.runs):
            for name, mode, step, outputs in cases:
                for k, (_, unzip, md) in enumerate(builds):
                    times, _ = compare.native_loop(exe, unzip, md, 1, compare.MODES[mode], step=step,
                                                   outputs=outputs)
                    cpu[(name, k)].append(times[0][1])
        width = max(len(case[0]) for case in cases)
        print(f"median CPU ms of {args.runs} alternating runs (ratio to the first build)")
        for k, (fmu, _, _) in enumerate(builds):
            print(f"  build {k}: {fmu}")
        for name, *_ in cases:
            base = compare.median(cpu[(name, 0)])
            cells = [f"{compare.median(cpu[(name, k)]) * 1e3:8.1f} ({compare.median(cpu[(name, k)]) / base:.3f})"
                     for k in range(len(builds))]
            print(f"{name:<{width}}  " + "  ".join(cells))


if __name__ == "__main__":
    main()
