"""tools/bluefoot upper: options refused clearly, and a short SIL run of the whole program (the
drivers over pseudo-terminals, map, camera, commands) whose summary shows every part working."""
import json
import os
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
EXE = os.path.join(os.environ.get("BLUEFOOT_BUILD_DIR", os.path.join(REPO, "build", "host")),
                   "upper_brain", "bluefoot_upper")


def _run(*args):
    return subprocess.run([BLUEFOOT, "upper", *args], capture_output=True, text=True)


def test_help_lists_the_options():
    r = _run("--help")
    assert r.returncode == 0
    for opt in ("--port", "--sil", "--urg", "--out", "--lcm", "--duration", "--lidar", "xv11"):
        assert opt in r.stdout


def test_bad_options_are_refused():
    assert _run().returncode != 0                               # neither --port nor --sil
    r = _run("--port", "/dev/ttyUSB0")
    assert r.returncode == 2 and "--urg" in r.stderr
    r = _run("--sil", "--duration", "-1")
    assert r.returncode == 2 and "duration" in r.stderr
    r = subprocess.run([EXE, "--sil", "--duration", "nan"], capture_output=True, text=True)
    assert r.returncode == 2
    r = subprocess.run([EXE, "--goal", "1"], capture_output=True, text=True)
    assert r.returncode == 2
    r = subprocess.run([EXE, "--sil", "--lidar", "lms200"], capture_output=True, text=True)
    assert r.returncode == 2 and "urg or xv11" in r.stderr


def test_missing_serial_port_is_retried_not_fatal(tmp_path):
    r = subprocess.run([EXE, "--port", str(tmp_path / "none"), "--urg", str(tmp_path / "none2"),
                        "--duration", "0.6", "--lcm", "memq://"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["states"] == 0 and s["scans"] == 0 and s["rm48_open_failures"] >= 2


def test_sil_run_maps_tracks_and_commands(tmp_path):
    r = _run("--sil", "--duration", "4", "--lcm", "memq://", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["states"] >= 300                  # 100 Hz state packets over the pty
    assert s["scans"] >= 30                    # 10 Hz URG scans through SCIP 2.0
    assert s["lidar_parser_errors"] == 0 and s["link_rejected"] == 0
    assert s["beams_without_pose"] == 0        # every beam found its pose
    assert s["observed_cells"] > 1000
    assert s["detections"] >= 0.95 * s["frames"] > 0
    assert s["commands_received_by_peer"] >= 0.9 * s["commands"] > 0
    assert s["maps_published"] >= 35           # scheduled at 10 Hz of robot time
    assert (tmp_path / "elevation_map.png").stat().st_size > 1000
    assert json.loads((tmp_path / "summary.json").read_text()) == s


def test_sil_run_maps_from_the_xv11(tmp_path):
    """The XV-11 path of the program: the PLDS packet encoder behind a pty (5 turns a second,
    each reading cast at its instant from the walking trunk), the real Xv11Driver over
    TermiosPort, the tilted 360 deg line projected with the pose per beam into the map."""
    r = _run("--sil", "--lidar", "xv11", "--terrain", "stairs", "--duration", "4",
             "--lcm", "memq://", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["lidar"] == "xv11"
    assert s["scans"] >= 12                    # 5 Hz turns (the first needs the time fit)
    assert s["lidar_opens"] == 1 and s["lidar_parser_errors"] == 0
    assert s["beams_without_pose"] == 0
    assert s["points"] >= 100 * s["scans"]     # the front half of each turn meets the ground
    assert s["observed_cells"] > 500
    assert s["maps_published"] >= 30
