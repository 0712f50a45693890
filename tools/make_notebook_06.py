# ruff: noqa: E501  (markdown and notebook code cells are content, not wrapped)
"""Build (and execute) the course notebook 06 on the support models of the thesis rig.

    python tools/make_notebook_06.py              # build, execute, strip, write
    python tools/make_notebook_06.py --no-execute # build only (no outputs)

It reuses the helpers of tools/make_notebooks.py (cells, execution without widget state,
stripping of every output except the ``# NBVAL_CHECK_OUTPUT`` cells). Check with

    python -m pytest --nbval-lax --nbval-current-env notebooks/06_support_models.ipynb \
        -p no:cacheprovider
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_notebooks import build, checked, code, md  # noqa: E402

NAME = "06_support_models.ipynb"

SUPPORTS = [
    md(r"""
# 06 · Support models: joints, ball bearings, housings

How a rotor is held decides its natural frequencies as much as the shaft does. The thesis behind
rotorlab (*Modelling and Analysis of Rotor-Ball Bearing Systems*, ITU 2010, §4.2 and ch. 6)
models its test rig four times, each time with a more honest support: cylindrical joints,
spherical joints, linearised ball bearings, and finally ball bearings on flexible housings with
the pulley and the belt. Each model is compared with the frequencies measured by impact tests
(thesis Tables 4.9, 4.10 and 6.1). This notebook rebuilds the four models with rotorlab, explains
why they come out in the order they do, and then *updates* the last one: it fits its four
uncertain stiffnesses to the measurements by least squares.

**Learning goals.** After this notebook you can

1. say why a cylindrical joint gives higher bending frequencies than a spherical joint, and a
   spherical joint higher ones than a Hertz-linearised ball bearing;
2. explain why a ball bearing with clearance, loaded by gravity, is stiffer vertically than
   horizontally, and what that does to the horizontal and vertical bending modes;
3. list the assumptions a model of a real rig rests on, and tell a calibrated dimension from a
   measured one;
4. set up model updating as least squares on relative frequency errors in log space, within
   physical bounds, and read its residuals, its sensitivities and the parameters that end on a
   bound;
5. read the rig's Campbell diagram: which modes move with speed and which do not.

Units: SI inside rotorlab (N/m, N·m/rad, rad/s); this notebook prints Hz, rpm and N/m.
"""),
    code(r"""
import numpy as np

import rotorlab as rl
from rotorlab import examples
from rotorlab.plotting import campbell_figure, mark_torsion, mode_shape_figure, support_models_figure
"""),
    md(r"""
## 1 Theory

### 1.1 Constraints only ever raise natural frequencies

A natural frequency is a stationary value of the Rayleigh quotient
$\omega^2 = \mathbf u^T\mathbf K\mathbf u / \mathbf u^T\mathbf M\mathbf u$, and the $k$-th one is
the min–max of that quotient over $k$-dimensional subspaces of the admissible motions. Two rules
follow (Courant–Fischer; Friswell et al., *Dynamics of Rotating Machines*, §2):

* **a constraint can only raise every frequency**: it takes motions away from the competition,
  so each min–max is taken over fewer candidates;
* **a stiffer spring can only raise every frequency**: it adds a positive semi-definite term to
  $\mathbf K$, at the same $\mathbf M$.

The four support models are a ladder down these rules:

| support model | at each bearing | what it leaves free |
|---|---|---|
| cylindrical joint | $u_x = u_y = 0$, $\theta_x = \theta_y = 0$ (clamped) | nothing lateral |
| spherical joint | $u_x = u_y = 0$ | the tilts $\theta_x, \theta_y$ |
| ball bearing | springs $k_{xx}, k_{yy}$ from Hertz contact, and a tilt ("bushing") spring $k_\theta$ | the translations, against finite springs |
| improved | the ball bearing in series with a housing (mass 1.4 kg on $k_x$, $k_y$), the pulley's mass and inertia, a belt spring | the housings move too; the pulley loads the shaft end |

A spherical joint is a cylindrical joint with the tilt constraint removed, and a ball bearing
is a spherical joint whose infinite translational stiffness became finite. So every bending
frequency must fall from one model to the next. For the improved model the second rule runs
against the first. The housing in series softens the support, but the pulley adds mass and the
belt adds a spring, so the improved model is not bound to be below the ball-bearing one.

The **torsional** mode lives in a separate model (twist of the shaft, discs' polar inertia). No
lateral support touches it. In the primitive models the drive is clamped at the pulley; in the
improved model the belt holds it, a spring $k_\text{belt}\,r_\text{pulley}^2$ against twist.

### 1.2 A ball bearing under gravity: the load zone

A ball bearing with diametral clearance $P_d$ carries a radial load $F_r$ on the balls near
the load direction only. The ring moves by $\delta_r$, ball $j$ at angle $\psi_j$ from the load is
squeezed by $\delta_j = \delta_r\cos\psi_j - P_d/2$, and only balls with $\delta_j > 0$ carry load,
$Q_j = K\delta_j^{3/2}$ (notebook 03; Harris & Kotzalas ch. 7). The tangent stiffness of each
loaded ball is $dQ_j/d\delta_j = \tfrac32 K\delta_j^{1/2}$, and the ring's stiffness is the sum
over the load zone:

$$k_{\parallel} = \sum_{\delta_j > 0} \tfrac32 K\delta_j^{1/2}\cos^2\psi_j, \qquad
  k_{\perp} = \sum_{\delta_j > 0} \tfrac32 K\delta_j^{1/2}\sin^2\psi_j .$$

With clearance the load zone is narrow (a few balls around $\psi = 0$), where
$\cos^2\psi \approx 1$ and $\sin^2\psi \approx 0$. So the bearing is several times stiffer along
the load (vertical, under the weight of the rotor) than across it (horizontal). The rig's
horizontal bending modes therefore lie below the vertical ones even without housings. The thesis
(§4.2) notes this, and adds that the housings' different stiffness in the two directions matters
more. Both effects are in the improved model.

### 1.3 Model updating

Some parameters of the improved model cannot be read off a drawing: the housing stiffnesses
(the thesis estimated them from the low-frequency receptance of each housing, §5.2), the belt
spring ("determined after some numerical trials", §6.1), and the tilt stiffness of the bearing
"bushing". Call them $\mathbf p$. Model updating picks $\mathbf p$ so that the model's
frequencies $f_i(\mathbf p)$ match the measured $\tilde f_i$:

$$\min_{\mathbf q}\; \sum_i r_i^2, \qquad r_i = \frac{f_i(e^{\mathbf q})}{\tilde f_i} - 1,
  \qquad \ln p_j^\text{low} \le q_j \le \ln p_j^\text{high} .$$

* **Relative residuals** weigh a 1 % miss at 27 Hz like a 1 % miss at 170 Hz.
* **Log space** ($\mathbf q = \ln\mathbf p$): stiffnesses span decades, and a step in $q$ is a
  percentage change of $p$, the same for every parameter.
* **Bounds** keep the answer physical (no housing stiffer than a concrete block, no belt
  stiffer than a steel strap). A parameter that ends on a bound is not identified. The
  frequencies no longer feel it there, and the data only say "at least this stiff".
* **Sensitivities** $S_{ij} = \partial\ln f_i/\partial\ln p_j$: a 1 % change of $p_j$ moves
  $f_i$ by $S_{ij}$ %. A column of zeros is a parameter the measurements cannot see. Two
  parallel columns are two parameters they cannot tell apart.

Five frequencies and four parameters leave one degree of freedom. A perfect fit is not expected,
and it would not prove the model right.
"""),
    md(r"""
## 2 The rig and its assumptions

The thesis gives the bearing (6206, C3 clearance 40 µm, Tables 4.1 and 4.6), the shaft diameters
(Ø30 mm, a Ø35 mm shoulder), the disc's holes (12 × Ø12 mm on a 100 mm radius) and the pulley
(Ø300 mm). The shaft length, the bearing span, the disc and the pulley's mass are only in its
missing figures. `rotorlab.examples` chooses them and writes them down in `RIG_DIMENSIONS`:
"""),
    checked(r"""
for name, value in examples.RIG_DIMENSIONS.items():
    print(f"{name:22s} {value:g}")
"""),
    md(r"""
| assumption | value | why |
|---|---|---|
| `lead`: pulley end to bearing A | 60 mm | the pulley's overhang sets the 2nd horizontal bending mode; a longer one (a 3.5 kg pulley 100 mm out) kept that mode 4 % low whatever the stiffnesses |
| `span`: bearing A to bearing B | 100 mm | with `overhang` and `disc_width`, chosen so that the cylindrical- and spherical-joint models land within 3 % of the thesis's own (Table 4.9) |
| `overhang`: bearing B to the disc | 234.3 mm | the same calibration |
| `rabbet`: the Ø35 mm shoulder beside bearing A | 20 mm | a typical locating shoulder; it barely matters |
| `disc_diameter` | 250 mm | the smallest disc that holds the 12 holes of Ø12 mm on a 100 mm radius with a rim |
| `disc_width` | 56.6 mm | the Table 4.9 calibration, with span and overhang |
| `hole_radius` | 100 mm | thesis text (unbalance holes) |
| `pulley_mass`, `pulley_polar_inertia` | 2.0 kg, 0.015 kg·m² | a light-alloy V-belt pulley Ø300 mm, radius of gyration 87 mm |
| `housing_mass` | 1.4 kg | an SKF SNL 206 above its bolts |
| `belt_pull` | 300 N, down | two strands at 150 N static tension, usual for one V-belt this size (the thesis sets the tension but gives no value). Without a pull the overhung disc levers the pulley end up against the belt spring, and bearing A floats in its clearance, unloaded |

Three of these (span, overhang, disc width) are **calibrated**, not measured: they were tuned so
that the primitive models reproduce the thesis's primitive models. Agreement of those models
with the thesis's is therefore no test of rotorlab. The test is what follows from them: the
ball-bearing and improved models, which use no further tuning until §4.
"""),
    md(r"""
## 3 Four support models against the measurements

The five modes of each model (`examples.thesis_rig_frequencies`), beside the thesis's own
predictions of the same models and the measurements (Table 6.1). The improved model is
evaluated at its starting guess `RIG_PARAMETERS` here; §4 updates it.
"""),
    checked(r"""
measured = np.array(examples.THESIS_FREQUENCIES["measured"])
models = {v: examples.thesis_rig_frequencies(v) for v in examples.RIG_VARIANTS}
print(f"{'':24s}" + "".join(f"{m:>15s}" for m in examples.THESIS_MODES))
print(f"{'measured (Table 6.1)':24s}" + "".join(f"{f:15.2f}" for f in measured))
for variant, f in models.items():
    thesis = np.array(examples.THESIS_FREQUENCIES[variant])
    print(f"{variant + ', rotorlab':24s}" + "".join(f"{x:15.2f}" for x in f))
    print(f"{variant + ', thesis':24s}" + "".join(f"{x:15.2f}" for x in thesis))
    print(f"{'  error rotorlab (%)':24s}" + "".join(f"{x:15.1f}" for x in 100 * (f / measured - 1)))
"""),
    md(r"""
The ladder of §1.1 is there. Every bending mode falls from cylindrical to spherical to ball
bearings, in rotorlab and in the thesis alike. The primitive models are 12–57 % too stiff on the
bending modes: a real bearing is neither a clamp nor a pin. Rotorlab's ball-bearing model
already shows a horizontal/vertical split (26.4 against 32.8 Hz), which is the load zone of §1.2.
It is *softer* horizontally than the thesis's model: with C3 clearance few balls carry the
load, and the horizontal stiffness is small. The torsional mode (48.87 Hz) is the same in the
three models without belt, as it must be. It is 9 % above the measurement because the drive is
clamped at the pulley, 60 mm from bearing A (an assumption of §2).

The improved model at its starting guess is *worse* than the ball-bearing one. Its torsion is
at half the measured frequency, because the belt guessed at 2·10<sup>5</sup> N/m holds the
pulley's inertia far too softly. Guessed parameters are what model updating is for. The thesis
lists the measured column twice with small differences (Table 4.9: 45.21, 169.73 and 174.75 Hz
for the last three modes); Table 6.1 is used throughout.

The same table as a figure: hover over a bar for the numbers. Hatched bars are the thesis's own
models.
"""),
    code(r"""
support_models_figure(models, selected="ball-bearing").show()
"""),
    md(r"""
### 3.1 The load zone in numbers

The static solution of the ball-bearing rig gives each bearing its load, and the cage-averaged
tangent stiffness at that load:
"""),
    checked(r"""
rotor_bb, _, nodes = examples.thesis_rig("ball-bearing")
for s in rotor_bb.supports:
    k = s.stiffness
    print(f"bearing at node {s.node:2d}: load F_y = {s.load[1]:7.1f} N   "
          f"k_xx = {k[0, 0]:.2e} N/m   k_yy = {k[1, 1]:.2e} N/m   k_yy/k_xx = {k[1, 1] / k[0, 0]:.1f}")
"""),
    md(r"""
The disc hangs 234 mm beyond bearing B, so the shaft levers bearing A *upwards* (+500 N) and
presses bearing B down (−731 N). In both bearings the stiffness along the load, vertical, is four
to five times the horizontal one. That is what splits the horizontal and vertical bending modes.
"""),
    md(r"""
## 4 Updating the improved model

`examples.fit_thesis_rig()` fits the four parameters (`RIG_PARAMETERS` as the start, `RIG_BOUNDS`
as the bounds) to the measured frequencies with `scipy.optimize.least_squares` in log space, as
in §1.3 (`rotorlab.linear.updating.update_model`). It takes a few seconds:
"""),
    checked(r"""
fit = examples.fit_thesis_rig()
print("converged:", fit.success)
# one significant digit here, so that the checked output does not hang on the last digits
# of an optimiser's path; the full numbers are in the next cell
for name, value in fit.parameters.items():
    low, high = examples.RIG_BOUNDS[name]
    mark = "   <- on a bound" if name in fit.at_bound else ""
    print(f"{name:16s} start {fit.initial[name]:6.0e}  fitted {value:6.0e}  bounds [{low:.0e}, {high:.0e}]{mark}")
thesis_err = 100 * (np.array(examples.THESIS_FREQUENCIES["improved"]) / measured - 1)
print(f"all five modes within 1.5 %: {bool(np.all(np.abs(fit.errors_percent) < 1.5))}; "
      f"the thesis's improved model: worst {np.abs(thesis_err).max():.1f} %")
"""),
    code(r"""
print(f"{'mode':15s} {'measured':>9s} {'fitted':>8s} {'residual':>9s}")
for m, fm, ff, e in zip(examples.THESIS_MODES, fit.measured_hz, fit.frequencies_hz, fit.errors_percent):
    print(f"{m:15s} {fm:9.2f} {ff:8.2f} {e:8.2f} %")
print({name: float(f"{value:.3g}") for name, value in fit.parameters.items()})
"""),
    md(r"""
All five modes are now within 1.2 % of the measurements, closer than the thesis's own improved
model (4.2 % on the first horizontal mode). The belt came out stiff (≈ 4·10<sup>6</sup> N/m):
of the four parameters it is the only one the torsional mode feels, and 44.72 Hz asks for it. The vertical housing,
≈ 6·10<sup>7</sup> N/m, is of the order of the bearing's own vertical stiffness.

The horizontal housing went to its upper bound, 10<sup>9</sup> N/m. That is not a result about
the housing. In series with the bearing's horizontal stiffness (~10<sup>7</sup> N/m) a housing
of 10<sup>8</sup> or 10<sup>9</sup> N/m makes no difference, and the fit pushed it as high as it
was allowed because that helped a little. The sensitivities show it:
"""),
    code(r"""
names = list(fit.parameters)
print(f"{'∂ln f/∂ln p':15s}" + "".join(f"{n:>16s}" for n in names))
for m, row in zip(examples.THESIS_MODES, fit.sensitivity):
    print(f"{m:15s}" + "".join(f"{round(x, 2) + 0.0:16.2f}" for x in row))   # + 0.0: no "-0.00"
"""),
    md(r"""
Read a row as "1 % more of this parameter moves this mode by so many %". The `housing_kx` column
is all but zero, so the measurements cannot see it: it is not identified. `housing_ky` acts
mainly on the vertical modes, and a little on the first horizontal one: with the belt the rotor
is statically indeterminate, so a housing's sag moves load between the bearings, and a ball
bearing's horizontal stiffness follows its load. The belt acts on the torsion with 0.08. For a disc on two torsional springs in
series, the shaft $k_s$ and the belt $k_b r^2$, $\partial\ln f/\partial\ln k_b = \tfrac12\,k_s/(k_s + k_b r^2)$,
so 0.08 says the belt holds the pulley about five times stiffer in twist than the shaft does
(the pulley's small inertia aside).
The belt *lowers* the 1st horizontal mode (−0.04). That looks like it breaks the second rule of
§1.1, but it does not. The belt carries part of the rotor's weight, which unloads the bearings,
and a less loaded ball bearing is softer (§1.2). The stiffness matrix at fixed bearing
stiffness does obey the rule; the operating point moved.

## 5 Campbell diagram of the updated rig

The rig ran up to 1200 rpm in the thesis. From 0 to 1500 rpm, the four lowest lateral modes of
the updated model, with the torsional mode marked (a separate model, independent of the speed):
"""),
    checked(r"""
rotor, torsion, _ = examples.thesis_rig("improved", **examples.RIG_FITTED)  # the fit, rounded
speeds = rl.rpm(np.linspace(0.0, 1500.0, 31))
cb = rl.campbell(rotor, speeds, 4, orders=(1.0, examples.RIG_BELT_RATIO))
f_torsion = rl.linear.torsional_modes(torsion, n_modes=1).frequencies_hz[0]
print("at rest (Hz):     ", np.round(cb.frequencies_hz[0], 1).tolist())
print("at 1500 rpm (Hz): ", np.round(cb.frequencies_hz[-1], 1).tolist())
print("whirl at 1500 rpm:", list(cb.whirl[-1]))
print(f"torsion: {f_torsion:.1f} Hz at every speed")
"""),
    code(r"""
fig = campbell_figure(cb)
mark_torsion(fig, f_torsion)
fig.show()
"""),
    md(r"""
The first bending pair hardly moves: the disc barely tilts in it, so the gyroscopic moment has
little to act on. The second bending pair tilts the disc, and it splits: its forward whirl
stiffens and its backward whirl softens. The thesis's measured run-ups show the same (notebook 05
has the theory). Because the supports are anisotropic, the modes at low speed are not circular
whirls but elliptical, and the labels turn "mixed" where the ellipse is flat. The 1× line stays
below the first mode up to 1500 rpm: the rig runs subcritical, and unbalance alone excites no
resonance. The belt's order (300/27.3 ≈ 11×, the motor) crosses the first bending pair near
150 and 170 rpm and the second pair near 870 and 1020 rpm (the rings; hover for the numbers).
Those are the resonances a run-up shows.

The mode shapes at rest, first horizontal bending:
"""),
    code(r"""
at_rest = rl.modal(rotor, 0.0, n_modes=12)
mode_shape_figure(at_rest, 0).show()
"""),
    md(r"""
## 6 Exercises

**Exercise 1: the clearance.** Build the ball-bearing rig with `clearance=0.0` (a CN bearing
with no clearance: `examples.thesis_rig("ball-bearing", clearance=0.0)`) and with 80 µm. How do
the horizontal and vertical first bending modes change, and why does the horizontal one move more?

<details><summary>Solution</summary>

```python
for c in (0.0, 40e-6, 80e-6):
    rotor, _, _ = examples.thesis_rig("ball-bearing", clearance=c)
    h, v = rl.linear.updating.bending_frequencies(rl.modal(rotor, 0.0, n_modes=12))
    print(f"{c * 1e6:3.0f} µm: 1st H {h[0]:.2f} Hz, 1st V {v[0]:.2f} Hz")
```

```
  0 µm: 1st H 31.77 Hz, 1st V 33.01 Hz
 40 µm: 1st H 26.42 Hz, 1st V 32.78 Hz
 80 µm: 1st H 22.81 Hz, 1st V 32.50 Hz
```

Without clearance the load zone is wide (half the balls are loaded), so $\sin^2\psi$ is no
longer small on the loaded balls: the horizontal stiffness grows most and the two modes come
close together. With more clearance the load zone narrows to one or two balls, the horizontal
stiffness collapses, and the horizontal mode falls from 31.8 to 22.8 Hz while the vertical one
hardly moves (33.0 to 32.5 Hz).

</details>

**Exercise 2: what the measurements can see.** Refit with `housing_kx` held fixed: pass
`bounds` that pin it near 10<sup>8</sup> N/m, e.g. `dict(examples.RIG_BOUNDS, housing_kx=(0.99e8, 1.01e8))`,
and `initial=dict(examples.RIG_PARAMETERS, housing_kx=1e8)`. Does the fit get worse? What does
that say about the value 10<sup>9</sup> N/m found in §4?

<details><summary>Solution</summary>

```python
bounds = dict(examples.RIG_BOUNDS, housing_kx=(0.99e8, 1.01e8))
initial = dict(examples.RIG_PARAMETERS, housing_kx=1e8)
fit2 = examples.fit_thesis_rig(initial=initial, bounds=bounds)
print(np.round(fit2.errors_percent, 2), {k: f"{v:.2g}" for k, v in fit2.parameters.items()})
```

The fit gets only a little worse: the worst residual grows from 1.2 to about 2.0 %, on the
2nd horizontal bending mode, the one mode that still feels a housing of 10<sup>8</sup> N/m
beside the bearing's ~10<sup>7</sup> N/m. The other parameters hardly move. So the data say
"10<sup>8</sup> N/m or stiffer", weakly; 10<sup>9</sup> N/m is "rigid", not a measurement. A
receptance measurement on the housing (thesis §5.2) would be needed to pin it.

</details>

**Exercise 3: a prediction instead of a fit.** Fit the four parameters to the four bending
modes only, by giving the torsion a weight of zero: call
`rl.linear.update_model(lambda p: examples.thesis_rig_frequencies("improved", **p), measured,
initial, bounds, weights=[1, 1, 0, 1, 1])` with `initial = dict(examples.RIG_PARAMETERS)` and
`bounds = dict(examples.RIG_BOUNDS)`. What becomes of the belt stiffness, and how far is the
torsional frequency, now a prediction, from the measured 44.72 Hz?

<details><summary>Solution</summary>

The belt stays near its starting guess (≈ 2·10<sup>5</sup> N/m) and the predicted torsion is
48 % low. The bending modes barely feel the belt (sensitivity −0.04 on the first horizontal
mode, through the load split between the bearings), so they cannot identify it; the bending
residuals are as small as in §4 either way. The torsional mode is what pins the belt in §4: a
fit identifies only what its measurements can see, and the sensitivity table says which
ones those are before any fit is run. (The horizontal housing again ends high, about
6·10<sup>8</sup> N/m: unidentified as before.)

</details>

**Exercise 4: joints at the speed of the rig.** Compute the Campbell diagram of the
cylindrical- and spherical-joint rigs from 0 to 1500 rpm. Does the second pair split more or
less than in the updated model, and why?

<details><summary>Solution</summary>

```python
for v in ("cylindrical", "spherical"):
    r, _, _ = examples.thesis_rig(v)
    c = rl.campbell(r, rl.rpm(np.linspace(0, 1500, 31)), 4)
    print(v, np.round(c.frequencies_hz[-1] - c.frequencies_hz[0], 2))
```

At 1500 rpm the cylindrical rig's second pair has moved by −18.0 and +21.3 Hz, the spherical
one's by −18.5 and +21.9 Hz, the updated model's by −15.0 and +18.0 Hz. The first pairs move by
±3.6 Hz and ±3.0 Hz on the joints, but only ±1.0 Hz in the updated model. On isotropic supports
a pair is degenerate at rest, and the gyroscopic coupling splits it from the first rpm, linearly
in the speed. On anisotropic supports the two modes start apart (H below V), and the coupling
first has to mix them: the shift grows only quadratically until the gyroscopic term outgrows
the anisotropy. That is why the updated model's first pair hardly moves at all.

</details>
"""),
    md(r"""
## 7 Explore: the support-models app

Choose the support model. For the improved one, move the four stiffness sliders (logarithmic,
within `RIG_BOUNDS`) and watch the table, the Campbell diagram and the distance to the
measurements. Or press **Fit to the measurements** to run the updating of §4 (about 6 s): the
sliders then take the fitted values. Exercises 2 and 3 can be explored by hand here.
"""),
    code(r"""
from rotorlab.ui import SupportModelsApp

SupportModelsApp().widget
"""),
]


def main(argv=None):
    return build({NAME: SUPPORTS}, __doc__, argv)


if __name__ == "__main__":
    sys.exit(main())
