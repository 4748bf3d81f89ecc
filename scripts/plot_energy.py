"""Power flows of one lift-and-lower cycle of fmu/loader_lift.fmu and the oil's temperature over
repeated cycles, from the FMU's energy and thermal outputs (docs/energy.md).
Writes docs/loader_power.png and docs/loader_temperature.png."""

from pathlib import Path

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FMU = str(ROOT / "fmu" / "loader_lift.fmu")


def cycle_inputs(t_end, dt, period=8.5):
    """x_ref: 0.5 s rest, 3 s up at 0.1 m/s, 1 s hold, 3 s down, 1 s hold (repeated)."""
    t = np.arange(0.0, t_end + dt / 2, dt)
    tau = np.mod(t, period)
    v = np.where((tau >= 0.5) & (tau < 3.5), 0.1, np.where((tau >= 4.5) & (tau < 7.5), -0.1, 0.0))
    x = 0.2 + np.clip(tau - 0.5, 0, 3) * 0.1 - np.clip(tau - 4.5, 0, 3) * 0.1
    sig = np.zeros(len(t), dtype=[("time", float), ("drive.x_ref", float), ("drive.v_ref", float),
                                   ("lhv_A.command", float), ("lhv_B.command", float), ("drive.lhv_command", float)])
    sig["time"], sig["drive.x_ref"], sig["drive.v_ref"] = t, x, v
    # The drive gets the valves' command too: it holds its speed at 0 while they are closed.
    sig["lhv_A.command"] = sig["lhv_B.command"] = sig["drive.lhv_command"] = 1.0
    return sig


def main():
    out = ROOT / "docs"
    r = fmpy.simulate_fmu(FMU, stop_time=8.5, output_interval=5e-3, input=cycle_inputs(8.5, 5e-3),
                          output=["drive.P_dc", "drive.P_shaft" if False else "drive.P_el", "pump.P_hyd",
                                  "energy.P_delivered", "energy.P_loss", "drive.P_copper", "drive.P_iron",
                                  "drive.P_inverter", "pump.P_loss", "energy.eta_cycle", "cylinder.x"])
    fig, ax = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    t = r["time"]
    for name, label in [("drive.P_dc", "DC link (drive.P_dc)"), ("drive.P_el", "machine terminals (drive.P_el)"),
                        ("pump.P_hyd", "pump hydraulic (pump.P_hyd)"), ("energy.P_delivered", "to the load (energy.P_delivered)")]:
        ax[0].plot(t, r[name] / 1e3, label=label)
    ax[0].set_ylabel("power [kW]")
    ax[0].legend(fontsize=8)
    ax[0].set_title(f"loader_lift, 50 kN lifted 0.3 m and lowered: cycle efficiency {r['energy.eta_cycle'][-1]:.3f}")
    for name in ["energy.P_loss", "drive.P_copper", "drive.P_iron", "drive.P_inverter", "pump.P_loss"]:
        ax[1].plot(t, r[name] / 1e3, label=name)
    ax[1].set_ylabel("loss [kW]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "loader_power.png", dpi=110)

    t_end = 1800.0
    r = fmpy.simulate_fmu(FMU, stop_time=t_end, output_interval=0.05, input=cycle_inputs(t_end, 0.05),
                          output=["thermal.T", "energy.P_loss", "thermal.P_rejected"])
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(r["time"] / 60, r["thermal.T"] - 273.15)
    ax.set_xlabel("time [min]")
    ax.set_ylabel("oil temperature [C]")
    mean_loss = np.mean(r["energy.P_loss"])
    ax.set_title(f"loader_lift, repeated 8.5 s cycles: mean loss {mean_loss:.0f} W")
    fig.tight_layout()
    fig.savefig(out / "loader_temperature.png", dpi=110)
    print(f"mean loss {mean_loss:.1f} W, T after {t_end / 60:.0f} min {r['thermal.T'][-1] - 273.15:.2f} C")


if __name__ == "__main__":
    main()
