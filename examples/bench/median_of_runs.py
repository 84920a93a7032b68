"""Medians over several runs of compare.py: reads the files its --json wrote
and prints, for each run and their median, the numbers behind issue 5's
targets (each ratio taken within its own run, CPU times).

    .venv/bin/python examples/bench/median_of_runs.py run1.json run2.json run3.json [--markdown]
"""

import json
import pathlib
import re
import statistics
import sys

def slug(configuration):
    return re.sub(r"[^a-z0-9]+", "_", configuration.lower()).strip("_")


def figures(n):
    out = {}
    for m in n.get("configurations", ("landing", "interpolating")):
        s = slug(m)
        label = f"{m} (rtol {n['fmu_matched_rtol'][m]:g})" if "fmu_matched_rtol" in n else m
        c = n[f"native_c_loop_states_{s}"]["cpu"]
        c20 = n[f"native_c_loop_{s}"]["cpu"]
        fmpy2 = n[f"fmpy_fmi2_{s}"]
        out[f"{label}: native C loop, doStep + 6 state outputs (ms CPU)"] = c * 1e3
        out[f"{label}: native C loop, doStep + 20 outputs (ms CPU)"] = c20 * 1e3
        out[f"{label}: native C loop, doStep only (ms CPU)"] = n[f"native_c_loop_dostep_only_{s}"]["cpu"] * 1e3
        default = n.get(f"native_c_loop_states_{s}_default_rtol")
        if default is not None:
            out[f"{label}: native C loop, 6 state outputs, at rtol 1e-8 (ms CPU)"] = default["cpu"] * 1e3
        for fmi in ("fmi2", "fmi3"):
            rs = n.get("cargo_bench", {}).get(f"{fmi} {m} doStep + 6 outputs")
            if rs is not None:
                out[f"{label}: native fmi-rs FMI {fmi[-1]}.0, doStep + 6 outputs, rtol 1e-8 (ms wall)"] = rs * 1e3
        out[f"{label}: native x real time (C loop, 6 state outputs, CPU)"] = 60.0 / c
        out[f"{label}: NumPy / native, 6 state outputs (CPU)"] = n["numpy"]["cpu"] / c
        out[f"{label}: NumPy / native, 20 outputs (CPU)"] = n["numpy"]["cpu"] / c20
        out[f"{label}: FMU 2.0 through fmpy (ms CPU)"] = fmpy2["cpu"] * 1e3
        out[f"{label}: FMU 3.0 through fmpy (ms CPU)"] = n[f"fmpy_fmi3_{s}"]["cpu"] * 1e3
        out[f"{label}: pythonfmu / FMU 2.0, same fmpy loop (CPU)"] = n["pythonfmu"]["cpu"] / fmpy2["cpu"]
        out[f"{label}: inside the FMU / fmpy loop, C loop CPU / fmpy CPU (%)"] = 100 * c / fmpy2["cpu"]
        out[f"{label}: inside the FMU / fmpy loop, timed per call (%)"] = \
            100 * n["inside_fmu"][m]["net"] / fmpy2["wall"]
        per = n["per_simulated_second"][m]
        for h in ("0.0001", "0.001", "0.01"):
            out[f"{label}: cost per simulated s at {float(h) * 1e3:g} ms (ms/s CPU)"] = per[h]["cpu"] * 1e3
        costs = [per[h]["cpu"] for h in ("0.0001", "0.001", "0.01")]
        out[f"{label}: cost max/min, 0.1-10 ms"] = max(costs) / min(costs)
        out[f"{label}: cost 1 ms / 10 ms"] = per["0.001"]["cpu"] / per["0.01"]["cpu"]
    out["NumPy/SciPy (s CPU)"] = n["numpy"]["cpu"]
    out["pythonfmu FMU through fmpy (s CPU)"] = n["pythonfmu"]["cpu"]
    out["load average (1 min) before"] = n["load_before"][0]
    out["load average (1 min) after"] = n["load_after"][0]
    if "busy_fraction" in n:
        out["CPUs busy (%)"] = 100 * n["busy_fraction"]
        out["CPU stolen by the hypervisor (%)"] = 100 * n["steal_fraction"]
    return out


def main():
    files = [a for a in sys.argv[1:] if not a.startswith("--")]
    markdown = "--markdown" in sys.argv
    runs = [figures(json.load(open(f))) for f in files]
    keys = list(runs[0])
    headers = ["figure"] + [pathlib.Path(f).stem for f in files] + ["median"]
    rows = []
    for key in keys:
        values = [r.get(key) for r in runs]
        present = [v for v in values if v is not None]
        rows.append([key] + [f"{v:.3g}" if v is not None else "" for v in values]
                    + [f"{statistics.median(present):.3g}"])
    if markdown:
        print("| " + " | ".join(headers) + " |")
        print("|" + "|".join("---" for _ in headers) + "|")
        for row in rows:
            print("| " + " | ".join(row) + " |")
    else:
        widths = [max(len(x) for x in [h] + [r[k] for r in rows]) for k, h in enumerate(headers)]
        for row in [headers] + rows:
            print("  ".join(c.ljust(w) for c, w in zip(row, widths)))


if __name__ == "__main__":
    main()
