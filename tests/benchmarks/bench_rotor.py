"""The rig run-up (issue 5, §9): the thesis rig's rotor, reduced by Craig–Bampton, on its
two nonlinear 6206 bearings in their housings, 0 → 1200 rpm in 10 s with 66 g of unbalance
and an outer-race spall, sampled at 5 kHz, against real time (target: faster, i.e. under
10 s on one core)."""

from __future__ import annotations

from _harness import row, timeit_best

import rotorlab as rl
from rotorlab import rig
from rotorlab.sim import Spall, runup, simulate_rotor

DURATION = 10.0
FS = 5000.0


def main(quick: bool = False) -> list[dict]:
    rotor, nodes = rig.thesis_rig_for_simulation()
    kwargs = dict(fs=FS, unbalance=[rig.rig_unbalance(0.066, nodes)],
                  defects={nodes["bearing_b"]: [Spall("outer", 1.5e-3, 20e-6)]})
    simulate_rotor(rotor, runup(0.0, rl.rpm(1200.0), 0.05), **kwargs)  # compile / cache
    profile = runup(0.0, rl.rpm(1200.0), DURATION)
    best = timeit_best(lambda: simulate_rotor(rotor, profile, **kwargs), repeat=1 if quick else 3)
    sim = simulate_rotor(rotor, runup(0.0, rl.rpm(1200.0), 0.1), **kwargs)
    n = sim.reduced.K.shape[0]
    return [
        row("simulate_rotor: rig run-up 0→1200 rpm, 10 s at 5 kHz, 66 g + outer spall", best,
            "real time (10 s)", DURATION, "ratio < 1", best < DURATION),
        row(f"(reduced rotor: {n} coordinates, {sim.substeps} RK4 substeps per sample)", best,
            "(information)", None, "(information)", True),
    ]


if __name__ == "__main__":
    from _harness import run_standalone

    run_standalone(main)
