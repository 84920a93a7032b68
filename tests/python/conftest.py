"""Shared helpers for the fmpy tests: where the FMUs are, and low-level
instances that capture the FMU's log messages."""

import ctypes
import pathlib

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = {
    "2.0": ROOT / "dist" / "fmi2" / "CoupledIsolator.fmu",
    "3.0": ROOT / "dist" / "fmi3" / "CoupledIsolator.fmu",
}
VERSIONS = list(FMUS)


def fmu_path(version):
    path = FMUS[version]
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmus.sh first")
    return str(path)


@pytest.fixture(params=VERSIONS, ids=lambda v: f"fmi{v[0]}")
def version(request):
    return request.param


_EXTRACTED = {}
# Loggers handed to fmpy's logger proxy, kept for the whole session (see Instance).
_PROXIED_LOGGERS = []


def extracted(version):
    """Extracts each FMU once per test session."""
    if version not in _EXTRACTED:
        _EXTRACTED[version] = extract(fmu_path(version))
    return _EXTRACTED[version]


def description(version):
    return read_model_description(fmu_path(version))


def vrs(version):
    """Value reference of every variable, by name."""
    return {v.name: v.valueReference for v in description(version).modelVariables}


class Instance:
    """A low-level fmpy instance of either version with one API, recording
    every log message as (status, category, message)."""

    def __init__(self, version, name="isolator", logging_on=True):
        self.version = version
        self.messages = []
        md = description(version)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        unzip = extracted(version)
        if version == "2.0":
            self.fmu = FMU2Slave(
                guid=md.guid,
                unzipDirectory=unzip,
                modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=name,
            )

            def logger(env, instance, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))

            callbacks = fmi2CallbackFunctions()
            callbacks.logger = fmi2CallbackLoggerTYPE(logger)
            callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(ctypes.byref(callbacks))
            self._callbacks = callbacks
            # addLoggerProxy keeps this logger in a process-wide pointer that
            # fmpy's default callbacks (simulate_fmu without `logger=`) go
            # through too: it must outlive the instance, or a later FMU that
            # logs through the default callbacks calls a freed closure.
            _PROXIED_LOGGERS.append(callbacks)
            self.fmu.instantiate(callbacks=callbacks, loggingOn=logging_on)
        else:
            self.fmu = FMU3Slave(
                guid=md.guid,
                unzipDirectory=unzip,
                modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=name,
            )

            def log_message(env, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))

            self._log = log_message
            self.fmu.instantiate(loggingOn=logging_on, logMessage=log_message)

    # Life cycle -----------------------------------------------------------
    def initialize(self, start_values=None, start_time=0.0, stop_time=None, tolerance=None):
        if self.version == "2.0":
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
            self.set(start_values or {})
            self.fmu.enterInitializationMode()
        else:
            self.set(start_values or {})
            self.fmu.enterInitializationMode(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.fmu.exitInitializationMode()

    def step(self, time, step):
        return self.fmu.doStep(time, step)

    def free(self):
        self.fmu.freeInstance()

    # Values ---------------------------------------------------------------
    def set(self, values):
        for name, value in values.items():
            kind = self.types[name]
            vr = [self.vr[name]]
            if kind == "Boolean":
                self.fmu.setBoolean(vr, [bool(value)])
            elif kind in ("Enumeration", "Integer", "Int32"):
                if self.version == "2.0":
                    self.fmu.setInteger(vr, [int(value)])
                elif kind == "Enumeration":
                    self.fmu.setInt64(vr, [int(value)])
                else:
                    self.fmu.setInt32(vr, [int(value)])
            else:
                if self.version == "2.0":
                    self.fmu.setReal(vr, [float(value)])
                else:
                    self.fmu.setFloat64(vr, [float(value)])

    def get(self, *names):
        refs = [self.vr[n] for n in names]
        if self.version == "2.0":
            return self.fmu.getReal(refs)
        return self.fmu.getFloat64(refs)

    def errors(self):
        return [m for m in self.messages if m[0] >= 3]
