"""PNG plots of the motion brain in a simulator log: CPG outputs and their phase portraits (y1
against y2 per leg, which the thesis promised and never drew), the gait diagram of the foot
contacts, and the trunk attitude the motion brain used against the true one."""
import math
import os
import sys

LEGS = ["FL", "RL", "RR", "FR"]


def read(log_path, lcmtypes_path):
    sys.path.insert(0, lcmtypes_path)
    import lcm  # noqa: E402  (venv package)
    from bluefoot import lcmt_motion_brain, lcmt_sim_truth  # noqa: E402  (generated)

    mb = {"t": [], "y1": [], "y2": [], "phase": [], "swing": [], "att": [], "state": []}
    tr = {"t": [], "rpy": [], "contact": []}
    log = lcm.EventLog(log_path, "r")
    for ev in log:
        if ev.channel == "MOTION_BRAIN":
            m = lcmt_motion_brain.decode(ev.data)
            mb["t"].append(m.utime * 1e-6)
            mb["y1"].append(list(m.cpg_y1))
            mb["y2"].append(list(m.cpg_y2))
            mb["phase"].append(list(m.phase))
            mb["swing"].append(list(m.swing))
            mb["att"].append(list(m.attitude_rad))
            mb["state"].append(m.state)
        elif ev.channel == "SIM_TRUTH":
            m = lcmt_sim_truth.decode(ev.data)
            tr["t"].append(m.utime * 1e-6)
            tr["rpy"].append(list(m.rpy_rad))
            tr["contact"].append([1 if c else 0 for c in m.foot_contact])
    log.close()
    return mb, tr


def write_gait_plots(log_path, out_dir, lcmtypes_path, title=""):
    """Writes cpg.png, phase_portraits.png, gait_diagram.png, attitude.png; returns their paths
    (none when the log has no motion brain)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mb, tr = read(log_path, lcmtypes_path)
    if not mb["t"]:
        return []
    files = []
    t = mb["t"]
    # The oscillator states; while no CPG drives the legs the application's phase clock is drawn
    # as the point (cos 2 pi phase, sin 2 pi phase) of the unit circle, and the titles say so.
    have_cpg = any(abs(v) > 0 for row in mb["y1"] for v in row)
    if have_cpg:
        y1, y2, what = mb["y1"], mb["y2"], "CPG outputs"
    else:
        y1 = [[math.cos(2 * math.pi * p) for p in row] for row in mb["phase"]]
        y2 = [[math.sin(2 * math.pi * p) for p in row] for row in mb["phase"]]
        what = "phase clock (no CPG state in the log)"

    fig, ax = plt.subplots(4, 1, sharex=True, figsize=(10, 8))
    for leg in range(4):
        ax[leg].plot(t, [r[leg] for r in y1], label="y1")
        ax[leg].plot(t, [r[leg] for r in y2], label="y2 (> 0: swing)")
        ax[leg].set_ylabel(LEGS[leg])
    ax[0].legend(loc="upper right")
    ax[0].set_title(f"{title} {what}")
    ax[-1].set_xlabel("time [s]")
    files.append(os.path.join(out_dir, "cpg.png"))
    fig.tight_layout()
    fig.savefig(files[-1], dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(1, 4, figsize=(14, 4))
    for leg in range(4):
        ax[leg].plot([r[leg] for r in y1], [r[leg] for r in y2], lw=0.5)
        ax[leg].set_aspect("equal")
        ax[leg].set_title(f"{LEGS[leg]}")
        ax[leg].set_xlabel("y1")
    ax[0].set_ylabel("y2")
    fig.suptitle(f"{title} phase portraits, {what}")
    files.append(os.path.join(out_dir, "phase_portraits.png"))
    fig.tight_layout()
    fig.savefig(files[-1], dpi=100)
    plt.close(fig)

    # Gait diagram: the last 5 s of the true foot contacts (bars = stance), with the schedule.
    if tr["t"]:
        t_end = tr["t"][-1]
        fig, ax = plt.subplots(figsize=(10, 3))
        for leg in range(4):
            start = None
            for ti, c in zip(tr["t"], tr["contact"]):
                if ti < t_end - 5:
                    continue
                if c[leg] and start is None:
                    start = ti
                if not c[leg] and start is not None:
                    ax.broken_barh([(start, ti - start)], (leg + 0.55, 0.35), color="k")
                    start = None
            if start is not None:
                ax.broken_barh([(start, t_end - start)], (leg + 0.55, 0.35), color="k")
            sched = [(ti, 1 - s[leg]) for ti, s in zip(t, mb["swing"]) if ti >= t_end - 5]
            ax.fill_between([a for a, _ in sched], leg + 0.1,
                            [leg + 0.1 + 0.35 * s for _, s in sched],
                            step="post", color="tab:blue", alpha=0.4)
        ax.set_yticks([0.5 + i for i in range(4)])
        ax.set_yticklabels(LEGS)
        ax.set_ylim(0, 4)
        ax.set_xlabel("time [s]")
        ax.set_title(f"{title} gait diagram: contacts (black) and scheduled stance (blue)")
        files.append(os.path.join(out_dir, "gait_diagram.png"))
        fig.tight_layout()
        fig.savefig(files[-1], dpi=100)
        plt.close(fig)

        fig, ax = plt.subplots(3, 1, sharex=True, figsize=(10, 7))
        for i, name in enumerate(["roll", "pitch", "yaw"]):
            ax[i].plot(tr["t"], [r[i] for r in tr["rpy"]], label="true")
            ax[i].plot(t, [r[i] for r in mb["att"]], label="motion brain estimate")
            ax[i].set_ylabel(f"{name} [rad]")
        ax[0].legend(loc="upper right")
        ax[0].set_title(f"{title} trunk attitude: estimated against true")
        ax[-1].set_xlabel("time [s]")
        files.append(os.path.join(out_dir, "attitude.png"))
        fig.tight_layout()
        fig.savefig(files[-1], dpi=100)
        plt.close(fig)
    return files
