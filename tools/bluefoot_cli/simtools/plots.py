"""PNG plots of a simulator LCM log: trunk orientation and height, joint angles, foot contacts."""
import os
import sys


def read_truth(log_path, lcmtypes_path):
    """Returns dict of lists from the SIM_TRUTH messages of the log."""
    sys.path.insert(0, lcmtypes_path)
    import lcm  # noqa: E402  (venv package)
    from bluefoot import lcmt_sim_truth  # noqa: E402  (generated at build time)

    data = {"t": [], "rpy": [], "z": [], "q": [], "contact": []}
    log = lcm.EventLog(log_path, "r")
    for ev in log:
        if ev.channel != "SIM_TRUTH":
            continue
        m = lcmt_sim_truth.decode(ev.data)
        data["t"].append(m.utime * 1e-6)
        data["rpy"].append(list(m.rpy_rad))
        data["z"].append(m.p_WB_m[2])
        data["q"].append(list(m.q_rad))
        data["contact"].append([1 if c else 0 for c in m.foot_contact])
    log.close()
    return data


def write_plots(log_path, out_dir, lcmtypes_path, title=""):
    """Writes trunk.png, joints.png, contacts.png into out_dir; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = read_truth(log_path, lcmtypes_path)
    t = d["t"]
    files = []
    if not t:
        return files
    legs = ["front-left", "rear-left", "rear-right", "front-right"]
    joints = ["hip yaw", "lateral hip", "knee", "ankle"]

    fig, ax = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    for i, name in enumerate(["roll", "pitch", "yaw"]):
        ax[0].plot(t, [r[i] for r in d["rpy"]], label=name)
    ax[0].set_ylabel("trunk angle [rad]")
    ax[0].legend(loc="upper right")
    ax[0].set_title(f"{title} trunk orientation and height")
    ax[1].plot(t, d["z"])
    ax[1].set_ylabel("trunk height z [m]")
    ax[1].set_xlabel("time [s]")
    files.append(os.path.join(out_dir, "trunk.png"))
    fig.tight_layout()
    fig.savefig(files[-1], dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(4, 1, sharex=True, figsize=(9, 9))
    for leg in range(4):
        for j in range(4):
            ax[leg].plot(t, [q[4 * leg + j] for q in d["q"]], label=joints[j])
        ax[leg].set_ylabel(f"leg {leg + 1} [rad]")
        ax[leg].set_title(legs[leg], fontsize=9)
    ax[0].legend(loc="upper right", fontsize=8)
    ax[3].set_xlabel("time [s]")
    files.append(os.path.join(out_dir, "joints.png"))
    fig.tight_layout()
    fig.savefig(files[-1], dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(1, 1, figsize=(9, 3))
    for leg in range(4):
        ax.step(t, [c[leg] * 0.8 + leg for c in d["contact"]], where="post", label=legs[leg])
    ax.set_yticks([0.4, 1.4, 2.4, 3.4])
    ax.set_yticklabels(legs)
    ax.set_xlabel("time [s]")
    ax.set_title("foot contacts (high = touching)")
    files.append(os.path.join(out_dir, "contacts.png"))
    fig.tight_layout()
    fig.savefig(files[-1], dpi=100)
    plt.close(fig)
    return files
