# ruff: noqa: E501  (markdown and notebook code cells are content, not wrapped)
"""Build (and execute) the course notebook 08 · run-up and order tracking.

    python tools/make_notebook_08.py              # build, execute, strip, write
    python tools/make_notebook_08.py --no-execute # build only (no outputs)

Same recipe as tools/make_notebooks.py (whose helpers it imports): the notebook calls the
public API of rotorlab only; after execution the widget state is removed and every output
is cleared except those of the ``# NBVAL_CHECK_OUTPUT`` cells (rounded, deterministic text:
the simulations are deterministic). Check with

    python -m pytest --nbval-lax --nbval-current-env notebooks/08_runup_order_tracking.ipynb \
        -p no:cacheprovider
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_notebooks import build, checked, code, md  # noqa: E402

NAME = "08_runup_order_tracking.ipynb"

RUNUP = [
    md(r"""
# 08 · Run-up and order tracking

A machine that speeds up sweeps every vibration locked to its shaft through the
frequency axis. Where such a line crosses a natural frequency the structure answers loudly;
where it crosses nothing it passes quietly. Recording the run-up and analysing it against
speed is how the thesis behind rotorlab (*Modelling and Analysis of Rotor-Ball Bearing
Systems*, ITU 2010, §3.2.2, §5.3, §6.3) compares its model with its rig: Campbell diagrams of
a housing accelerometer, simulated (Figs. 6.11, 6.13) and measured (Figs. 6.10, 6.12), with 30 g
and 66 g of unbalance in the disc, and an outer-race defect at 1180 rpm (Fig. 6.14).

This notebook simulates that run-up with rotorlab's nonlinear rotor–bearing model and
analyses the record two ways: with a fixed-rate short-time spectrum (the STFT Campbell
diagram) and with **computed order tracking**, resampling at constant increments of shaft
angle.

**Learning goals.** After this notebook you can

1. say what the Craig–Bampton reduction of the rotor keeps and why the bearings stay
   nonlinear;
2. read an STFT Campbell diagram: order lines through the origin, natural frequencies as
   horizontal lines (split by gyroscopic effects), resonances where they cross;
3. explain why a fixed-rate spectrum of a run-up smears an order over the band it sweeps, and
   how resampling in shaft angle removes that;
4. read an order map and an order cut, and check where the response is linear in the
   unbalance;
5. find an outer-race defect at the BPFO order.

Units: SI inside (m, s, rad/s, m/s²); the figures show rpm, Hz and dB re 1 m/s².
"""),
    code(r"""
import math
import time

import numpy as np

import rotorlab as rl
from rotorlab.examples import RIG_FITTED, rig_unbalance, thesis_rig, thesis_rig_for_simulation
from rotorlab.plotting import order_cut_figure, order_map_figure, runup_spectra_figure, stft_campbell_figure
from rotorlab.signal import order_spectrum, runup_analysis, spectrum
from rotorlab.sim import Spall, runup, simulate_rotor

B6206 = rl.bearing("6206")
FS = 5000.0                       # Hz: enough for 400 Hz of Campbell diagram and order 20 at 1200 rpm
PROFILE = runup(0.0, rl.rpm(1200), 10.0)   # 0 → 1200 rpm in 10 s, linear in time (rad/s)
"""),
    md(r"""
## 1 The model

### 1.1 The rotor, reduced (Craig–Bampton)

`thesis_rig_for_simulation()` is the thesis rig: a Ø30 mm shaft with the 250 mm disc overhung
beyond bearing B, two 6206 ball bearings in SNL 206 housings (a mass on anisotropic springs
each), the pulley at the other end and a vertical belt spring. The finite-element shaft has
a few dozen degrees of freedom; integrating all of them with the stiff Hertz contacts would be
slow. The simulation therefore reduces the rotor *without its ball bearings* by
**Craig–Bampton component-mode synthesis** (Craig & Bampton 1968; the thesis's ADAMS model
uses the same CMS idea, §2.1.2.1):

* the **boundary** degrees of freedom, the shaft translations $u_x, u_y$ at the two bearings,
  stay physical: the contact forces act on them, however nonlinear;
* the **interior** is represented by the *static constraint modes* (the shaft's deflection
  when one boundary coordinate moves by one and the others are held) plus the
  *fixed-interface normal modes* (bearings held) below a cut-off frequency (1500 Hz here, far
  above the 400 Hz analysed).

Mass, stiffness, damping and the gyroscopic matrix are projected on that basis. Static
condensation is exact for slow motion; the kept modes make it accurate up to the cut-off.

### 1.2 The bearings, nonlinear

Each 6206 is modelled ball by ball: 9 Hertz contacts $F = K\delta^{3/2}$ that act only in
compression, the C3 diametral clearance of 40 µm, contact damping, balls carried round at the
cage speed. The stiffness of the bearing therefore changes with the load, with the position
of the balls (the varying-compliance excitation at the ball-pass rate, notebook 07) and
whenever a ball loses contact. The housings sit on springs under the outer rings, so the
housing accelerometer hears the bearing forces through them, as on the rig.
"""),
    checked(r"""
rotor, housings, nodes = thesis_rig_for_simulation()
print("nodes:", nodes)
probe = simulate_rotor(rotor, runup(0.0, rl.rpm(300), 0.2), fs=FS, housings=housings)
red = probe.reduced
print(f"free DOFs of the FE rotor: {red.T.shape[0]}, kept by Craig–Bampton: {red.T.shape[1]} "
      f"(4 at the bearings + {red.T.shape[1] - 4} fixed-interface modes up to {red.cutoff_hz:.0f} Hz)")
"""),
    md(r"""
The first call of `simulate_rotor` in a fresh machine compiles its numba kernel (about 10 s);
numba caches it, so later calls, in this notebook and in other processes, start at once.

### 1.3 The linear model for the overlays

The Campbell diagram of the *linearised* rig (bearings replaced by their tangent stiffness at
the static load, same housings, pulley and belt: `thesis_rig("improved", **RIG_FITTED)`) gives the natural
frequencies against speed that we draw over the simulated diagram (dashed). The thesis
does the same (§6.2.3, Fig. 6.8).
"""),
    checked(r"""
linear, _, _ = thesis_rig("improved", **RIG_FITTED)
speeds = np.linspace(0.0, rl.rpm(1200), 25)
cb = rl.campbell(linear, speeds, n_modes=6)
for k in range(4):
    print(f"mode {k}: {cb.frequencies_hz[0, k]:6.1f} Hz at 0 rpm → {cb.frequencies_hz[-1, k]:6.1f} Hz "
          f"at 1200 rpm ({cb.whirl[-1, k]})")
f = rl.bearing_frequencies(B6206, rl.rpm(1200))
print(f"BPFO order {f.orders.bpfo:.3f} (thesis: 3.55 computed, 3.58 measured); BPFO at 1200 rpm {f.bpfo:.1f} Hz")
"""),
    md(r"""
These are the frequencies of the updated model: the housing, belt and bushing stiffnesses
`RIG_FITTED` that `rl.examples.fit_thesis_rig()` finds against the measured 27.21 / 31.35 /
169.27 / 174.48 Hz (Table 6.1; notebook 06), the same as the simulated rig. The second
bending pair splits with speed (gyroscopic effect of the overhung disc); the first hardly
moves, as the thesis observes.

## 2 The run-up: 30 g and 66 g

The thesis ran its rig up with 30 g and with 66 g in a hole on the 100 mm radius of the disc
(§6.3.1.1). `rig_unbalance(mass, nodes)` gives the (node, m·r, phase) of that mass. We
simulate 0 → 1200 rpm in 10 s at 5 kHz for both, and the 30 g case once more with a spall in
bearing B's outer race (§5).
"""),
    code(r"""
def simulate(mass, defect=False):
    defects = {nodes["bearing_b"]: [Spall("outer", 1.0e-3, 10e-6, angle=1.5 * math.pi)]} if defect else None
    return simulate_rotor(rotor, PROFILE, fs=FS, unbalance=[rig_unbalance(mass, nodes)],
                          housings=housings, defects=defects)


t0 = time.perf_counter()
sims = {"30 g": simulate(0.030), "66 g": simulate(0.066), "30 g + spall": simulate(0.030, defect=True)}
print(f"three 10 s run-ups simulated in {time.perf_counter() - t0:.1f} s")
runs = {name: runup_analysis(s, bearing=B6206, label=name, natural_frequencies=cb) for name, s in sims.items()}
"""),
    md(r"""
`runup_analysis` reads one housing accelerometer (default: housing B, on top, vertical, as in
the thesis) and returns everything below: the STFT Campbell diagram, the order map, the order
cuts for 1×, 2× and BPFO, the fixed-rate and the order spectrum of the record, and the lines to
draw over them.

## 3 The STFT Campbell diagram

The record is cut into overlapping segments of `nperseg` samples (2048 = 0.41 s, 2.4 Hz
bins); each segment's spectrum becomes one column, placed at the shaft speed of its centre.
Shaft orders are **radial lines** f = k·rpm/60 through the origin; natural frequencies are
(nearly) **horizontal** lines; the response is strong where the two cross.
"""),
    code(r"""
stft_campbell_figure(runs["30 g"]).show()
"""),
    md(r"""
Compare with the thesis's Figs. 6.10 (measured) and 6.11 (simulated), 30 g to 1200 rpm:

* the **1×** line is there from the start and grows steeply with speed: the unbalance force
  grows as Ω², and an accelerometer reads ω² × the displacement;
* the **first bending modes** (the dashed lines near 27 and 31 Hz here) light up where the
  low orders cross them, as the thesis notes ("the first bending modes are dominant at lower
  rotational speeds" in the simulation);
* the **second bending pair** (dashed, 155–190 Hz) splits with speed, and the higher orders
  (7×, 8×, 9×, …) crossing it give the strongest spots above 1000 rpm;
* the **BPFO order** (red) carries the varying-compliance excitation of the healthy bearings,
  weak as in the thesis ("not very significant as the bearings used can be considered defect
  free");
* the **11× line** of the measured diagrams, the AC motor through the ≈ 11 : 1 belt, is not in
  these runs (nor in the thesis's simulation); `simulate_rotor(..., motor=rig_motor())` adds
  it as an order force along the belt (the app's "motor order" box).

The 66 g diagram (thesis Figs. 6.12, 6.13: the caption of 6.13 says 30 g, it is the 66 g case)
is brighter everywhere, most at 1× and 2×:
"""),
    code(r"""
stft_campbell_figure(runs["66 g"], top_db=float(runs["30 g"].stft.db().max())).show()
"""),
    md(r"""
(The same colour scale as the 30 g figure, as in the thesis: "the range of the colour
spectrum is the same in all the figures".)

## 4 Why a fixed-rate spectrum smears, and how order tracking removes it

A line locked to the shaft, $A\sin(k\,\theta(t))$, has the instantaneous frequency
$k\,\Omega(t)/2\pi$. In a run-up that frequency **sweeps**: during the 0.41 s of one STFT
segment the 1× line moves by 0.8 Hz, the BPFO line by 2.9 Hz, the 9× line by 7 Hz, several
bins. A spectrum of the whole record spreads it over the entire band it swept. By stationary
phase, a line of amplitude $A$ sweeping at $\dot f$ Hz/s under a Hann window of length $T$
reads only about $2A/(T\sqrt{\dot f})$ (thesis §3.2.2: "the power of the components becomes
spread over several lines").

**Computed order tracking** (Potter 1990; Fyfe & Munck 1997) samples the record at constant
increments of *shaft angle*, $\theta_j = j\cdot 2\pi/N$: the times when the shaft passes those
angles are found from $\theta(t)$ and the signal is interpolated there (after anti-alias
filtering: `rotorlab.signal.resample_angle`). In the angle domain $A\sin(k\theta)$ is a pure
sinusoid of $k$ cycles per revolution, whatever the speed: its spectrum against **order**
is one sharp line of height $A$. Resonances go the other way: fixed in Hz, they smear across
orders.

A synthetic check first: a line of 1 m/s² at order 1 and one of 0.3 m/s² at the BPFO order on
the same 0 → 1200 rpm ramp.
"""),
    checked(r"""
t = np.arange(int(FS * 10.0) + 1) / FS
theta = PROFILE.angle(t)                     # rad, exact for the linear ramp
x = 1.0 * np.sin(theta) + 0.3 * np.sin(f.orders.bpfo * theta)
turning = PROFILE.speed(t) >= rl.rpm(100)    # order analysis from 100 rpm, as the thesis's analyser
fixed = spectrum(x[turning], FS)
orders = order_spectrum(x[turning], FS, theta[turning], samples_per_rev=64, max_order=20)
span, sweep = 10.0 - t[turning][0], 2.0   # s analysed, Hz/s swept by 1× (20 Hz in 10 s)
print(f"fixed-rate spectrum, highest peak: {fixed.amplitude.max():.3f} m/s² "
      f"(stationary phase: 2/(T·√ḟ) = {2 / (span * math.sqrt(sweep)):.3f})")
for k, a in ((1.0, 1.0), (f.orders.bpfo, 0.3)):
    i = np.argmin(np.abs(orders.orders - k))
    print(f"order spectrum at order {k:.3f}: {orders.amplitude[i]:.3f} m/s² (put in: {a})")
"""),
    md(r"""
The same on the simulated record: left, the fixed-rate spectrum with the bands that 1×, 2× and
BPFO swept (red bars); right, the order spectrum of the same samples, with sharp lines at the
orders.
"""),
    code(r"""
runup_spectra_figure(runs["30 g"]).show()
"""),
    md(r"""
## 5 The order map and the order cuts

The order map is the order spectrum of blocks of 8 revolutions (order resolution 1/8), with
75 % overlap, against the blocks' mean speed: the analyser's "order diagram" of thesis §5.3
(Fig. 5.15). Orders are horizontal lines here; the natural frequencies, fixed in Hz, become
hyperbolae order = 60·f/rpm (dashed), the "paraboloid curves" of the thesis.
"""),
    code(r"""
order_map_figure(runs["30 g"]).show()
order_cut_figure(runs["30 g"]).show()
"""),
    md(r"""
### 5.1 Where is the system linear?

With a linear rotor the 1× response is proportional to the unbalance: 66 g should give
66/30 = 2.2 times the 1× of 30 g at every speed. The order cuts let us check that speed by speed.
"""),
    checked(r"""
c30, c66 = runs["30 g"].cuts["1×"], runs["66 g"].cuts["1×"]
ratio = c66.amplitude / c30.amplitude
rpm_t = rl.to_rpm(sims["66 g"].speed)
for lo, hi in ((200, 500), (500, 800), (800, 1000), (1000, 1200)):
    band = (c30.rpm >= lo) & (c30.rpm < hi)
    fa = {m: np.hypot(*sims[m].bearing_forces[0][:, (rpm_t >= lo) & (rpm_t < hi)]).min() for m in ("30 g", "66 g")}
    print(f"{lo:5d}–{hi:4d} rpm: 1× (66 g)/(30 g) = {np.median(ratio[band]):.1f} (linear: {66 / 30:.1f}); "
          f"least bearing-A force {fa['30 g'] // 10 * 10:.0f} N (30 g), {fa['66 g'] // 10 * 10:.0f} N (66 g)")
"""),
    md(r"""
The ratio stays at 2.1–2.2, the linear 66/30: the rotor answers the unbalance force
($m r \Omega^2$: 30 g × 0.1 m × (126 rad/s)² = 47 N at 1200 rpm) nearly linearly. The printed
least force on bearing A tells that this is not because every contact stays closed: in this
rig the overhung disc on one side and the pulley with the belt's pull on the other nearly
balance about bearing B, so A carries only about 14 N at rest, and under the rotating
unbalance its journal leaves the balls for part of every turn. A carries so little of the
rotor (B, the belt and the housings hold it) that its clearance barely shows in the 1×
response; it shows as broadband rattle in the housing spectra. The order cut is where to
look for a departure from linear: with a heavier unbalance or a bearing that carries load
the ratio would drift. (The thesis stopped its 66 g run at 1000 rpm "for safety issues".)

## 6 The outer-race defect at BPFO

A spall 1 mm long and 10 µm deep at the bottom of bearing B's outer race (the middle of its
load zone: as in notebook 07, the thesis sizes none) is struck by every ball that passes: at
BPFO = 3.545 × the shaft speed. In the order map it is a horizontal line at order 3.545 with
its harmonics; in the Campbell diagram a radial line. The thesis compares its defective
bearing at 1180 rpm (Fig. 6.14: BPFO with sidebands).
"""),
    checked(r"""
healthy, damaged = runs["30 g"].cuts["BPFO"], runs["30 g + spall"].cuts["BPFO"]
fast = healthy.rpm > 600
gain = np.median(damaged.amplitude[fast] / healthy.amplitude[fast])
print(f"BPFO order cut above 600 rpm, with the spall / without: {gain:.0f}× (median)")
print("damaged is louder at BPFO in every block above 600 rpm:", bool(np.all(damaged.amplitude[fast] > healthy.amplitude[fast])))
"""),
    code(r"""
order_map_figure(runs["30 g + spall"]).show()
"""),
    md(r"""
## 7 Exercises

**Exercise 1: segment length.** Analyse the 30 g run with `nperseg=512` and `nperseg=8192`.
What happens to the order lines and to the horizontal natural-frequency lines? Which
segment length would you pick to see the splitting of the second bending pair, and why does a
slower run-up let you use a longer one?

<details><summary>Solution</summary>

```python
for n in (512, 8192):
    stft_campbell_figure(runup_analysis(sims["30 g"], bearing=B6206, nperseg=n, natural_frequencies=cb)).show()
```

512 samples (0.1 s, 9.8 Hz bins) follow the sweep but blur lines closer than about 20 Hz: the
second bending pair, 8 Hz apart at standstill in this model, merges at low speed. 8192
samples (1.6 s, 0.6 Hz bins) resolve it at every speed, but the 9× line sweeps 29 Hz in 1.6 s and smears over 48 bins. To see
the splitting you want bins a few Hz wide *and* a sweep within a segment below one bin, i.e.
a run-up slow enough that $k\,\dot f\,T_{seg} < 1/T_{seg}$.

</details>

**Exercise 2: linear or not?** Repeat §5.1 with the sensor on housing A (`sensor=("A",
"vertical")`). Is the range of linearity the same? Should it be, if it is set by the
bearings and not by the sensor?

<details><summary>Solution</summary>

```python
a30 = runup_analysis(sims["30 g"], bearing=B6206, sensor=("A", "vertical")).cuts["1×"]
a66 = runup_analysis(sims["66 g"], bearing=B6206, sensor=("A", "vertical")).cuts["1×"]
print(np.round(a66.amplitude / a30.amplitude, 1))
```

Not the same. On housing A the ratio scatters at low speed (about 3.8 below 500 rpm, 1.5 up
to 800 rpm) and settles at 2.2 above; on housing B it is 2.1–2.2 throughout. The 1× at A is
weak, and bearing A, which carries only about 14 N, rattles in its clearance under the
rotating load: content that does not scale with the unbalance, and that the sensor on A hears
first. How linear a run-up looks depends on where the sensor sits, because the nonlinearity
sits in one bearing.

</details>

**Exercise 3: smearing by hand.** By the stationary-phase estimate of §4, how low does the
fixed-rate spectrum of the whole 10 s record read the BPFO line of amplitude 0.3 m/s², and
the 9× line of amplitude 0.3 m/s²? Check with `spectrum` on a synthetic signal.

<details><summary>Solution</summary>

BPFO sweeps at 3.545 × 2 = 7.09 Hz/s: 2·0.3/(9.17·√7.09) = 0.025 m/s², twelve times low. 9×
sweeps at 18 Hz/s: 2·0.3/(9.17·√18) = 0.015 m/s², twenty times low. Order tracking reads
both at 0.3.

</details>

**Exercise 4: a faster run-up.** Simulate the 30 g run-up in 2 s. How many revolutions does
the shaft make above 100 rpm, what order resolution is left with blocks of 8 revolutions, and
what happens to the 1× peak at the first bending mode?

<details><summary>Solution</summary>

A linear ramp to 20 Hz in 2 s turns 20 revolutions (10 s: 100). With 8-revolution blocks and 75 %
overlap that is only about 7 blocks; the order resolution stays 1/8 but the speed resolution
is coarse. The resonance is crossed in a fraction of a second: the peak is lower and shifted
to a higher speed (the response lags the sweep), the classic error of a fast run-up.

</details>
"""),
    md(r"""
## 8 Explore: the run-up app

Choose the unbalance (30 g or 66 g), the top speed (the thesis ran 66 g to 1000 rpm), the
run-up time and the outer-race spall, and press **Run**; a 10 s run-up takes one or two
seconds. Then change the sensor and the STFT segment: they re-analyse the last run at once.
"""),
    code(r"""
from rotorlab.ui import RunupApp

RunupApp().widget
"""),
]


def main(argv=None):
    return build({NAME: RUNUP}, __doc__, argv)


if __name__ == "__main__":
    sys.exit(main())
