"""libcosim (libcosimpy 0.0.6) runs the isolator FMU as a second, independent master: the FMI 2.0
FMU alone and from an SSP system structure give what fmpy gives at the same communication step.
libcosim imports FMI 1.0/2.0 only (loading the FMI 3.0 FMU crashes the process, so it is not
tried here); it reads SSP 1.0 (.ssd file, folder or .ssp archive), parameter bindings included,
and steps in nanoseconds."""

import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import fmu_path

libcosim_execution = pytest.importorskip("libcosimpy.CosimExecution")
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

STEP_NS = 1_000_000  # 1 ms
STOP_NS = 500_000_000  # 0.5 s
EXCITATION = {"excitation.amplitudeY": 0.225e-3, "excitation.fStart": 10.0, "excitation.fEnd": 10.0}
OUTPUTS = ["platform.y", "platform.ay", "base.fy"]

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="IsolatorAlone"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="IsolatorAlone">
    <ssd:Elements>
      <ssd:Component name="isolator" source="resources/CoupledIsolator.fmu"
          type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="platform.y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="excitation"><ssv:Parameters>
            {parameters}
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5"/>
</ssd:SystemStructureDescription>
"""


def fmpy_reference():
    result = simulate_fmu(fmu_path("2.0"), stop_time=STOP_NS * 1e-9, output_interval=STEP_NS * 1e-9,
                          start_values=EXCITATION, output=OUTPUTS)
    return {name: result[name][-1] for name in OUTPUTS}


def last_values(execution, index):
    references = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    return references, observer


def assert_same_as_fmpy(values):
    reference = fmpy_reference()
    for name, value in zip(OUTPUTS, values):
        assert value == pytest.approx(reference[name], rel=1e-9, abs=1e-12), name
    assert np.isfinite(values).all()


def test_libcosim_steps_the_fmi2_fmu_like_fmpy():
    log_output_level(CosimLogLevel.ERROR)
    execution = libcosim_execution.CosimExecution.from_step_size(step_size=STEP_NS)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path("2.0"), instance_name="isolator"))
    references, observer = last_values(execution, index)
    for name, value in EXCITATION.items():
        assert execution.real_initial_value(index, references[name], value)
    assert execution.simulate_until(target_time=STOP_NS)
    assert execution.status().current_time == STOP_NS
    assert_same_as_fmpy(observer.last_real_values(index, [references[n] for n in OUTPUTS]))


def test_libcosim_reads_an_ssp_archive_with_parameter_bindings(tmp_path):
    log_output_level(CosimLogLevel.ERROR)
    parameters = "\n".join(f'<ssv:Parameter name="{name}"><ssv:Real value="{value!r}"/></ssv:Parameter>'
                           for name, value in EXCITATION.items())
    ssp = tmp_path / "IsolatorAlone.ssp"
    with zipfile.ZipFile(ssp, "w") as archive:
        archive.writestr("SystemStructure.ssd", SSD.format(parameters=parameters))
        archive.write(fmu_path("2.0"), "resources/CoupledIsolator.fmu")
    execution = libcosim_execution.CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=STEP_NS)
    index = execution.slave_index_from_instance_name("isolator")
    references, observer = last_values(execution, index)
    assert execution.simulate_until(target_time=STOP_NS)
    assert_same_as_fmpy(observer.last_real_values(index, [references[n] for n in OUTPUTS]))
