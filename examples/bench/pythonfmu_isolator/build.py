"""Builds the pythonfmu peer: dist/pythonfmu/CoupledIsolatorPy.fmu (FMI 2.0
Co-Simulation), with isolator_numpy.py as a project file.

    .venv/bin/python examples/bench/pythonfmu_isolator/build.py

The FMU runs the Python model inside the importing process (pythonfmu's
binary embeds the interpreter it is loaded into), so NumPy and SciPy must be
importable there: load it from the project's .venv.
"""

import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
DEFAULT = ROOT / "dist" / "pythonfmu" / "CoupledIsolatorPy.fmu"


def build(dest=DEFAULT):
    from pythonfmu import FmuBuilder

    sys.path.insert(0, str(HERE.parent))  # isolator_numpy, imported by the script
    dest = pathlib.Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    return FmuBuilder.build_FMU(HERE / "isolator_py.py", dest=dest, project_files=[HERE.parent / "isolator_numpy.py"])


if __name__ == "__main__":
    print(build(sys.argv[1] if len(sys.argv) > 1 else DEFAULT))
