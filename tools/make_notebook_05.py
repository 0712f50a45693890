# ruff: noqa: E501  (markdown and notebook code cells are content, not wrapped)
"""Build (and execute) the course notebook 05 on gyroscopic effects.

    python tools/make_notebook_05.py              # build, execute, strip, write
    python tools/make_notebook_05.py --no-execute # build only (no outputs)

It reuses the helpers of tools/make_notebooks.py (cells, execution without widget state,
stripping of every output except the ``# NBVAL_CHECK_OUTPUT`` cells). Check with

    python -m pytest --nbval-lax --nbval-current-env notebooks/05_gyroscopic_splitting.ipynb \
        -p no:cacheprovider
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_notebooks import build, checked, code, md  # noqa: E402

NAME = "05_gyroscopic_splitting.ipynb"

GYROSCOPIC = [
    md(r"""
# 05 · Gyroscopic effects: forward and backward whirl

A disc that spins and tilts at the same time needs a moment to change the direction of its
angular momentum. This *gyroscopic* moment depends on the speed, so an overhung rotor's natural
frequencies depend on the speed too: each pair that is equal at rest splits into a **forward**
whirl (the shaft's orbit turns with the spin) that stiffens and a **backward** whirl that
softens. The thesis behind rotorlab (*Modelling and Analysis of Rotor-Ball Bearing Systems*,
ITU 2010) treats this in §3.1.3.2. Its measured run-ups show the same thing: the 2nd bending pair
splits with speed, and the 1st hardly at all.

**Learning goals.** After this notebook you can

1. write the gyroscopic moments of a rigid disc in rotorlab's coordinates and match them with the
   thesis's eqs. 3.58–3.60, and say where the printed equations go wrong;
2. tell forward from backward whirl from an orbit or from a complex mode shape;
3. set up and solve the frequency equation (a quartic) of a disc on a massless cantilever, and
   check a finite-element model against it;
4. predict from $I_p/I_d$ whether a rotor has one forward 1× critical speed for each pair of
   modes or two (thin disc against long drum);
5. read a Campbell diagram: tracked branches, whirl labels, excitation orders and critical
   speeds, and say which critical speeds an unbalance excites.

Units: SI inside rotorlab (rad/s for speeds, Hz for natural frequencies). This notebook prints
rpm and Hz.
"""),
    code(r"""
import dataclasses
import math

import numpy as np

import rotorlab as rl
from rotorlab import examples
from rotorlab.plotting.rotor import campbell_figure, mode_shape_2d_figure, mode_shape_figure

STEEL = examples.BENCH_STEEL          # E = 211 GPa, ρ = 7810 kg/m³: the steel of the example rotor
"""),
    md(r"""
## 1 Theory

### 1.1 Coordinates

rotorlab's conventions (`rotorlab/rotor/elements.py`): $z$ runs along the shaft, and the shaft
spins at $\Omega > 0$ about $+z$. Each node has four lateral degrees of freedom,
$u_x, u_y$ (translations) and $\varphi_x, \varphi_y$ (small rotations about $+x$ and $+y$,
right-handed). The slopes of the deflected axis are then

$$\frac{\partial u_x}{\partial z} = \varphi_y, \qquad \frac{\partial u_y}{\partial z} = -\varphi_x .$$

The equations of motion are $M\ddot q + (C + \Omega G)\dot q + Kq = f$, with $G$ skew-symmetric.

### 1.2 The gyroscopic moment of a rigid disc

Take a disc with polar moment of inertia $I_p$ (about its spin axis) and diametral moment $I_d$
(about a diameter). For small tilts its spin axis points along
$\mathbf e_3 \approx (\varphi_y, -\varphi_x, 1)$, and its angular momentum is

$$\mathbf H \approx I_p\Omega\,\mathbf e_3 + I_d\,(\dot\varphi_x, \dot\varphi_y, 0).$$

A tilting disc turns the large vector $I_p\Omega\,\mathbf e_3$. Newton's law for rotation,
$\mathbf M = \dot{\mathbf H}$, then gives the moments the shaft must apply to the disc:

$$\boxed{\;M_x = I_d\,\ddot\varphi_x + I_p\Omega\,\dot\varphi_y, \qquad
          M_y = I_d\,\ddot\varphi_y - I_p\Omega\,\dot\varphi_x\;}$$

This is the disc's block of $M$ and $\Omega G$ in rotorlab: $G = I_p\begin{pmatrix}0 & 1\\ -1 & 0\end{pmatrix}$
on $(\varphi_x, \varphi_y)$. A shaft element spins as well, and its $G$ holds the same term
spread along the element, with $\rho J = 2\rho I$ in place of $I_p$.

**The thesis's form.** Eqs. 3.58–3.60 use $\theta$ for the tilt about $Ox$, $\varphi$ for the
tilt about $Oy$ and $\omega$ for the spin. The angular momentum vectors are drawn by the
right-hand rule ("clockwise when viewed from the arrow tail"). So $\theta \leftrightarrow \varphi_x$,
$\varphi \leftrightarrow \varphi_y$, $\omega \leftrightarrow \Omega$, and the signs are rotorlab's:

| thesis | rotorlab |
|---|---|
| 3.59: $M_x = I_p\omega\dot\varphi + I_d\ddot\theta$ | $M_x = I_p\Omega\dot\varphi_y + I_d\ddot\varphi_x$ (the same) |
| 3.60 as printed: $M_y = -I_p\omega\dot\varphi + I_d\ddot\theta$ | it repeats the angles of 3.59; it should read $M_y = -I_p\omega\dot\theta + I_d\ddot\varphi$, i.e. $M_y = -I_p\Omega\dot\varphi_x + I_d\ddot\varphi_y$ |
| 3.61–3.65: $\omega$ both the spin and the whirl frequency | they describe *synchronous* whirl (whirl frequency = spin). For a whirl at $\omega \ne \Omega$ see §1.4 |
| 3.65: $M = -(I_p - I_d)\,\omega^2\psi$ | the moment the disc puts on the shaft in forward synchronous whirl of tilt amplitude $\psi$ |
| 3.66–3.67: "$I$ is the total moment of inertia" | $I$ is the second moment of area of the shaft section ($EI$ is the bending stiffness) |

### 1.3 Forward and backward whirl

In a mode with frequency $\omega$, a node moves as $u_x = \mathrm{Re}(X e^{i\omega t})$,
$u_y = \mathrm{Re}(Y e^{i\omega t})$. Written as one complex number,

$$u_x + i\,u_y = r_+ e^{i\omega t} + r_- e^{-i\omega t}, \qquad r_\pm = \tfrac12\,|X \pm iY| ,$$

the orbit is a forward circle of radius $r_+$ plus a backward circle of radius $r_-$. It turns
with the spin (**forward**) when $r_+ > r_-$, i.e. when $\mathrm{Im}(X\bar Y) > 0$, and against
it (**backward**) when $r_+ < r_-$. rotorlab labels a mode `forward` or `backward` if every node
that moves turns the same way, `mixed` if some nodes turn each way, and `planar` for
straight-line orbits.

Now put a forward circular tilt $\varphi_x = \psi\cos\omega t$, $\varphi_y = \psi\sin\omega t$ into
§1.2. It gives $M_x = (I_p\Omega\omega - I_d\omega^2)\,\varphi_x$ and likewise for $y$, so the
disc acts like an extra rotational spring $I_p\Omega\omega$, minus its inertia $I_d\omega^2$. For
backward whirl replace $\omega$ by $-\omega$. Then $I_p\Omega\omega$ changes sign, and the
gyroscopic moment *softens* the mode. With $\Omega = \omega$ the extra stiffness is
$(I_p - I_d)\,\omega^2$, which is thesis eq. 3.65.

### 1.4 The overhung disc: a quartic

Put the disc (mass $m$, $I_p$, $I_d$) at the free end of a massless cantilever of length $L$
and bending stiffness $EI$, clamped at the other end. The tip stiffness on (deflection, slope) is
the inverse of the flexibility of thesis eqs. 3.66–3.67:

$$\begin{pmatrix}k_{11} & k_{12}\\ k_{12} & k_{22}\end{pmatrix} =
  \begin{pmatrix}L^3/3EI & L^2/2EI\\ L^2/2EI & L/EI\end{pmatrix}^{-1}
  = \frac{EI}{L^3}\begin{pmatrix}12 & -6L\\ -6L & 4L^2\end{pmatrix}.$$

Whirl $e^{i\omega t}$, with $\omega > 0$ forward and $\omega < 0$ backward, adds $I_p\Omega\omega$
to the rotational stiffness. The natural frequencies are therefore the real roots of

$$\boxed{\;(k_{11} - m\omega^2)\,(k_{22} - I_d\omega^2 + I_p\Omega\,\omega) - k_{12}^2 = 0\;}$$

`rl.OverhungDisc(L, EI, m, Ip, Id).frequencies(speed)` solves it. At rest the roots come in
$\pm$ pairs: forward and backward whirl at the same frequency. As $\Omega$ grows the forward
roots rise and the backward ones fall. For large $\Omega$ the second forward root rises like
$(I_p/I_d)\,\Omega$: the disc's nutation.

### 1.5 Disc or drum: why $I_p/I_d$ matters

A **critical speed** is a speed at which an excitation at $n\times$ the speed meets a natural
frequency. For unbalance ($n = 1$, forward) set $\omega = \Omega$ in the quartic:

$$(k_{11} - m\Omega^2)\,\bigl(k_{22} + (I_p - I_d)\,\Omega^2\bigr) - k_{12}^2 = 0 .$$

This is a quadratic in $\Omega^2$, and the product of its roots is
$-(k_{11}k_{22} - k_{12}^2)/\bigl(m(I_p - I_d)\bigr)$.

* $I_p > I_d$ (a **disc**): the product is negative, so there is exactly **one** positive root.
  The second forward branch rises faster than the speed and never meets 1×.
* $I_p < I_d$ (a **drum**): both roots can be positive, giving **two** forward critical
  speeds. The "conical" mode comes down to meet 1× as well.

For a solid cylinder of diameter $D$ and width $w$,
$I_p/I_d = \dfrac{D^2/8}{D^2/16 + w^2/12} = \dfrac{2}{1 + 4w^2/3D^2}$. That is 2 for a thin
disc, and 1 at $w = \tfrac{\sqrt3}{2}D \approx 0.866\,D$.

Backward synchronous whirl ($\omega = -\Omega$) gives
$(k_{11} - m\Omega^2)(k_{22} - (I_p + I_d)\Omega^2) - k_{12}^2 = 0$, which always has two
positive roots. In an isotropic rotor an unbalance does not excite them: its force turns
forward. An excitation that is not a rotating force (anisotropic bearings, a fixed
direction of excitation) does.

### 1.6 Campbell diagrams

A Campbell diagram plots the natural frequencies against the speed, together with the lines
$f = n\,\Omega/2\pi$ of the excitation orders. Its crossings are the critical speeds.
`rl.campbell(rotor, speeds, n_modes, orders=...)` solves the eigenproblem at every speed in a
reduced modal basis. It follows each branch from speed to speed by its mode shape (MAC with a
one-to-one assignment), so branches that cross are not swapped. It labels the whirl at every
speed and finds the crossings with each order.
"""),
    md(r"""
## 2 Worked example: a disc on a massless cantilever

The disc of the example rotor, Ø250 × 20 mm steel, sits at the end of a Ø30 mm cantilever
300 mm long. First the disc itself, and the ratio $I_p/I_d$ for a few widths:
"""),
    checked(r"""
L, d, D = 0.30, 0.03, 0.25
EI = STEEL.youngs_modulus * math.pi * d**4 / 64
for w in (0.002, 0.02, 0.1, 0.2165, 0.3):
    disc_w = rl.Disc.from_geometry(1, D, w, 0.0, STEEL)
    print(f"w = {w * 1e3:6.1f} mm: m = {disc_w.mass:7.3f} kg, Ip = {disc_w.polar_inertia:.5f}, "
          f"Id = {disc_w.diametral_inertia:.5f} kg·m², Ip/Id = {disc_w.inertia_ratio:.4f} "
          f"(formula {2 / (1 + 4 * w**2 / (3 * D**2)):.4f})")
"""),
    md(r"""
The closed form of §1.4, and the same idealisation as a finite-element model. That means one
Euler–Bernoulli element (`shear=False`), no rotary inertia of the shaft, a shaft with almost no
mass (density 10<sup>−3</sup> kg/m³) clamped at node 0 (a cylindrical joint), and the disc at
node 1. Both should give the same four whirl frequencies at every speed.
"""),
    checked(r"""
LIGHT = rl.Material(STEEL.youngs_modulus, STEEL.poisson_ratio, 1e-3, name="massless")
disc = rl.Disc.from_geometry(1, D, 0.02, 0.0, STEEL)
closed = rl.OverhungDisc(L, EI, disc.mass, disc.polar_inertia, disc.diametral_inertia)
cantilever = rl.Rotor([rl.ShaftSection(L, d, material=LIGHT, n_elements=1)], [disc],
                      [rl.Joint("cylindrical", 0)], shear=False, rotary_inertia=False)

print(f"{'speed (rpm)':>11s} | {'closed form: forward, backward (Hz)':^40s} | FE − closed form, relative")
for speed_rpm in (0, 3000, 10000, 30000):
    speed = rl.rpm(speed_rpm)
    fw, bw = closed.frequencies(speed)
    m = rl.modal(cantilever, speed)
    fe = m.frequencies_hz
    fe_fw = np.sort([f for f, w in zip(fe, m.whirl) if w != "backward"])
    fe_bw = np.sort([f for f, w in zip(fe, m.whirl) if w != "forward"])
    if speed == 0:   # at rest the pairs coincide and the labels mean nothing
        ref, got = np.sort(np.r_[fw, bw]) / (2 * np.pi), np.sort(fe)
    else:
        ref, got = np.r_[fw, bw] / (2 * np.pi), np.r_[fe_fw, fe_bw]
    hz = ", ".join(f"{f:.2f}" for f in np.r_[fw, bw] / (2 * np.pi))
    print(f"{speed_rpm:11d} | {hz:^40s} | < 1e-6: {np.max(np.abs(got / ref - 1)) < 1e-6}")
"""),
    md(r"""
The first pair splits from 52.87 Hz at rest to 67.45 Hz forward and 38.11 Hz backward at
10 000 rpm. The second pair splits much more (321 Hz to 518 and 217 Hz), because in it the
disc mostly tilts. The FE model reproduces the quartic to about 10<sup>−8</sup>, so its
gyroscopic matrices have the right sign and size. The second forward root is the disc's
nutation. Only for a fast spin does it approach $(I_p/I_d)\,\Omega$:
"""),
]

GYROSCOPIC += [
    checked(r"""
for speed_rpm in (10000, 30000, 100000):
    speed = rl.rpm(speed_rpm)
    fw, bw = closed.frequencies(speed)
    print(f"{speed_rpm:6d} rpm: 2nd forward root {fw[1] / (2 * np.pi):8.1f} Hz, "
          f"(Ip/Id)·Ω/2π = {disc.inertia_ratio * speed / (2 * np.pi):8.1f} Hz, "
          f"ratio {fw[1] / (disc.inertia_ratio * speed):.4f}")
"""),
    md(r"""
### 2.1 Critical speeds of the cantilevered disc, and of a drum

Solve the synchronous quadratics of §1.5 by hand, and compare them with the crossings that
`rl.campbell` finds on the FE model:
"""),
    checked(r"""
def synchronous_criticals(od):
    (k11, k12), (_, k22) = od.stiffness
    m, ip, i_d = od.mass, od.polar_inertia, od.diametral_inertia
    det = k11 * k22 - k12**2
    a = ip - i_d
    # forward, ω = Ω:  −m a x² + (a k11 − m k22) x + det = 0 with x = Ω²
    x_fw = np.roots([-m * a, a * k11 - m * k22, det]) if a else np.array([det / (m * k22)])
    # backward, ω = −Ω: m (Ip + Id) x² − (m k22 + (Ip + Id) k11) x + det = 0
    x_bw = np.roots([m * (ip + i_d), -(m * k22 + (ip + i_d) * k11), det])
    return positive_rpm(x_fw), positive_rpm(x_bw)


def positive_rpm(x):   # the real positive roots x = Ω² as speeds in rpm, ascending
    x = np.real(x[np.isreal(x)])
    return np.sort(rl.to_rpm(np.sqrt(x[x > 0])))


speeds = rl.rpm(np.linspace(0.0, 60000.0, 401))
for w in (0.02, 0.3):
    disc_w = rl.Disc.from_geometry(1, D, w, 0.0, STEEL)
    od = rl.OverhungDisc(L, EI, disc_w.mass, disc_w.polar_inertia, disc_w.diametral_inertia)
    fw, bw = synchronous_criticals(od)
    fe = rl.campbell(dataclasses.replace(cantilever, discs=(disc_w,)), speeds, 4)
    fe_fw = [c.rpm for c in fe.criticals(1.0, "forward")]
    fe_bw = [c.rpm for c in fe.criticals(1.0, "backward")]
    print(f"w = {w * 1e3:.0f} mm, Ip/Id = {disc_w.inertia_ratio:.3f}")
    print(f"   forward  1× criticals: closed form {np.round(fw, 1).tolist()}  FE {np.round(fe_fw, 1).tolist()} rpm")
    print(f"   backward 1× criticals: closed form {np.round(bw, 1).tolist()}  FE {np.round(fe_bw, 1).tolist()} rpm")
"""),
    md(r"""
The thin disc has one forward critical speed and the drum has two, as §1.5 says. The FE
crossings are linear interpolations on a grid of 150 rpm steps. They agree with the closed
form to within a fraction of an rpm.

## 3 The overhung rotor of `rl.examples`

`examples.overhung_rotor()` is a Ø30 mm steel shaft, 500 mm long, on two bearings of
10<sup>8</sup> N/m at 50 and 350 mm (with 100 N·s/m of damping each), carrying the same disc
150 mm beyond the second bearing. It is meshed into 20 Timoshenko elements. Its Campbell diagram
up to 25 000 rpm, for the orders 1× and 2×:
"""),
    checked(r"""
rotor = examples.overhung_rotor()
speeds = rl.rpm(np.linspace(0.0, 25000.0, 101))
cb = rl.campbell(rotor, speeds, 6, orders=(1.0, 2.0))
print("at rest (Hz):      ", np.round(cb.frequencies_hz[0], 2).tolist())
print("at 25 000 rpm (Hz):", np.round(cb.frequencies_hz[-1], 2).tolist())
print("whirl at 25 000:   ", list(cb.whirl[-1]))
print("\ncritical speeds:")
for c in cb.critical_speeds:
    print(f"  {c.order:g}×  {c.rpm:8.0f} rpm  {c.frequency_hz:7.2f} Hz  {c.whirl:8s}  mode {c.branch + 1}")
"""),
    md(r"""
Both lower pairs split. The first (77.7 Hz at rest, mostly the overhang bending) becomes
29.4 Hz backward and 137.1 Hz forward at 25 000 rpm. The second (395.5 Hz, a conical mode with
a large tilt of the disc) falls to 246.2 Hz backward, and its forward branch climbs to 952 Hz.
Near 17 000 rpm that forward branch veers past the third pair at 750 Hz, a bending mode of the
span between the bearings that hardly tilts the disc and hardly splits. Only the forward 1×
critical at 5727 rpm is excited by unbalance. The backward crossings at 3961 and 16 267 rpm
would need an excitation that does not turn with the shaft. The figure
colours each branch by its whirl. The grey lines are the orders and the rings the critical
speeds; hover over them for the numbers. The dotted lines are the closed form for a cantilever
as long as the overhang, clamped at the bearing:
"""),
    code(r"""
overhang = examples.overhung_disc(length=0.15)     # disc on a massless 150 mm cantilever
roots = [overhang.frequencies(s) for s in speeds]
reference = dict(name="closed form (clamped 150 mm cantilever)",
                 forward_hz=np.array([r[0] for r in roots]) / (2 * np.pi),
                 backward_hz=np.array([r[1] for r in roots]) / (2 * np.pi))
campbell_figure(cb, reference=reference).show()
"""),
    md(r"""
The real rotor is well below the clamped cantilever. The shaft tilts at the outboard bearing
because the span between the bearings bends, the bearings yield, and the shaft has mass. The
closed form is an upper bound that shows the trend, not a prediction for this rotor. How much
of the gap is the bearings? Replace them by rigid pinned joints (translations fixed, tilts
free):
"""),
    checked(r"""
def first_pair(r, speed):
    m = rl.modal(r, speed, 6)
    fw = min(f for f, w in zip(m.frequencies_hz, m.whirl) if w == "forward")
    bw = min(f for f, w in zip(m.frequencies_hz, m.whirl) if w == "backward")
    return fw, bw


pinned = rotor.with_supports([rl.Joint("spherical", s.node) for s in rotor.supports])
speed = rl.rpm(10000)
fw, bw = overhang.frequencies(speed)
rows = [("closed form, clamped massless cantilever", fw[0] / (2 * np.pi), bw[0] / (2 * np.pi)),
        ("FE rotor on rigid pinned bearings", *first_pair(pinned, speed)),
        ("FE rotor on its 1e8 N/m bearings", *first_pair(rotor, speed))]
print(f"first pair at 10 000 rpm{'':19s} forward (Hz)  backward (Hz)")
for label, f, b in rows:
    print(f"{label:43s} {f:10.2f}  {b:12.2f}")
"""),
    md(r"""
Most of the gap comes from the bending span, not from the bearings. A stiff bearing cannot
clamp the shaft: it only holds the shaft's centre, and the shaft tilts freely inside it.

### 3.1 A mode shape

The mode shapes at 10 000 rpm, and the whirl of the first forward mode in 3-D. The thick line is
the shaft at $t = 0$ and the orange one is the shaft $T/8$ later, so the pair shows the sense of
the motion. The thin lines are other phases and the orbit of every node. The 2-D figure splits
the mode into its forward and backward circles $r_\pm$ (§1.3).
"""),
    checked(r"""
m = rl.modal(rotor, rl.rpm(10000), 6)
for i in range(m.n_modes):
    print(f"mode {i + 1}: {m.frequencies_hz[i]:8.2f} Hz  {m.whirl[i]:8s}  damping ratio {m.damping_ratios[i]:.1e}")
first_forward = m.whirl.index("forward")
"""),
    code(r"""
mode_shape_figure(m, first_forward).show()
mode_shape_2d_figure(m, first_forward).show()
"""),
    md(r"""
### 3.2 Disc or drum on the real rotor

Widen the disc into a drum. Above $w = 0.866\,D = 216.5$ mm the ratio $I_p/I_d$ drops below 1,
and a second forward 1× critical speed appears (§1.5):
"""),
    checked(r"""
speeds = rl.rpm(np.linspace(0.0, 30000.0, 121))
for w in (0.02, 0.2, 0.3):
    r = examples.overhung_rotor(disc_width=w)
    cb_w = rl.campbell(r, speeds, 6)
    fw = [f"{c.rpm:.0f}" for c in cb_w.criticals(1.0, "forward")]
    print(f"w = {w * 1e3:3.0f} mm  Ip/Id = {r.discs[0].inertia_ratio:.3f}  "
          f"forward 1× criticals (rpm): {', '.join(fw)}")
"""),
    md(r"""
## 4 Exercises

**Exercise 1: the thesis's synchronous equations.** Combine thesis eqs. 3.65–3.67 with
$F = m z\omega^2$ into the equation for the synchronous critical speed of the cantilevered disc,
and show that it is the forward quadratic of §1.5. Then compute the forward critical speed of
the thin disc of §2 with $I_p$ set to zero. Does the gyroscopic effect raise or lower it?

<details><summary>Solution</summary>

With $F = m\omega^2 z$ and $M = -(I_p - I_d)\omega^2\psi$, eqs. 3.66–3.67 read
$\begin{pmatrix}z\\ \psi\end{pmatrix} = \mathbf F\begin{pmatrix}m\omega^2 z\\ -(I_p - I_d)\omega^2\psi\end{pmatrix}$,
where $\mathbf F$ is the flexibility matrix. Multiply by $\mathbf F^{-1} = \mathbf K$:
$\bigl(\mathbf K - \mathrm{diag}(m\omega^2, -(I_p - I_d)\omega^2)\bigr)(z, \psi)^T = 0$. Its
determinant is $(k_{11} - m\omega^2)(k_{22} + (I_p - I_d)\omega^2) - k_{12}^2 = 0$.

```python
no_spin = rl.OverhungDisc(L, EI, disc.mass, 0.0, disc.diametral_inertia)
print(synchronous_criticals(closed)[0], synchronous_criticals(no_spin)[0])
# [3497.1]  [3172.47  19286.53]  rpm
```

With $I_p = 0$ only the disc's inertia $I_d$ acts, and it *softens* the tilt ($a = -I_d < 0$).
The forward critical falls to 3172 rpm, and a second one appears at 19 287 rpm: the tilting
mode, which now meets 1× like a drum's. With $I_p > I_d$ the spinning disc "stiffens" the
shaft, by 10 % here. This is the effect the thesis describes as the centrifugal forces tending
"to straighten the shaft". Without $I_p$ the forward and backward criticals are the same,
since nothing tells the two senses apart.

</details>

**Exercise 2: switch the gyroscopic moments off.** Build the example rotor with
`gyroscopic=False` (`dataclasses.replace(rotor, gyroscopic=False)`) and compute its Campbell
diagram. What happens to the branches and to the critical speeds? What do the whirl labels
mean now?

<details><summary>Solution</summary>

```python
flat = rl.campbell(dataclasses.replace(rotor, gyroscopic=False), rl.rpm(np.linspace(0, 25000, 101)), 6)
print(flat.frequencies_hz[0].round(2), flat.frequencies_hz[-1].round(2))   # the same at every speed
print([(round(c.rpm), c.whirl) for c in flat.criticals(1.0)])
# [(4665, ...), (4665, ...), (23732, ...), (23732, ...)]
```

Without gyroscopic moments the undamped frequencies do not depend on the speed (the bearing
damping hardly shifts them). Each pair stays degenerate, and its critical speeds coincide:
4665 rpm for the first pair, between the backward (3961) and forward (5727) ones of the
spinning rotor. Any combination of a degenerate pair is a mode, so the whirl labels only
describe whichever pair of vectors the eigen-solver returned. They carry no physics.

</details>

**Exercise 3: when does a drum get a second forward critical speed?** For the Ø250 mm disc of
the example rotor, find the width where $I_p = I_d$. Then, with
`examples.overhung_rotor(disc_width=...)`, find the lowest width (to 10 mm) at which a second
forward 1× critical appears below 30 000 rpm. Why is it larger than $0.866\,D$?

<details><summary>Solution</summary>

$I_p/I_d = 1$ at $w = \tfrac{\sqrt3}{2}D = 216.5$ mm.

```python
speeds = rl.rpm(np.linspace(0, 30000, 121))
for w in (0.20, 0.21, 0.22, 0.23, 0.24, 0.30):
    r = examples.overhung_rotor(disc_width=w)
    crit = rl.campbell(r, speeds, 6).criticals(1.0, "forward")
    print(f"{w * 1e3:.0f} mm: Ip/Id = {r.discs[0].inertia_ratio:.3f}, forward 1× at {[round(c.rpm) for c in crit]} rpm")
# 200 mm: Ip/Id = 1.079, forward 1× at [1683] rpm
# 210 mm: Ip/Id = 1.031, forward 1× at [1627] rpm
# 220 mm: Ip/Id = 0.984, forward 1× at [1574] rpm
# 230 mm: Ip/Id = 0.940, forward 1× at [1524, 18233] rpm
# 240 mm: Ip/Id = 0.897, forward 1× at [1476, 13555] rpm
# 300 mm: Ip/Id = 0.685, forward 1× at [1232, 6498] rpm
```

The second forward critical appears below 30 000 rpm at $w \approx 230$ mm. Just below
$I_p/I_d = 1$ the conical branch rises almost as fast as 1× and meets it only at a very high
speed: at 220 mm ($I_p/I_d = 0.984$) the crossing lies beyond 30 000 rpm. As the drum grows
longer the crossing comes down fast (18 233 rpm at 230 mm, 6498 rpm at 300 mm). The mass also
grows with $w$, which pulls all the frequencies down.

</details>

**Exercise 4: soft bearings.** Put the example rotor on bearings of 10<sup>6</sup> N/m. What
becomes of the first two pairs, which of them splits more, and why? Look at the mode shapes in
the app below.

<details><summary>Solution</summary>

```python
soft = examples.overhung_rotor(bearing_stiffness=1e6, bearing_damping=0.0)
cs = rl.campbell(soft, rl.rpm(np.linspace(0, 25000, 101)), 4)
print(cs.frequencies_hz[0].round(2), cs.frequencies_hz[-1].round(2))
# [ 31.81  31.81 137.25 137.25]  [ 15.93  42.45  70.72 178.31]
```

On soft bearings the shaft hardly bends. The two lowest pairs are rigid-body motions of the
whole rotor on its bearings, one mostly a bounce and the other mostly a rocking (conical) mode.
The conical pair tilts the disc most and splits most (137 Hz at rest to 71 and 178 Hz). The
first pair still splits by a factor of 2.7, because the overhung disc tilts in it too.

</details>
"""),
    md(r"""
## 5 Explore: the gyroscopic app

Set the overhang, the disc (from thin disc to long drum: watch $I_p/I_d$), the bearing
stiffness and the speed range, and type the excitation orders (e.g. `1, 2, 0.5`). The
Campbell diagram, the list of critical speeds, the mode shape at the chosen speed and the
comparison with the closed form follow. Exercises 3 and 4 can be done here by moving sliders.
"""),
    code(r"""
from rotorlab.ui import GyroscopicApp

GyroscopicApp().widget
"""),
]


def main(argv=None):
    return build({NAME: GYROSCOPIC}, __doc__, argv)


if __name__ == "__main__":
    sys.exit(main())
