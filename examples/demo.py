"""Demonstration on the built FMU: the paper's vertical sweep (0-30 Hz over
60 s, base amplitude 0.225 mm, MODEL.md §8) through fmpy, its
transmissibility as the paper computes it (ratio of the FFTs of platform and
base displacement), the resonance and the start of isolation, and the energy
balance. Writes examples/out/demo_vertical_sweep.png.

    python examples/demo.py [--fmi 2|3] [--quick]
"""

import argparse
import pathlib
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]


def transmissibility(t, base, platform, f_max):
    """|FFT(platform)| / |FFT(base)| of the displacement histories (the paper's Eq. for T)."""
    # No window: a sweep is not a stationary signal, and a taper would weigh
    # the frequencies by when the sweep passes them (it inflates the peak).
    base_spectrum = np.fft.rfft(base - base.mean())
    platform_spectrum = np.fft.rfft(platform - platform.mean())
    frequency = np.fft.rfftfreq(len(t), t[1] - t[0])
    keep = (frequency > 0.3) & (frequency < f_max)
    ratio = np.abs(platform_spectrum[keep]) / np.abs(base_spectrum[keep])
    return frequency[keep], ratio


def smooth(values, width):
    kernel = np.ones(width) / width
    return np.convolve(values, kernel, mode="same")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmi", choices=["2", "3"], default="3", help="FMI version of the FMU to run (default 3)")
    parser.add_argument("--quick", action="store_true", help="a 12 s sweep to 12 Hz instead of 60 s to 30 Hz")
    args = parser.parse_args()

    from fmpy import simulate_fmu

    fmu = ROOT / "dist" / f"fmi{args.fmi}" / "CoupledIsolator.fmu"
    duration, f_end = (12.0, 12.0) if args.quick else (60.0, 30.0)
    amplitude = 0.225e-3
    print(f"Simulating {fmu.relative_to(ROOT)}: vertical sweep 0-{f_end:g} Hz over {duration:g} s, "
          f"base amplitude {amplitude * 1e3:g} mm, 1 ms communication steps ...", flush=True)
    started = time.perf_counter()
    result = simulate_fmu(
        str(fmu),
        stop_time=duration,
        output_interval=1e-3,
        start_values={
            "excitation.amplitudeY": amplitude,
            "excitation.fStart": 0.0,
            "excitation.fEnd": f_end,
            "excitation.duration": duration,
        },
        output=["platform.y", "deflection.y", "deflection.compression", "base.fy",
                "energy.potential", "energy.kinetic", "energy.dissipated", "energy.baseWork"],
    )
    elapsed = time.perf_counter() - started
    t = result["time"]
    # The base motion is the built-in sweep; reconstruct it exactly for the spectrum.
    phase = 2 * np.pi * (0.5 * f_end / duration * t**2)
    base = amplitude * np.sin(phase)
    platform = result["platform.y"] - result["platform.y"][0]
    frequency, ratio = transmissibility(t, base, platform, 0.95 * f_end)
    ratio_smooth = smooth(ratio, 25)
    peak = np.argmax(ratio_smooth)
    after_peak = np.nonzero((frequency > frequency[peak]) & (ratio_smooth < 1.0))[0]
    isolation_start = frequency[after_peak[0]] if len(after_peak) else float("nan")
    energy = result["energy.kinetic"] + result["energy.potential"] + result["energy.dissipated"] - result["energy.baseWork"]
    drift = np.max(np.abs(energy - energy[0]))

    print(f"  wall time {elapsed:.2f} s for {len(t) - 1} steps ({elapsed / (len(t) - 1) * 1e6:.1f} us per step through fmpy)")
    print(f"  static compression Ycomp = {result['deflection.compression'][0]:.6f} (MODEL.md: 0.568048)")
    print(f"  vertical resonance      = {frequency[peak]:.2f} Hz, peak transmissibility {ratio_smooth[peak]:.2f} (paper: near 2 Hz)")
    print(f"  isolation starts at     = {isolation_start:.2f} Hz (paper: about 5 Hz)")
    tail = frequency > 0.8 * frequency[-1]
    print(f"  transmissibility near {frequency[-1]:.0f} Hz = {np.median(ratio[tail]):.3f}")
    print(f"  energy balance: kinetic + potential + dissipated - baseWork varies by {drift:.2e} J "
          f"(dissipated {result['energy.dissipated'][-1]:.3e} J)")

    out = ROOT / "examples" / "out"
    out.mkdir(parents=True, exist_ok=True)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("  (matplotlib missing: no plot)")
        return
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), constrained_layout=True)
    ax1.plot(t, base * 1e3, lw=0.4, label="base y")
    ax1.plot(t, platform * 1e3, lw=0.4, label="platform y (about equilibrium)")
    ax1.set_xlabel("time (s)")
    ax1.set_ylabel("displacement (mm)")
    ax1.legend(loc="upper right")
    ax1.set_title("CoupledIsolator FMU: vertical sweep through fmpy")
    ax2.semilogy(frequency, ratio, lw=0.3, color="0.7", label="FFT ratio")
    ax2.semilogy(frequency, ratio_smooth, lw=1.2, label="smoothed")
    ax2.axhline(1.0, color="k", lw=0.8)
    ax2.axvline(isolation_start, color="g", ls="--", lw=0.8, label=f"isolation from {isolation_start:.1f} Hz")
    ax2.set_xlabel("frequency (Hz)")
    ax2.set_ylabel("displacement transmissibility")
    ax2.legend()
    path = out / "demo_vertical_sweep.png"
    fig.savefig(path, dpi=110)
    print(f"  plot: {path.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
