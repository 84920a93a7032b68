"""Shared helpers of the paper studies in examples/: where the FMUs are, a
low-level fmpy instance for imposed poses (statics), the built-in sweep and
its exact base motion, FFT-ratio and sine-dwell transmissibility, resonance
and start-of-isolation detection, and the paper's accuracy metrics (Eqs.
14-18).

Everything goes through fmpy and the FMU's public variables; nothing here
reads the Rust sources.
"""

import argparse
import ctypes
import hashlib
import json
import math
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
OUT = EXAMPLES / "out"
FIGURES = EXAMPLES / "figures"

# MODEL.md §7: the vertical elastic force Fy = -dV/dqy at Ycomp 0.1 .. 0.9 (base at rest, qx = qt = 0).
MODEL_FY_TABLE = {
    0.1: 5.912734, 0.2: 8.585801, 0.3: 9.868364, 0.4: 10.404012, 0.5: 10.570000,
    0.6: 10.727990, 0.7: 11.310456, 0.8: 12.781593, 0.9: 15.438299,
}
MODEL_EQUILIBRIUM_QY = -11.36096e-3
MODEL_MIXED_POSE = ((0.5e-3, -10e-3, 0.03), (1.221532, -10.58599, 2.301998e-3))  # q, dV/dq
MODEL_NATURAL_FREQUENCIES = (1.45487, 3.52329, 7.65904)  # Hz: vertical, coupled pitch, coupled horizontal
# The paper's k1 = 4.5, k2 = 1.5, k3 = 1.1 are scaled by one factor (MODEL.md §7).
PAPER_K = (4.5, 1.5, 1.1)
AXES = ("x", "y", "theta")
AXIS_LABEL = {"x": "X", "y": "Y", "theta": "θ"}


# --------------------------------------------------------------------------------------------
# Command line, progress, output


def parse_args(doc, argv=None):
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a reduced run that takes seconds")
    parser.add_argument("--fmi", choices=["2", "3"], default="3", help="FMI version of the FMU (default 3)")
    parser.add_argument("--out", type=pathlib.Path, default=None,
                        help="output folder (default examples/out/<study>[-quick])")
    return parser.parse_args(argv)


class Progress:
    """Prints timestamped progress lines (flushed: the studies take minutes)."""

    def __init__(self, study):
        self.study = study
        self.started = time.perf_counter()

    def __call__(self, message):
        print(f"[{self.study} {time.perf_counter() - self.started:6.1f} s] {message}", flush=True)

    def elapsed(self):
        return time.perf_counter() - self.started


def out_dir(args, study):
    """A fresh output folder: files of an earlier run are removed first, so nothing stale survives."""
    folder = args.out if args.out is not None else OUT / (study + ("-quick" if args.quick else ""))
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.iterdir():
        if old.is_file() and old.suffix in (".png", ".csv", ".json", ".txt"):
            old.unlink()
    return folder


def rel(path):
    """A path relative to the repository when it is inside it (for messages)."""
    try:
        return pathlib.Path(path).resolve().relative_to(ROOT)
    except ValueError:
        return pathlib.Path(path)


def fmu_path(fmi):
    path = ROOT / "dist" / f"fmi{fmi}" / "CoupledIsolator.fmu"
    if not path.exists():
        sys.exit(f"{path} is missing: run scripts/build-fmus.sh first")
    return path


def fmu_fingerprint(path):
    """sha256 and modification time of the FMU, written next to every result so a result can be
    traced to the build it came from."""
    data = pathlib.Path(path).read_bytes()
    stamp = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(pathlib.Path(path).stat().st_mtime))
    return {"fmu": str(rel(path)), "sha256": hashlib.sha256(data).hexdigest()[:16],
            "built": stamp}


def write_json(path, data):
    def default(o):
        if isinstance(o, (np.floating, np.integer)):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        raise TypeError(type(o))

    def clean(o):
        if isinstance(o, float) and not math.isfinite(o):
            return None
        if isinstance(o, dict):
            return {k: clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        return o

    path.write_text(json.dumps(clean(data), indent=2, default=default) + "\n")


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(_csv_cell(v) for v in row) + "\n")


def _csv_cell(v):
    if isinstance(v, str):
        return v
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.10g}"


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 8, "axes.titlesize": 9, "legend.fontsize": 7, "lines.linewidth": 1.0})
    return plt


def save_figure(fig, folder, name, figure_copy=False, dpi=90):
    """Saves a PNG into the study's output folder; with figure_copy (full runs only) also into
    examples/figures/, the small committed set the README shows."""
    path = folder / name
    fig.savefig(path, dpi=dpi)
    if figure_copy:
        FIGURES.mkdir(exist_ok=True)
        try:  # a 256-colour palette keeps the committed PNGs small (Pillow comes with matplotlib)
            from PIL import Image

            with Image.open(path) as image:
                image.convert("RGB").quantize(colors=256, dither=Image.Dither.NONE).save(FIGURES / name, optimize=True)
        except ImportError:
            fig.savefig(FIGURES / name, dpi=dpi)
    return path


# --------------------------------------------------------------------------------------------
# Low-level instance (one per study, reused for thousands of poses)


def model_variables(path):
    from fmpy import read_model_description

    md = read_model_description(str(path))
    return md, {v.name: v for v in md.modelVariables}


class Instance:
    """One fmpy instance of either FMI version, instantiated once. `pose_loads` sets parameters in
    initialization mode and reads the outputs there; the FMU keeps its outputs consistent in
    initialization mode (INTERFACE.md), which is what system masters use to solve initial
    conditions, and it avoids a reset per pose."""

    def __init__(self, fmi, path=None):
        from fmpy import extract

        self.fmi = str(fmi)
        self.path = pathlib.Path(path) if path else fmu_path(fmi)
        md, self.variables = model_variables(self.path)
        self.md = md
        self.messages = []
        self.unzip = extract(str(self.path))
        if self.fmi == "2":
            from fmpy.fmi1 import calloc, free
            from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                                   fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
            from fmpy.logging import addLoggerProxy

            self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unzip,
                                 modelIdentifier=md.coSimulation.modelIdentifier, instanceName="study")

            def logger(env, instance, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))

            callbacks = fmi2CallbackFunctions()
            callbacks.logger = fmi2CallbackLoggerTYPE(logger)
            callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            addLoggerProxy(ctypes.byref(callbacks))
            self._callbacks = callbacks
            self.fmu.instantiate(callbacks=callbacks, loggingOn=False)
        else:
            from fmpy.fmi3 import FMU3Slave

            self.fmu = FMU3Slave(guid=md.guid, unzipDirectory=self.unzip,
                                 modelIdentifier=md.coSimulation.modelIdentifier, instanceName="study")

            def log_message(env, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))

            self._log = log_message
            self.fmu.instantiate(loggingOn=False, logMessage=log_message)
        self.in_init = False

    def vr(self, names):
        return [self.variables[n].valueReference for n in names]

    def start(self, name):
        return float(self.variables[name].start)

    def set(self, values):
        reals = {k: v for k, v in values.items() if self.variables[k].type in ("Real", "Float64")}
        for name, value in values.items():
            kind = self.variables[name].type
            if name in reals:
                continue
            if kind == "Boolean":
                self.fmu.setBoolean(self.vr([name]), [bool(value)])
            elif self.fmi == "2":
                self.fmu.setInteger(self.vr([name]), [int(value)])
            elif kind == "Enumeration":
                self.fmu.setInt64(self.vr([name]), [int(value)])
            else:
                self.fmu.setInt32(self.vr([name]), [int(value)])
        if reals:
            refs, vals = self.vr(list(reals)), [float(v) for v in reals.values()]
            (self.fmu.setReal if self.fmi == "2" else self.fmu.setFloat64)(refs, vals)

    def get(self, names):
        refs = self.vr(names)
        return np.array((self.fmu.getReal if self.fmi == "2" else self.fmu.getFloat64)(refs))

    def enter_init(self, values=None):
        """Reset, set the start values, enter initialization mode."""
        self.fmu.reset()
        if self.fmi == "2":
            self.fmu.setupExperiment(startTime=0.0)
            self.set(values or {})
            self.fmu.enterInitializationMode()
        else:
            self.set(values or {})
            self.fmu.enterInitializationMode(startTime=0.0)
        self.in_init = True

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def geometry_height(inst):
    """H, the undeformed height of the platform hinges above the base hinges (MODEL.md §3), from
    the FMU's own geometry parameters (the torque about the base reference point needs it)."""
    l1, l2, a0, b0 = (inst.start(n) for n in ("l1", "l2", "alpha0", "beta0"))
    return l1 * math.sin(a0) - l2 * math.sin(a0 + b0)


class PoseProbe:
    """Elastic generalised forces at imposed relative poses, through the FMU's load outputs.

    For each pose q = (qx, qy, qt) the instance gets `startAtEquilibrium = false`, `q0.x/.y/.theta`
    (velocities 0) in initialization mode, with the base at rest at zero pose. Then no damper moves
    and the load on the base is minus the elastic wrench on the platform: with F = (Fx, Fy) the
    elastic force on the platform and Q3 its torque,
        base.fx = -Fx,  base.fy = -Fy,
        base.torque = -(Q3 + (qx, H + qy) x F) = -(Q3 + qx Fy - (H + qy) Fx),
    and F = -dV/dq. `grad(q)` returns dV/dq = (-Fx, -Fy, -Q3), which is what the paper's Eq. (13)
    f is (its Y is compression, so its F_Y is -dV/dqy)."""

    def __init__(self, inst, parameters=None):
        self.inst = inst
        self.failures = 0
        inst.enter_init({"startAtEquilibrium": False, "q0.vx": 0.0, "q0.vy": 0.0, "q0.omega": 0.0,
                         **(parameters or {})})
        self.H = geometry_height(inst)
        self.q_refs = inst.vr(["q0.x", "q0.y", "q0.theta"])
        self.out_refs = inst.vr(["base.fx", "base.fy", "base.torque"])
        if inst.fmi == "2":
            self._set, self._get = inst.fmu.setReal, inst.fmu.getReal
        else:
            self._set, self._get = inst.fmu.setFloat64, inst.fmu.getFloat64

    def set_parameters(self, values):
        self.inst.set(values)

    def grad(self, q):
        """dV/dq at pose q, or NaNs when the FMU refuses the pose (out of the mechanism's range)."""
        qx, qy, qt = (float(v) for v in q)
        try:
            self._set(self.q_refs, [qx, qy, qt])
            fx_b, fy_b, t_b = self._get(self.out_refs)
        except Exception:
            self.failures += 1
            # An Error leaves the instance unusable: reset and start a fresh initialization.
            self.inst.enter_init({"startAtEquilibrium": False, "q0.vx": 0.0, "q0.vy": 0.0, "q0.omega": 0.0})
            return np.full(3, np.nan)
        fx, fy = -fx_b, -fy_b
        q3 = -t_b - (qx * fy - (self.H + qy) * fx)
        return -np.array([fx, fy, q3])

    def grads(self, poses):
        return np.array([self.grad(q) for q in poses])

    def close(self):
        self.inst.free()


# --------------------------------------------------------------------------------------------
# Sweeps through simulate_fmu


def chirp_phase(t, f_start, f_end, duration):
    """Phase of the built-in excitation (INTERFACE.md): 2π (f0 t + (f1 - f0) t² / (2T)) for t <= T,
    continued at f1 with continuous phase after T."""
    t = np.asarray(t, dtype=float)
    inside = 2 * np.pi * (f_start * t + (f_end - f_start) * t**2 / (2 * duration))
    at_end = 2 * np.pi * (f_start * duration + (f_end - f_start) * duration / 2)
    after = at_end + 2 * np.pi * f_end * (t - duration)
    return np.where(t <= duration, inside, after)


def base_motion(t, amplitudes, f_start, f_end, duration):
    """The base pose of the built-in sweep, axis by axis (inputs are left at 0)."""
    s = np.sin(chirp_phase(t, f_start, f_end, duration))
    return {axis: amplitudes.get(axis, 0.0) * s for axis in AXES}


SWEEP_OUTPUTS = ["platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega",
                 "deflection.x", "deflection.y", "deflection.theta", "base.fy"]


class SweepFailed(Exception):
    """A run the FMU could not complete: the message, the time of the last good state and the FMU's
    Discard/Error log messages."""

    def __init__(self, message, last_time, messages):
        super().__init__(message)
        self.last_time = last_time
        self.messages = messages


def extract_fmu(path):
    """Unzips the FMU once per study (fresh temporary folder, so a rebuilt FMU is never shadowed by
    an old copy); simulate_fmu accepts the folder in place of the archive."""
    from fmpy import extract

    return extract(str(path))


def simulate(fmu, amplitudes, f_start, f_end, duration, stop_time=None, interval=1e-3, extra=None,
             outputs=SWEEP_OUTPUTS):
    """One simulate_fmu call with the built-in excitation (amplitudes by axis "x", "y", "theta").
    Returns (result, wall time). When the mechanism leaves its range the FMU returns Discard
    (FMI 2.0: fmpy stops early; FMI 3.0: fmpy raises): that is raised as SweepFailed with the FMU's
    log message and the time reached, never returned as if it were a full run."""
    from fmpy import simulate_fmu

    start_values = {
        "excitation.amplitudeX": amplitudes.get("x", 0.0),
        "excitation.amplitudeY": amplitudes.get("y", 0.0),
        "excitation.amplitudeTheta": amplitudes.get("theta", 0.0),
        "excitation.fStart": f_start,
        "excitation.fEnd": f_end,
        "excitation.duration": duration,
        **(extra or {}),
    }
    stop_time = duration if stop_time is None else stop_time
    messages = []

    def logger(*args):
        # fmpy's logger arguments differ between FMI versions: status is third from last, message last.
        status, text = args[-3], args[-1]
        if status >= 2:
            messages.append(text.decode() if isinstance(text, bytes) else str(text))

    started = time.perf_counter()
    try:
        # debug_logging so that FMI 3.0 passes the Discard message (with loggingOn = false an
        # FMI 3.0 FMU must not log at all); the FMU logs only a few lines per run.
        result = simulate_fmu(str(fmu), stop_time=stop_time, output_interval=interval, start_values=start_values,
                              output=outputs, debug_logging=True, logger=logger)
    except Exception as error:  # FMI 3.0: fmpy raises on Discard
        raise SweepFailed(f"{type(error).__name__}: {error}", _discard_time(messages), messages) from None
    wall = time.perf_counter() - started
    t_end = result["time"][-1]
    if t_end < stop_time - 0.5 * interval:
        raise SweepFailed(f"the FMU stopped at t = {t_end:.4f} s of {stop_time:g} s", t_end, messages)
    return result, wall


def _discard_time(messages):
    import re

    for m in messages:
        hit = re.search(r"discarded at t = ([0-9.eE+-]+)", m)
        if hit:
            return float(hit.group(1))
    return float("nan")


# --------------------------------------------------------------------------------------------
# Transmissibility


def fft_transmissibility(t, base, platform, f_lo, f_hi, window="none"):
    """The paper's transmissibility: |FFT(platform)| / |FFT(base)| of the displacement histories of a
    whole sweep (each with its mean removed), on the FFT grid between f_lo and f_hi.

    No window by default, as the paper describes it: the sweep is a transient that starts at 0 Hz
    and ends at fEnd, so the whole record is the signal. A Hann window ("hann") weights the start of
    the record (the low frequencies) by ~t², and since the platform lags the base there, it inflates
    the ratio below a few Hz (about +30% at the vertical resonance for the paper's 60 s sweep)."""
    w = np.hanning(len(t)) if window == "hann" else np.ones(len(t))
    b = np.fft.rfft((base - base.mean()) * w)
    p = np.fft.rfft((platform - platform.mean()) * w)
    f = np.fft.rfftfreq(len(t), t[1] - t[0])
    keep = (f >= f_lo) & (f <= f_hi)
    return f[keep], np.abs(p[keep]) / np.abs(b[keep])


def smooth(values, width):
    """Moving average over `width` FFT bins (edges padded), to read a peak from a noisy FFT ratio."""
    if width <= 1:
        return np.asarray(values, dtype=float)
    pad = width // 2
    padded = np.pad(values, pad, mode="edge")
    return np.convolve(padded, np.ones(width) / width, mode="same")[pad:pad + len(values)]


def resonance_and_isolation(f, T, f_min=0.5):
    """Resonance: the frequency of the largest transmissibility above f_min. Starting isolation
    frequency: the first frequency above the resonance where the transmissibility falls below 1
    (linear interpolation between samples); NaN if it never does."""
    sel = f >= f_min
    i = np.nonzero(sel)[0][np.argmax(T[sel])]
    below = np.nonzero((np.arange(len(f)) > i) & (T < 1.0))[0]
    if len(below) == 0:
        return f[i], T[i], float("nan")
    j = below[0]
    f_iso = f[j - 1] + (1.0 - T[j - 1]) * (f[j] - f[j - 1]) / (T[j] - T[j - 1]) if T[j - 1] >= 1.0 else f[j]
    return f[i], T[i], float(f_iso)


def complex_fundamental(t, signal, frequency):
    """The component at `frequency` as a complex amplitude c with signal ~ Im(c e^{i w t}) + offset
    (least-squares fit of offset, cos, sin): a base motion A sin(w t) has c = A, so the ratio of
    two such amplitudes is the complex transmissibility (its sign and phase included)."""
    w = 2 * np.pi * frequency
    A = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    coef, *_ = np.linalg.lstsq(A, signal, rcond=None)
    return complex(coef[2], coef[1])


def fundamental(t, signal, frequency):
    """Amplitude of the component at `frequency` (least-squares fit of offset, cos, sin)."""
    return abs(complex_fundamental(t, signal, frequency))


def dwell(fmu, frequency, amplitudes, axes=None, settle=6.0, periods=6, min_window=1.5, extra=None):
    """Sine-dwell transmissibility at `frequency`: a harmonic base motion (fStart = fEnd = f) with the
    given amplitudes, run for `settle` s and then over an integer number of periods (at least
    `periods` and `min_window` s). Returns {axis: (h1, p2p)} for each excited axis (or `axes`): h1 the
    ratio of the steady-state platform and base amplitudes at the excitation frequency (first
    harmonic, least squares), p2p the ratio of half peak-to-peak ranges (harmonics included)."""
    axes = axes or [a for a in AXES if amplitudes.get(a, 0.0) > 0]
    n_periods = max(periods, math.ceil(min_window * frequency))
    window = n_periods / frequency
    interval = min(1e-3, 1.0 / (frequency * 40))
    stop = settle + window
    result, _ = simulate(fmu, amplitudes, frequency, frequency, 1.0, stop_time=stop, interval=interval, extra=extra,
                         outputs=[f"platform.{a}" for a in axes])
    t = result["time"]
    late = t >= stop - window - 0.5 * interval
    ratios = {}
    for a in axes:
        p = result[f"platform.{a}"][late]
        p = np.asarray(p, dtype=float)
        ratios[a] = (fundamental(t[late], p, frequency) / amplitudes[a], 0.5 * float(p.max() - p.min()) / amplitudes[a])
    return ratios


# --------------------------------------------------------------------------------------------
# The paper's comparison metrics (Section 4.1, Eqs. 14-18)


def paper_metrics(f, T_test, T_ref, f_min=0.5):
    """The paper's metrics between a tested transmissibility curve T_test and a reference T_ref
    sampled on the same frequencies f (the paper's RK4 and ADAMS curves):

        Eq. (14)  Δf_p = |f_p^test - f_p^ref|                 (peak frequency difference)
        Eq. (15)  δf_p (%) = Δf_p / f_p^ref × 100%
        Eq. (16)  e_A (%) = |T^test(f_p) - T^ref(f_p)| / T^ref(f_p) × 100%
        Eq. (17)  RMSE = sqrt( (1/N) Σ_i [T^test(f_i) - T^ref(f_i)]² )
        Eq. (18)  NRMSE = RMSE / (max(T^ref) - min(T^ref)) × 100%

    f_p is the frequency of the dominant resonance peak (largest T above f_min) of each curve. The
    paper does not say at which f_p Eq. (16) compares the two curves; here it is each curve's own
    peak (the peak amplitude error), which is what the "amplitude error at the peak" reports."""
    sel = f >= f_min
    fs, a, b = f[sel], T_test[sel], T_ref[sel]
    i_t, i_r = np.argmax(a), np.argmax(b)
    d_fp = abs(fs[i_t] - fs[i_r])
    rmse = float(np.sqrt(np.mean((a - b) ** 2)))
    return {
        "f_peak_test": float(fs[i_t]), "f_peak_ref": float(fs[i_r]),
        "delta_fp_Hz": float(d_fp),
        "delta_fp_pct": float(d_fp / fs[i_r] * 100),
        "e_A_pct": float(abs(a[i_t] - b[i_r]) / b[i_r] * 100),
        "RMSE": rmse,
        "NRMSE_pct": float(rmse / (b.max() - b.min()) * 100),
    }


# --------------------------------------------------------------------------------------------
# Linearisation through Model Exchange


STATE_NAMES = ["platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega"]


def linearised_frequencies(path, start_values=None):
    """Undamped natural frequencies (Hz, ascending) from the FMU's own linearisation: the Model
    Exchange Jacobian d der(x) / d x (fmi2GetDirectionalDerivative of the FMI 2.0 FMU at `path`)
    at the static equilibrium, with the hinge dampers set to 0 (their eigenvalues are then
    +-i omega). `start_values` are set before initialization (rod masses, payload, ...)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model

    md = read_model_description(str(path))
    unzipdir = extract(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="linearised")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        values = {**(start_values or {}), "c1": 0.0, "c2": 0.0, "c3": 0.0}
        fmu.setReal([vr[n] for n in values], [float(v) for v in values.values()])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.newDiscreteStates()
        fmu.enterContinuousTimeMode()
        states = [vr[n] for n in STATE_NAMES]
        derivatives = [vr[f"der({n})"] for n in STATE_NAMES]
        jacobian = np.zeros((6, 6))
        for j in range(6):
            seed = [0.0] * 6
            seed[j] = 1.0
            jacobian[:, j] = fmu.getDirectionalDerivative(derivatives, states, seed)
        fmu.terminate()
    finally:
        fmu.freeInstance()
        import shutil

        shutil.rmtree(unzipdir, ignore_errors=True)
    return sorted(abs(lam.imag) / (2 * math.pi) for lam in np.linalg.eigvals(jacobian) if lam.imag > 0)
