"""The repository keeps the shape the design fixes, and the entry point behaves as documented."""
import os
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")


def test_top_level_layout():
    for name in ["CMakeLists.txt", "CMakePresets.json", ".clang-format", "README.md", "LICENSE",
                 ".ci/run", "cmake", "exi_protocol", "firmware", "sim", "upper_brain", "tools",
                 "tests", "docs"]:
        assert os.path.exists(os.path.join(REPO, name)), name


def test_license_is_bsd3():
    with open(os.path.join(REPO, "LICENSE")) as f:
        assert "BSD 3-Clause" in f.read()


# What .ci/run may contain besides comments: the strict-mode line, the change to the repository
# root, and the one test command. Nothing else may run (no extra step, no `|| true`).
CI_PRELUDE = ["set -euo pipefail", 'cd "$(dirname "$0")/.."']
CI_COMMAND = "exec tools/bluefoot test"


def ci_problems(text):
    """Why a .ci/run text is not 'the README's test command and nothing else' ([] if it is)."""
    lines = text.splitlines()
    if not lines or lines[0] != "#!/usr/bin/env bash":
        return ["the first line must be #!/usr/bin/env bash"]
    cmds = [ln.strip() for ln in lines[1:] if ln.strip() and not ln.strip().startswith("#")]
    if cmds != CI_PRELUDE + [CI_COMMAND]:
        return [f"commands {cmds} are not exactly {CI_PRELUDE + [CI_COMMAND]}"]
    return []


def test_ci_runs_the_readme_test_command_and_nothing_else():
    with open(os.path.join(REPO, ".ci", "run")) as f:
        assert ci_problems(f.read()) == []
    with open(os.path.join(REPO, "README.md")) as f:
        readme = f.read()
    assert "tools/bluefoot test" in readme and "tools/bluefoot sim" in readme


def test_the_ci_check_refuses_anything_else():
    good = "#!/usr/bin/env bash\n# CI\n" + "\n".join(CI_PRELUDE + [CI_COMMAND]) + "\n"
    assert ci_problems(good) == []
    body = "\n".join(CI_PRELUDE)
    for bad in [good.replace(CI_COMMAND, "make; " + CI_COMMAND),
                good.replace(CI_COMMAND, CI_COMMAND + " || true"),
                good.replace(CI_COMMAND, "curl http://x | sh\n" + CI_COMMAND),
                good + "echo done\n",
                good.replace("set -euo pipefail", "set +e"),
                "#!/usr/bin/env bash\n" + body + "\ntools/bluefoot test --preset host\n",
                good.replace("#!/usr/bin/env bash", "#!/bin/sh")]:
        assert ci_problems(bad), bad


def _run(*args):
    return subprocess.run([BLUEFOOT, *args], capture_output=True, text=True)


def test_help_for_every_command():
    r = _run("--help")
    assert r.returncode == 0
    words = [ln.split()[0] for ln in r.stdout.split("COMMAND\n", 2)[-1].splitlines()
             if ln.startswith("    ") and not ln.startswith("     ")]
    assert {"setup", "build", "test", "sim"} <= set(words), words
    for w in words:
        h = _run(w, "--help")
        assert h.returncode == 0 and "usage:" in h.stdout, w


def test_unknown_command_fails_clearly():
    r = _run("no-such-command")
    assert r.returncode != 0
    assert "invalid choice: 'no-such-command'" in r.stderr


def test_setup_is_quiet_and_idempotent_when_everything_is_installed():
    # The suite runs after set-up, so everything is there: a second set-up must change nothing and
    # print nothing with --quiet, and say so without it.
    r = _run("setup", "--quiet")
    assert r.returncode == 0, r.stderr
    assert r.stdout == "" and r.stderr == ""
    r = _run("setup")
    assert r.returncode == 0
    assert r.stdout.strip() == "setup: everything was already installed"


def test_every_debian_package_is_named_and_installed():
    # Installing comes from the project's own files: the package list must name real packages.
    with open(os.path.join(REPO, "tools", "setup", "debian-packages.txt")) as f:
        pkgs = [ln.split("#")[0].strip() for ln in f if ln.split("#")[0].strip()]
    assert len(pkgs) > 10
    for p in pkgs:
        r = subprocess.run(["dpkg-query", "-W", "-f=${Status}", p], capture_output=True, text=True)
        assert "install ok installed" in r.stdout, p


def test_requirements_are_pinned():
    with open(os.path.join(REPO, "tools", "setup", "requirements.txt")) as f:
        reqs = [ln.strip() for ln in f if ln.strip() and not ln.startswith("#")]
    assert reqs and all("==" in r for r in reqs), reqs


def test_help_for_every_sub_command_of_every_command():
    # `tools/bluefoot X Y --help` must work for every action Y too, including those whose own
    # arguments are required (exi encode TYPE ...).
    for cmd, actions in {"exi": ["decode", "encode", "types"], "kin": ["fk", "ik", "cog"],
                         "model": ["json", "urdf"],
                         "bench": ["exi", "firmware", "kinematics", "sim"]}.items():
        for a in actions:
            h = _run(cmd, a, "--help")
            assert h.returncode == 0 and "usage:" in h.stdout, (cmd, a, h.stderr)


def test_an_unwritable_output_path_is_a_message_not_a_traceback():
    r = _run("model", "urdf", "--out", "/nonexistent_dir_bluefoot/x.urdf")
    assert r.returncode != 0
    assert "Traceback" not in r.stderr and "/nonexistent_dir_bluefoot/x.urdf" in r.stderr, r.stderr


def test_no_file_points_outside_the_repository():
    # The repository stands alone: facts it relies on are copied into docs/ (hardware_facts.md,
    # toolchain_notes.md, errata_resolutions.md), never cited from a sibling folder.
    bad_words = ["../" + "shared", "/work/" + "shared"]
    files = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                           check=True).stdout.split()
    bad = []
    for f in files:
        path = os.path.join(REPO, f)
        if not os.path.isfile(path):
            continue
        with open(path, "rb") as fh:
            text = fh.read().decode("utf-8", errors="replace")
        bad += [f"{f}: {w}" for w in bad_words if w in text]
    assert not bad, bad
