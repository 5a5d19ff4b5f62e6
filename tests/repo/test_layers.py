"""Dependencies point down only (docs/architecture.md "Layers"): no upward include, link or path
anywhere in the repository, and the check provably catches each kind."""
import os
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import layers  # noqa: E402


@pytest.fixture(scope="module")
def index():
    return layers.HeaderIndex(layers.git_files())


def test_the_repository_has_no_upward_dependency():
    v = layers.repository_violations()
    assert not v, "upward dependencies (docs/architecture.md, Layers):\n" + "\n".join(v)


def test_every_code_folder_has_a_layer():
    for top in ["exi_protocol/", "firmware/lib/", "firmware/hal/", "firmware/ports/",
                "firmware/apps/", "firmware/target_test/", "sim/", "upper_brain/", "tools/",
                "tests/"]:
        assert layers.layer_of(top + "x.cpp") is not None, top
    assert layers.layer_of("cmake/BlueFootTarget.cmake") is None


def test_an_upward_include_is_caught(index):
    # A port including the simulator or an application; an algorithm including the HAL.
    v = layers.include_violations("firmware/ports/host/src/x.cpp",
                                  '#include "run/simulation.h"\n#include "bluefoot/bringup/bringup.h"\n'
                                  '#include "bluefoot/hal/uart.h"\n', index)
    assert len(v) == 2 and "simulator" in v[0] and "applications" in v[1], v
    v = layers.include_violations("firmware/lib/kinematics/src/x.cpp",
                                  '#include "bluefoot/hal/uart.h"\n', index)
    assert len(v) == 1 and "hardware interfaces" in v[0], v
    # Generated headers count too: the protocol must not include the simulator's LCM types.
    v = layers.include_violations("exi_protocol/src/x.cpp", '#include "bluefoot/lcmt_imu.hpp"\n',
                                  index)
    assert len(v) == 1, v
    # Downward and same-layer includes are fine; tests may use the on-target test runtime.
    assert not layers.include_violations("sim/run/x.cpp", '#include "bluefoot/hal/uart.h"\n', index)
    assert not layers.include_violations(
        "firmware/lib/kinematics/src/x_target_test.cpp",
        '#include "bluefoot/target_test/target_test.h"\n', index)
    assert layers.include_violations("firmware/lib/kinematics/src/x.cpp",
                                     '#include "bluefoot/target_test/target_test.h"\n', index)


def test_an_upward_link_is_caught():
    cmake = {
        "sim/CMakeLists.txt": "add_library(bluefoot_sim_run STATIC a.cpp)\n",
        "firmware/ports/host/CMakeLists.txt":
            "bluefoot_firmware_library(bluefoot_port_host SOURCES a.cpp PUBLIC_LIBS bluefoot_hal)\n"
            "bluefoot_add_gtest(bluefoot_port_host_test SOURCES t.cpp\n"
            "                   LIBS bluefoot_port_host bluefoot_sim_run)\n"
            "target_link_libraries(bluefoot_port_host PUBLIC bluefoot_sim_run)  # the bad one\n",
        "firmware/hal/CMakeLists.txt": "add_library(bluefoot_hal INTERFACE)\n",
    }
    v = layers.link_violations(cmake)
    assert len(v) == 2 and all("links bluefoot_sim_run" in x for x in v), v
    del cmake["sim/CMakeLists.txt"]
    assert not layers.link_violations(cmake)  # an unknown (imported) library is not a layer


def test_a_path_of_a_higher_layer_in_cmake_is_caught():
    text = "bluefoot_add_pytest(exi.cli ${CMAKE_SOURCE_DIR}/tools/bluefoot_cli/tests/t.py)\n"
    assert len(layers.cmake_path_violations("exi_protocol/CMakeLists.txt", text)) == 1
    assert not layers.cmake_path_violations("tools/CMakeLists.txt", text)
    assert not layers.cmake_path_violations("exi_protocol/CMakeLists.txt", "# " + text)


def test_it_catches_the_upward_dependencies_issue_8_removed():
    # The state before issue 8 (commit faaf2ea), when the history is there: the host port test
    # linked the simulator's check handler, the target-test runtime in ports/ included the
    # bring-up application, exi_protocol/ registered a test of tools/.
    def show(path):
        r = subprocess.run(["git", "show", f"faaf2ea:{path}"], cwd=layers.REPO,
                           capture_output=True, text=True)
        if r.returncode != 0:
            pytest.skip("commit faaf2ea is not in this clone")
        return r.stdout
    cmake = {p: show(p) for p in ["firmware/ports/host/CMakeLists.txt", "sim/CMakeLists.txt"]}
    assert any("bluefoot_sim_check" in v for v in layers.link_violations(cmake))
    bench = "firmware/ports/target_test/tests/firmware_bench_test.cpp"
    idx = layers.HeaderIndex(layers.git_files())
    assert layers.include_violations(bench, show(bench), idx)
    assert layers.cmake_path_violations("exi_protocol/CMakeLists.txt",
                                        show("exi_protocol/CMakeLists.txt"))
