# ruff: noqa: E501  (markdown tables and notebook code cells are content, not wrapped)
"""Build (and execute) the bearing course notebooks 01 and 02.

    python tools/make_notebooks.py              # build, execute, strip, write
    python tools/make_notebooks.py --no-execute # build only (no outputs)

The notebooks call the public API of rotorlab only. After execution the widget state is
removed and every output is cleared except those of the cells whose first line is
``# NBVAL_CHECK_OUTPUT``: those are the numbers ``pytest --nbval-lax`` compares, so they are
plain, rounded, deterministic text. Check with

    python -m pytest --nbval-lax --nbval-current-env notebooks/01_hertz_contact.ipynb \
        notebooks/02_bearing_kinematics.ipynb -p no:cacheprovider
"""

from __future__ import annotations

import argparse
import copy
import sys
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
CHECK = "# NBVAL_CHECK_OUTPUT"


def md(text: str):
    return new_markdown_cell(text.strip("\n"))


def code(text: str):
    return new_code_cell(text.strip("\n"))


def checked(text: str):
    return new_code_cell(CHECK + "\n" + text.strip("\n"))


# =============================================================================================
# 01 · Hertz contact
# =============================================================================================

HERTZ = [
    md(r"""
# 01 · Hertz contact in a ball bearing

A ball bearing carries its load through a handful of tiny contact ellipses, a few tenths of a
millimetre across. How stiff those contacts are sets the bearing's stiffness, and so the
rotor's natural frequencies (notebook 03 and on). This notebook works out one ball–race
contact from first principles with Hertz theory. It uses the 6206 bearing from the thesis
behind rotorlab (*Modelling and Analysis of Rotor-Ball Bearing Systems*, ITU 2010, §3.1.1.1 and
Table 4.7).

**Learning goals.** After this notebook you can

1. work out the principal radii, curvature sum, curvature difference and curvature ratio of a
   ball–race contact from the bearing geometry;
2. state the Hertz equation for the ellipticity, solve it exactly, and say how far the
   Brewe–Hamrock curve fits are from the exact solution, and where;
3. compute the load–deflection constant $K$ of $W = K\delta^{3/2}$, the contact semi-axes, the
   maximum pressure and the approach for a given ball load, and combine the inner and outer
   contacts of one ball in series;
4. spot the misprints in the thesis text, and rebuild its Table 4.7 from the data it gives.

Units: rotorlab works in SI inside (m, N, Pa, N/m<sup>1.5</sup>); this notebook prints mm,
µm, GPa and N/mm<sup>1.5</sup> for reading.
"""),
    code(r"""
import math

import numpy as np
import plotly.graph_objects as go

import rotorlab as rl

TO_N_MM15 = rl.units.N_PER_M15_TO_N_PER_MM15   # multiply N/m^1.5 by this to get N/mm^1.5
"""),
    md(r"""
## 1 Theory

### 1.1 Geometry of a ball in a groove

Give each body two principal radii of curvature at the contact: $x$ along the rolling
direction, $y$ across it (along the bearing axis for $\alpha = 0$). Convex radii are positive,
concave ones negative. Take a ball of diameter $D$ on a pitch circle $d_m$, groove radii
$r_i, r_o$ and contact angle $\alpha$. Then (thesis eqs. 3.1–3.6, Harris & Kotzalas ch. 2)

| body | $R_{\cdot x}$ (rolling) | $R_{\cdot y}$ (transverse) |
|---|---|---|
| ball (1) | $D/2$ | $D/2$ |
| inner race (2) | $+\left(\dfrac{d_m}{2\cos\alpha} - \dfrac{D}{2}\right)$ (convex) | $-r_i$ (groove, concave) |
| outer race (2) | $-\left(\dfrac{d_m}{2\cos\alpha} + \dfrac{D}{2}\right)$ (concave) | $-r_o$ (concave) |

The two bodies act like one paraboloid on a flat plane, with reduced radii

$$\frac{1}{R_x} = \frac{1}{R_{1x}} + \frac{1}{R_{2x}}, \qquad
  \frac{1}{R_y} = \frac{1}{R_{1y}} + \frac{1}{R_{2y}} .$$

With $\gamma = D\cos\alpha/d_m$ these give

$$R_x = \frac{D}{2}\,(1 \mp \gamma) \quad(\text{inner}: -,\ \text{outer}: +), \qquad
  R_y = \frac{r D}{2r - D}.$$

Three numbers describe the shape: the **curvature sum** $1/R = 1/R_x + 1/R_y$, the
**curvature difference** $R_d = R\,(1/R_x - 1/R_y) = (\alpha_r - 1)/(\alpha_r + 1)$ and the
**curvature ratio** $\alpha_r = R_y/R_x \ge 1$. A groove that hugs the ball closely
($r \to D/2$) makes $R_y$ large and the contact a long, thin ellipse.

### 1.2 The ellipticity: Hertz's equation

Under a normal load the point of contact spreads into an ellipse. Its semi-major axis $a$ lies
along $y$, its semi-minor axis $b$ along $x$, and the **ellipticity** is $k = a/b \ge 1$. With
the complete elliptic integrals of the first and second kind in the parameter
$m = 1 - 1/k^2$,

$$\mathcal{F}(m) = \int_0^{\pi/2} \frac{d\varphi}{\sqrt{1 - m\sin^2\varphi}}, \qquad
  \mathcal{E}(m) = \int_0^{\pi/2} \sqrt{1 - m\sin^2\varphi}\; d\varphi ,$$

the ellipticity solves (Hertz; Johnson, *Contact Mechanics*, ch. 4)

$$\boxed{\;\frac{R_y}{R_x} = \frac{k^2\,\mathcal{E}(m) - \mathcal{F}(m)}{\mathcal{F}(m) - \mathcal{E}(m)},
  \qquad m = 1 - \frac{1}{k^2}\;}$$

This is thesis eq. 3.12, $k = \left[\dfrac{2\mathcal{F} - \mathcal{E}(1+R_d)}{\mathcal{E}(1-R_d)}\right]^{1/2}$,
written another way: substitute $1 + R_d = 2R/R_x$ and $1 - R_d = 2R/R_y$. The equation is
implicit in $k$. `rl.hertz_contact(..., method="exact")` solves it by a safeguarded Newton
iteration to machine precision.

### 1.3 The Brewe–Hamrock curve fits

Brewe and Hamrock (1977) fitted simple formulas to the exact solution (thesis eqs. 3.15–3.17,
with the symbols put right, see §2):

$$\bar k = 1.0339\,\alpha_r^{0.6360}, \qquad
  \bar{\mathcal{E}} = 1.0003 + \frac{0.5968}{\alpha_r}, \qquad
  \bar{\mathcal{F}} = 1.5277 + 0.6023\,\ln\alpha_r .$$

They are `method="brewe-hamrock"`. Both solutions are always computed, as `.exact` and
`.approximate` = $(k, \mathcal{F}, \mathcal{E})$, so you can compare them.

### 1.4 Load, approach, pressure

With the contact modulus (Hamrock's convention, twice Johnson's $E^*$; thesis eq. 3.19)

$$E' = \frac{2}{\dfrac{1-\nu_1^2}{E_1} + \dfrac{1-\nu_2^2}{E_2}},$$

a normal load $W$ produces (Hamrock & Anderson 1983)

$$a = \left(\frac{6 k^2 \mathcal{E} W R}{\pi E'}\right)^{1/3}, \qquad
  b = \left(\frac{6 \mathcal{E} W R}{\pi k E'}\right)^{1/3}, \qquad
  \delta = \mathcal{F}\left[\frac{9}{2\mathcal{E}R}\left(\frac{W}{\pi k E'}\right)^2\right]^{1/3}, \qquad
  p_0 = \frac{3W}{2\pi a b}.$$

Here $\delta$ is the mutual approach of the two bodies and $p_0$ the maximum (centre) pressure,
which is 3/2 of the mean pressure. Solving $\delta(W)$ for $W$ gives the Hertz load–deflection
law

$$\boxed{\;W = K\,\delta^{3/2}, \qquad K = \pi k E' \sqrt{\frac{R\,\mathcal{E}}{4.5\,\mathcal{F}^3}}\;}$$

(thesis eq. 3.18, corrected). $K$ is in N/m<sup>1.5</sup>. Since
$1\ \text{N/mm}^{1.5} = 10^{4.5}\ \text{N/m}^{1.5} \approx 31\,623\ \text{N/m}^{1.5}$, take care
which one a table means. The law is nonlinear. The semi-axes and $p_0$ grow like $W^{1/3}$ and
the approach like $W^{2/3}$. The tangent stiffness is
$dW/d\delta = \tfrac32 K\delta^{1/2} = \tfrac32 K^{2/3} W^{1/3}$.

### 1.5 One ball between two races

The inner and outer contacts of a ball carry the **same** load, and their approaches **add**:
$\delta = (W/K_i)^{2/3} + (W/K_o)^{2/3}$. So the ball as a whole again obeys
$W = K\delta^{3/2}$ with

$$\boxed{\;K = \left(K_i^{-2/3} + K_o^{-2/3}\right)^{-3/2}\;}$$

`rl.series_stiffness(K_i, K_o)` and `rl.ball_stiffness(bearing)` compute it. It is *smaller*
than either contact on its own, so it is not a sum.
"""),
    md(r"""
## 2 Where the thesis text is wrong

The equations of §3.1.1.1 and the tables of §4.1.2 have misprints. rotorlab follows the
corrected forms (see Hamrock & Brewe 1983, Harris &
Kotzalas).

| where | as printed | correct |
|---|---|---|
| eq. 3.9 | $1/R_x = 1/R_{1x} + 1/R_x$ | $1/R_x = 1/R_{1x} + 1/R_{2x}$ |
| eq. 3.11 text | "$a_e$ and $b_e$ are semi-minor and semi-major axes" | the other way round: $k_e = a_e/b_e \ge 1$, so $a_e$ is the semi-**major** axis¹ |
| eq. 3.14 | same integrand as 3.13, power $-1/2$ | second kind: power $+1/2$ |
| symbols $\xi, \zeta$ | the list calls $\xi$ the first kind and $\zeta$ the second kind (true in 3.12–3.14) | in 3.16–3.18 they are swapped: $\bar\xi = 1.0003 + 0.5968\,R_x/R_y$ fits the **second** kind $\mathcal{E}$, $\bar\zeta = 1.5277 + 0.6023\ln(R_y/R_x)$ the **first** kind $\mathcal{F}$. So 3.18 reads $K = \pi k E'\sqrt{R\mathcal{E}/(4.5\mathcal{F}^3)}$ |
| eq. 3.18 | $K_c = \pi \bar k_e\, A\, E' \sqrt{\dots}$ | there is no factor $A$ (it is not defined anywhere)¹ |
| text after 3.19 | the ball's total stiffness is "the summation" of the two contact stiffnesses | contacts in series: $K = (K_i^{-2/3} + K_o^{-2/3})^{-3/2}$¹ |
| Table 4.7 | "N/mm" | N/mm<sup>1.5</sup>, the constant of $W = K\delta^{1.5}$ |
| Table 4.6 | $R_{in} = 28$ mm, $R_{out} = 18$ mm | swapped: the inner raceway radius is ≈ 18 mm, the outer ≈ 28 mm ($d_m = R_{in} + R_{out} = 46$ mm either way). They are also rounded: with 18 and 28 mm, eq. 3.21 gives $C_d = 2(R_{out} - R_{in} - d) = 0.08$ mm, not the 0.04 mm listed. The clearance-consistent values are 18.01 and 27.99 mm (below) |

¹ Found while writing this notebook; not listed in `NOTES.md`.
"""),
    md(r"""
## 3 Worked example: the thesis 6206

The catalogue holds the bearing of thesis Tables 4.1/4.6 with the material of Table 4.2
(`rl.STEEL`: E = 200 GPa, ν = 0.29). It also uses the thesis's contact angle α = 0.2 rad.
"""),
    checked(r"""
import textwrap

b = rl.bearing("6206")
mat = b.material
E_eff = rl.effective_modulus(mat.youngs_modulus, mat.poisson_ratio)
print(f"bearing {b.name}: Z = {b.n_balls}, D = {rl.to_mm(b.ball_diameter):.2f} mm, "
      f"d_m = {rl.to_mm(b.pitch_diameter):.2f} mm")
print(f"groove radii r_i = {rl.to_mm(b.inner_groove_radius):.2f} mm, "
      f"r_o = {rl.to_mm(b.outer_groove_radius):.2f} mm "
      f"(conformity f = r/D = {b.inner_conformity:.4f}, {b.outer_conformity:.4f})")
print(f"diametral clearance P_d = {rl.to_mm(b.clearance) * 1e3:.0f} µm, "
      f"contact angle α = {b.contact_angle:.3f} rad = {math.degrees(b.contact_angle):.2f}°, "
      f"γ = D cos α / d_m = {b.diameter_ratio:.5f}")
print(f"raceway radii at the groove bottom: inner {rl.to_mm(b.inner_race_diameter) / 2:.3f} mm, "
      f"outer {rl.to_mm(b.outer_race_diameter) / 2:.3f} mm")
print(f"material '{mat.name}': E = {mat.youngs_modulus / 1e9:.0f} GPa, ν = {mat.poisson_ratio:.2f}"
      f"  ->  E' = {E_eff / 1e9:.2f} GPa")
print("source:", textwrap.fill(rl.bearing_source("6206"), 92, subsequent_indent="        "))
"""),
    md(r"""
### 3.1 The inner and outer contact

`rl.hertz_contact` returns a `PointContact`. It holds the reduced radii, the shape numbers and
both solutions.
"""),
    checked(r"""
inner = rl.hertz_contact(b, race="inner", method="exact")
outer = rl.hertz_contact(b, race="outer", method="exact")

rows = [
    ("R_x (mm)", lambda c: f"{rl.to_mm(c.Rx):10.4f}"),
    ("R_y (mm)", lambda c: f"{rl.to_mm(c.Ry):10.3f}"),
    ("R = 1/(1/R_x + 1/R_y) (mm)", lambda c: f"{rl.to_mm(c.R):10.4f}"),
    ("curvature sum 1/R (1/m)", lambda c: f"{c.curvature_sum:10.2f}"),
    ("curvature difference R_d", lambda c: f"{c.curvature_difference:10.5f}"),
    ("curvature ratio α_r = R_y/R_x", lambda c: f"{c.curvature_ratio:10.4f}"),
    ("ellipticity k (exact)", lambda c: f"{c.ellipticity:10.4f}"),
    ("first kind F (exact)", lambda c: f"{c.first_kind:10.5f}"),
    ("second kind E (exact)", lambda c: f"{c.second_kind:10.5f}"),
    ("k (Brewe–Hamrock)", lambda c: f"{c.approximate[0]:10.4f}"),
    ("F (Brewe–Hamrock)", lambda c: f"{c.approximate[1]:10.5f}"),
    ("E (Brewe–Hamrock)", lambda c: f"{c.approximate[2]:10.5f}"),
    ("K exact (N/mm^1.5)", lambda c: f"{c.stiffness_exact * TO_N_MM15:10.4e}"),
    ("K Brewe–Hamrock (N/mm^1.5)", lambda c: f"{c.stiffness_approximate * TO_N_MM15:10.4e}"),
    ("Brewe–Hamrock K error (%)",
     lambda c: f"{100 * (c.stiffness_approximate / c.stiffness_exact - 1):+10.2f}"),
]
print(f"{'':32s}{'inner':>10s}  {'outer':>10s}")
for label, fmt in rows:
    print(f"{label:32s}{fmt(inner)}  {fmt(outer)}")
"""),
    md(r"""
The inner contact is the more sharply curved one. Its ring is convex in the rolling
direction, so $R_x$ is smaller, and its $K$ is *lower*: $K$ grows roughly like $\sqrt{R}$, and
$R$ is set by the smaller radius $R_x$. The groove radii are equal, so $R_y$ is the same for
both races.

Does the exact solution really satisfy Hertz's equation? Put it back in.
"""),
    checked(r"""
for c in (inner, outer):
    k, F, E = c.exact
    lhs = (k**2 * E - F) / (F - E)
    print(f"{c.race:5s}: (k²E − F)/(F − E) = {lhs:.10f},  R_y/R_x = {c.curvature_ratio:.10f},  "
          f"relative residual < 1e-12: {abs(lhs / c.curvature_ratio - 1) < 1e-12}")
"""),
    md(r"""
### 3.2 Exact versus Brewe–Hamrock over the whole range

`rl.point_contact(Rx, Ry, E′)` takes reduced radii directly and broadcasts over arrays. Here
is the error of the fits for curvature ratios from 1 (a circular contact) to 1000 (a
near-line contact).
"""),
    checked(r"""
ratios = np.array([1.0, 2.0, 5.0, 10.0, 20.0, 33.0, 50.0, 100.0, 200.0, 500.0, 1000.0])
pc = rl.point_contact(Rx=1e-3, Ry=1e-3 * ratios, effective_modulus=E_eff)
(k_ex, F_ex, E_ex), (k_bh, F_bh, E_bh) = pc.exact, pc.approximate
err_K = pc.stiffness_approximate / pc.stiffness_exact - 1

print(f"{'α_r':>7s} {'k exact':>9s} {'k B–H':>9s} {'err k %':>8s} {'err F %':>8s} "
      f"{'err E %':>8s} {'err K %':>8s}")
for r, ke, kb, fe, fb, ee, eb, eK in zip(ratios, k_ex, k_bh, F_ex, F_bh, E_ex, E_bh, err_K):
    print(f"{r:7.0f} {ke:9.4f} {kb:9.4f} {100 * (kb / ke - 1):+8.2f} {100 * (fb / fe - 1):+8.2f} "
          f"{100 * (eb / ee - 1):+8.2f} {100 * eK:+8.2f}")
"""),
    md(r"""
How to read the table:

* At $\alpha_r = 1$ (a ball on a flat plate, or two equal crossed cylinders) the exact answer is
  $k = 1$, $\mathcal{F} = \mathcal{E} = \pi/2$. The fits give 1.0339, 1.5277 and 1.5971, and
  $K$ comes out 8.7 % too high.
* Between $\alpha_r \approx 3$ and $\approx 25$ the $K$ error stays within ±1 %, and up to
  $\alpha_r \approx 35$ it stays below 2 %. Ordinary deep-groove contacts lie in this range:
  conformity 0.52–0.54 gives $\alpha_r \approx 10$–35, and the 6206 has 32.9 (inner) and 21.4
  (outer). Here the errors of $k$, $\mathcal{F}$ and $\mathcal{E}$ partly cancel in $K$.
* Beyond $\alpha_r \approx 50$ the fitted $k$ runs away from the exact one (+6 % at 100,
  +23 % at 1000), and $K$ follows (+6 % at 100, +21 % at 1000). A curve fit should not be used
  outside the range it was fitted on. The exact solution costs a few Newton steps, so rotorlab
  uses it by default.
"""),
    code(r"""
r_plot = np.logspace(0, 3, 200)
pc_plot = rl.point_contact(Rx=1e-3, Ry=1e-3 * r_plot, effective_modulus=E_eff)
fig = go.Figure()
names = ("ellipticity k", "first kind ℱ", "second kind ℰ")
for i, name in enumerate(names):
    fig.add_scatter(x=r_plot, y=100 * (pc_plot.approximate[i] / pc_plot.exact[i] - 1), name=name)
fig.add_scatter(x=r_plot, y=100 * (pc_plot.stiffness_approximate / pc_plot.stiffness_exact - 1),
                name="stiffness K", line=dict(width=3))
fig.add_vrect(x0=inner.curvature_ratio * 0.98, x1=inner.curvature_ratio * 1.02, opacity=0.3,
              line_width=0, fillcolor="grey", annotation_text="6206 inner", annotation_position="top")
fig.update_layout(title="Brewe–Hamrock curve fits: error against the exact Hertz solution",
                  xaxis=dict(type="log", title="curvature ratio α<sub>r</sub> = R<sub>y</sub>/R<sub>x</sub>"),
                  yaxis=dict(title="fit − exact (%)"), template="simple_white", height=420)
fig.show()
"""),
    md(r"""
### 3.3 The contact under a ball load of 200 N

`PointContact.under_load(W)` returns the semi-axes, the maximum pressure and the approach. It
accepts an array of loads too.
"""),
    checked(r"""
W = 200.0
print(f"ball load W = {W:.0f} N{'':17s}{'inner':>10s}  {'outer':>10s}")
loaded = {c.race: c.under_load(W) for c in (inner, outer)}
table = [
    ("semi-major axis a (mm)", lambda u, c: f"{rl.to_mm(u.semi_major):10.4f}"),
    ("semi-minor axis b (mm)", lambda u, c: f"{rl.to_mm(u.semi_minor):10.4f}"),
    ("a/b (equals k)", lambda u, c: f"{u.semi_major / u.semi_minor:10.4f}"),
    ("contact area πab (mm²)", lambda u, c: f"{u.area * 1e6:10.4f}"),
    ("max pressure p0 (MPa)", lambda u, c: f"{u.max_pressure / 1e6:10.1f}"),
    ("mean pressure (MPa)", lambda u, c: f"{u.mean_pressure / 1e6:10.1f}"),
    ("approach δ (µm)", lambda u, c: f"{u.deflection * 1e6:10.4f}"),
    ("(W/K)^(2/3) (µm)", lambda u, c: f"{(W / c.stiffness) ** (2 / 3) * 1e6:10.4f}"),
    ("tangent stiffness (N/µm)",
     lambda u, c: f"{1.5 * c.stiffness ** (2 / 3) * W ** (1 / 3) * 1e-6:10.2f}"),
]
for label, fmt in table:
    print(f"{label:34s}{fmt(loaded['inner'], inner)}  {fmt(loaded['outer'], outer)}")
"""),
    md(r"""
The ellipse is long and thin: about 1.7 mm by 0.18 mm at the inner race, for a ball of
10 mm. The inner contact has the smaller area and takes the higher pressure. That is one
reason inner races tend to spall first. The approach from the semi-axis formula and the one from
$W = K\delta^{3/2}$ agree, as they must.

### 3.4 Load–deflection curves and the ball in series
"""),
    checked(r"""
K_i, K_o = inner.stiffness, outer.stiffness
K_ball = rl.series_stiffness(K_i, K_o)
print(f"K_inner = {K_i * TO_N_MM15:.4e}  K_outer = {K_o * TO_N_MM15:.4e}  "
      f"K_ball (series) = {K_ball * TO_N_MM15:.4e} N/mm^1.5")
print(f"rl.ball_stiffness(b) = {rl.ball_stiffness(b) * TO_N_MM15:.4e} N/mm^1.5 (exact), "
      f"{rl.ball_stiffness(b, method='brewe-hamrock') * TO_N_MM15:.4e} (Brewe–Hamrock)")
print(f"the sum K_i + K_o would be {(K_i + K_o) * TO_N_MM15:.4e} N/mm^1.5: "
      f"{(K_i + K_o) / K_ball:.2f} times too stiff")
for W in (50.0, 200.0, 1000.0):
    d_i = inner.under_load(W).deflection
    d_o = outer.under_load(W).deflection
    print(f"W = {W:6.0f} N: δ_i + δ_o = {(d_i + d_o) * 1e6:7.4f} µm, "
          f"(W/K_ball)^(2/3) = {(W / K_ball) ** (2 / 3) * 1e6:7.4f} µm")
"""),
    code(r"""
delta = np.linspace(0.0, 20e-6, 201)                      # m
fig = go.Figure()
fig.add_scatter(x=delta * 1e6, y=inner.load_at(delta), name="inner contact")
fig.add_scatter(x=delta * 1e6, y=outer.load_at(delta), name="outer contact")
fig.add_scatter(x=delta * 1e6, y=K_ball * delta**1.5, name="ball (contacts in series)",
                line=dict(width=3))
fig.add_scatter(x=delta * 1e6, y=(K_i + K_o) * delta**1.5, name="K<sub>i</sub> + K<sub>o</sub> (wrong)",
                line=dict(dash="dot"))
fig.update_layout(title="6206: Hertz load–deflection W = K δ<sup>1.5</sup>",
                  xaxis_title="approach δ (µm)", yaxis_title="ball load W (N)",
                  template="simple_white", height=420)
fig.show()
"""),
    md(r"""
## 4 The thesis's Table 4.7

The thesis lists $K_{inner} = 9.2201\times10^5$ and $K_{outer} = 9.6880\times10^5$
N/mm<sup>1.5</sup> (printed as "N/mm") for the 6206. It says they come from eq. 3.18, i.e.
from the Brewe–Hamrock fits, with the geometry of Table 4.6 (α = 0.2 rad) and, one assumes,
the steel of Table 4.2 (E = 200 GPa, ν = 0.29). We redo the calculation.
"""),
    checked(r"""
THESIS = {"inner": 9.2201e5, "outer": 9.6880e5}   # Table 4.7, N/mm^1.5


def table_47(bearing, method):
    return {race: rl.hertz_contact(bearing, race=race, method=method).stiffness * TO_N_MM15
            for race in THESIS}


steel_210 = rl.Material(youngs_modulus=210e9, poisson_ratio=0.29, density=7820.0, name="E = 210 GPa")
cases = [
    ("Table 4.2 steel (200 GPa, ν 0.29), B–H", rl.bearing("6206"), "brewe-hamrock"),
    ("Table 4.2 steel (200 GPa, ν 0.29), exact", rl.bearing("6206"), "exact"),
    ("E = 210 GPa, ν 0.29, B–H", rl.bearing("6206", material=steel_210), "brewe-hamrock"),
    ("E = 210 GPa, ν 0.29, exact", rl.bearing("6206", material=steel_210), "exact"),
    ("Table 4.2 steel, α = 0, B–H", rl.bearing("6206", contact_angle=0.0), "brewe-hamrock"),
]
print(f"{'case':42s} {'K_inner':>10s} {'vs thesis':>9s} {'K_outer':>10s} {'vs thesis':>9s}")
print(f"{'thesis Table 4.7':42s} {THESIS['inner']:10.4e} {'':9s} {THESIS['outer']:10.4e}")
results = {}
for label, bearing_, method in cases:
    K = results[label] = table_47(bearing_, method)
    print(f"{label:42s} {K['inner']:10.4e} {100 * (K['inner'] / THESIS['inner'] - 1):+8.2f}% "
          f"{K['outer']:10.4e} {100 * (K['outer'] / THESIS['outer'] - 1):+8.2f}%")
"""),
    md(r"""
Is the gap the same for both contacts? A constant factor would point at $E'$, since
$K \propto E'$ and nothing else in $K$ is common to both races.
"""),
    checked(r"""
base = results["Table 4.2 steel (200 GPa, ν 0.29), B–H"]
f_i, f_o = THESIS["inner"] / base["inner"], THESIS["outer"] / base["outer"]
print(f"thesis / rotorlab (200 GPa, B–H): inner {f_i:.5f}, outer {f_o:.5f}, "
      f"spread {abs(f_i - f_o) / f_i:.1e}")
print(f"E that reproduces Table 4.7 (ν = 0.29): inner {200 * f_i:.1f} GPa, outer {200 * f_o:.1f} GPa")
nu_fit = math.sqrt(1 - (1 - 0.29**2) / f_i)
print(f"ν that would do it with E = 200 GPa instead: {nu_fit:.3f} (not a steel value)")
alpha0 = results["Table 4.2 steel, α = 0, B–H"]
g_i, g_o = THESIS["inner"] / alpha0["inner"], THESIS["outer"] / alpha0["outer"]
print(f"with α = 0 the two factors are {g_i:.5f} and {g_o:.5f}: spread {abs(g_i - g_o) / g_i:.1e}")
exact = results["Table 4.2 steel (200 GPa, ν 0.29), exact"]
print(f"exact vs Brewe–Hamrock: inner {100 * (exact['inner'] / base['inner'] - 1):+.2f} %, "
      f"outer {100 * (exact['outer'] / base['outer'] - 1):+.2f} %")
K_ball_thesis = rl.series_stiffness(THESIS["inner"], THESIS["outer"])
print(f"one ball from the thesis values: K = {K_ball_thesis:.4e} N/mm^1.5 "
      f"(the 'summation' of the text would give {THESIS['inner'] + THESIS['outer']:.4e})")
"""),
    md(r"""
**What we find.**

* With the thesis's own material (Table 4.2: E = 200 GPa, ν = 0.29) and its α = 0.2 rad, the
  Brewe–Hamrock stiffnesses are $K_{inner} = 8.772\times10^5$ and
  $K_{outer} = 9.218\times10^5$ N/mm<sup>1.5</sup>. Both are 4.9 % below Table 4.7 (−4.86 %,
  −4.85 %); put the other way, the thesis values are 5.10 % higher. The factor is the **same** for both contacts
  to within $2\times10^{-5}$.
* Only the contact modulus $E'$ scales both contacts by one factor. With **E = 210 GPa**
  (ν = 0.29) the thesis numbers come out to within 0.1 % (−0.10 %, −0.10 %). The exact fit is
  E ≈ 210.2 GPa. Changing ν instead would need ν ≈ 0.36, which is not a steel value. So the
  thesis most likely used E ≈ 210 GPa for the contacts, a common handbook value for steel,
  and not the 200 GPa of its Table 4.2. The text does not say; this is an inference from the
  numbers.
* The contact angle leaves a fingerprint too. With α = 0 the two ratios differ by about
  $10^{-3}$, fifty times more than with α = 0.2 rad. So Table 4.7 was most likely computed
  with α = 0.2 rad, as Table 4.6 says. (The thesis is right that α barely changes $K$: by
  less than 0.1 % here.) The raceway radii of Table 4.6 enter only through $d_m = R_{in} + R_{out}$, so
  their swap in print cannot have affected Table 4.7.
* The **exact** Hertz solution is 1.66 % (inner) and 0.56 % (outer) below the fits here. That
  difference is small next to the 5 % from the modulus, but it is not zero.
* In N/m<sup>1.5</sup> the thesis values are $2.92\times10^{10}$ and $3.06\times10^{10}$. One
  ball (inner and outer contacts in series) has $K \approx 3.34\times10^5$ N/mm<sup>1.5</sup>,
  not the sum $1.89\times10^6$.
"""),
    md(r"""
## 5 Exercises

**Exercise 1: conformity.** Change the groove radii of the 6206 (both races) to conformities
$f = r/D$ = 0.51, 0.52, 0.53, 0.54. Use `rl.bearing("6206", inner_groove_radius=..., outer_groove_radius=...)`.
For each, print the inner-contact curvature ratio, the exact $K$ and the maximum pressure under
200 N. Which way do $K$ and $p_0$ move as the groove opens up, and why? Why don't bearing
makers use $f = 0.505$?

<details><summary>Solution</summary>

```python
for f in (0.51, 0.52, 0.53, 0.54):
    r = f * 9.96e-3
    c = rl.hertz_contact(rl.bearing("6206", inner_groove_radius=r, outer_groove_radius=r), "inner")
    print(f"f = {f:.2f}: α_r = {c.curvature_ratio:6.2f}, K = {c.stiffness * TO_N_MM15:.3e} N/mm^1.5, "
          f"p0(200 N) = {c.under_load(200.0).max_pressure / 1e6:6.0f} MPa")
```

```
f = 0.51: α_r =  64.74, K = 1.109e+06 N/mm^1.5, p0(200 N) =   1100 MPa
f = 0.52: α_r =  33.00, K = 8.639e+05 N/mm^1.5, p0(200 N) =   1263 MPa
f = 0.53: α_r =  22.43, K = 7.517e+05 N/mm^1.5, p0(200 N) =   1371 MPa
f = 0.54: α_r =  17.14, K = 6.837e+05 N/mm^1.5, p0(200 N) =   1454 MPa
```

A more open groove ($f$ up) shortens $R_y$. The ellipse gets shorter ($k$ drops) and smaller,
so the contact gets softer and the pressure rises: from $f$ = 0.51 to 0.54, $K$ falls by 38 %
and $p_0$ rises by 32 %. A close-fitting groove is stiffer and less stressed. But the ball then
rolls on a long ellipse, and different points across it would need different rolling radii.
The result is more differential slip, friction and heat, and a groove that is hard to make
accurately. About 0.52 is the usual compromise (thesis §3.1.1.2).

</details>

**Exercise 2: a ball on a flat plate.** For $\alpha_r = 1$ show that
$K = \pi k E'\sqrt{R\mathcal{E}/(4.5\mathcal{F}^3)}$ reduces to Hertz's classical
$W = \tfrac43 E^*\sqrt{r}\,\delta^{3/2}$ for a sphere of radius $r$ on a flat. Here
$E^* = E'/2$. Watch out: the $R$ of this notebook is the *curvature-sum* radius, not the sphere
radius. Check the claim with `rl.point_contact` for a 10 mm ball, and give the error of the
Brewe–Hamrock fits there.

<details><summary>Solution</summary>

With $k = 1$ and $\mathcal{F} = \mathcal{E} = \pi/2$:
$K = \pi E' \sqrt{R/(4.5\,(\pi/2)^2)} = 2E'\sqrt{R/4.5}$. For a sphere on a flat,
$R_x = R_y = r$, so $R = r/2$ and $K = 2E'\sqrt{r/9} = \tfrac23 E'\sqrt r = \tfrac43 E^*\sqrt r$.

```python
r = 5e-3
c = rl.point_contact(Rx=r, Ry=r, effective_modulus=E_eff)
print(c.exact)                                   # (1.0, 1.5707963..., 1.5707963...)
print(c.stiffness_exact, 2 / 3 * E_eff * math.sqrt(r))   # both 1.0294e10 N/m^1.5
print(c.stiffness_approximate / c.stiffness_exact - 1)   # +0.087: the fit is 8.7 % too stiff
```

</details>

**Exercise 3: what load is "too much"?** ISO 76 defines the basic static load rating $C_0$ of a
radial ball bearing as the radial load that raises the contact pressure at the most heavily
loaded contact to 4200 MPa. (1) What ball load $Q_{max}$ raises $p_0$ at the inner contact of
the 6206 to 4200 MPa? Use $p_0 \propto W^{1/3}$ and one call of `under_load`. (2) What is the
outer-race pressure at that load? (3) Stribeck's rule $Q_{max} \approx 5F_r/(Z\cos\alpha)$
converts it into a radial bearing load. Compare it with the catalogue $C_0$ = 11.3 kN
(Table 4.1).

<details><summary>Solution</summary>

```python
p0_200 = inner.under_load(200.0).max_pressure
Q = 200.0 * (4200e6 / p0_200) ** 3
print(f"Q_max = {Q:.0f} N")                                                    # 7336 N
print(f"outer p0 = {outer.under_load(Q).max_pressure / 1e6:.0f} MPa")          # 3454 MPa
print(f"F_r = {Q * b.n_balls * math.cos(b.contact_angle) / 5 / 1e3:.1f} kN")   # 12.9 kN
```

The inner contact is the critical one (4200 MPa against 3454 MPa at the outer race). The
estimate of 12.9 kN is 14 % above the catalogue's 11.3 kN. That is good agreement for a
two-line calculation. The rating follows ISO 76's own conventions: its constants for the
material and the groove conformity, and the real clearance. Check that the ball load is
nearly 37 times the 200 N of §3.3, while the pressure has only risen 3.3 times.

</details>

**Exercise 4: reverse-engineer Table 4.7.** Use only the fact that $K \propto E'$ and one
rotorlab call. What contact modulus $E'$ did the thesis's Table 4.7 use? What E is that for
ν = 0.29? What would it be for ν = 0.30?

<details><summary>Solution</summary>

```python
K_200 = rl.hertz_contact(b, "inner", method="brewe-hamrock").stiffness * TO_N_MM15
E_eff_thesis = E_eff * THESIS["inner"] / K_200
print(f"E' = {E_eff_thesis / 1e9:.1f} GPa")                        # 229.5 GPa
for nu in (0.29, 0.30):
    print(f"ν = {nu}: E = {E_eff_thesis * (1 - nu**2) / 1e9:.1f} GPa")   # 210.2 / 208.9 GPa
```

The outer contact gives the same E′ to four digits, which is the point of §4. E ≈ 205–210 GPa
is what steel handbooks list. Table 4.2's 200 GPa is a rounder
number that evidently was not used for the contacts.

</details>
"""),
    md(r"""
## 6 Explore: the Hertz-contact app

Pick a catalogue bearing or edit its geometry and material. Set the ball load, and watch the
two contact ellipses (to scale), the pressure and the load–deflection curves. Switch between
the exact solution and the Brewe–Hamrock fits. Exercises 1 and 4 can be done here by moving
sliders.
"""),
    code(r"""
from rotorlab.ui import HertzContactApp

HertzContactApp().widget
"""),
]


# =============================================================================================
# 02 · Bearing kinematics
# =============================================================================================

KINEMATICS = [
    md(r"""
# 02 · Ball-bearing kinematics and defect frequencies

A ball bearing is a planetary gear made of balls. If the rings turn, the cage and the balls
turn at speeds fixed by the geometry. A local defect on a race or a ball is then struck at a
few characteristic frequencies, and these are what vibration analysts look for in a spectrum.
This notebook derives them for **any** inner- and outer-ring speeds. It checks them against the
thesis behind rotorlab (§3.1.1.2, §3.1.2.2, §4.1.2) and against the published Case Western
Reserve University (CWRU) bearing data. It also lists the lines a defect produces.

**Learning goals.** After this notebook you can

1. derive the cage speed and the ball spin from rolling without slip, for both rings turning;
2. compute FTF, BPFO, BPFI and BSF, and say when a tool's "ball" frequency means BSF and when
   it means 2×BSF;
3. use the identities BPFO + BPFI = Z·f<sub>r</sub> and BPFO = Z·FTF (outer ring fixed) to check
   numbers, and explain what changes when the outer ring rotates;
4. predict the harmonics and sidebands of an inner-race, outer-race and ball defect;
5. find the misprints in the thesis's kinematic equations.
"""),
    code(r"""
import math

import numpy as np
import plotly.graph_objects as go

import rotorlab as rl
"""),
    md(r"""
## 1 Theory

### 1.1 Rolling without slip

Ring speeds $f_i$, $f_o$ (Hz) are signed, with the same positive sense. A ball of diameter
$D$ runs on a pitch circle $d_m$ at contact angle $\alpha$. Write
$\gamma = D\cos\alpha/d_m$ (0.21 for the 6206). The contact points on the rings lie at radii
$\tfrac12(d_m \mp D\cos\alpha)$, so their surface speeds are (thesis eqs. 3.26–3.30)

$$v_i = \pi f_i\,(d_m - D\cos\alpha), \qquad v_o = \pi f_o\,(d_m + D\cos\alpha).$$

With no gross slip, the ball centre, and with it the cage, moves at the mean of the two:
$v_c = \tfrac12(v_i + v_o) = \pi f_c d_m$. This gives the **cage speed**

$$\boxed{\;f_c = \tfrac12\left[f_i(1-\gamma) + f_o(1+\gamma)\right]\;}$$

### 1.2 Ball spin

Now sit on the cage. The inner race passes the ball at $(f_i - f_c)$ on radius
$\tfrac12(d_m - D\cos\alpha)$, and the ball surface moves at $f_b$ on radius $D/2$. No slip
means $(f_c - f_i)(d_m - D\cos\alpha) = f_b D$. Since $f_c - f_i = \tfrac12(f_o - f_i)(1+\gamma)$,

$$\boxed{\;f_b = \frac{d_m}{2D}\,(1-\gamma^2)\,(f_o - f_i)\;}$$

This is the spin **relative to the cage**. It comes out negative for a turning inner ring: the
ball spins against it. The absolute spin is $f_c + f_b$.

### 1.3 The characteristic (defect) frequencies

Let $f_r = |f_i - f_o|$ be the speed of the rings relative to each other. This is the shaft
speed when the outer ring stands still.

| name | meaning | formula | × $f_r$ |
|---|---|---|---|
| FTF | fundamental train (cage) frequency | $\lvert f_c\rvert$ | $\tfrac12(1-\gamma)$ if $f_o = 0$ |
| BPFO | balls passing a point on the outer race | $Z\,\lvert f_c - f_o\rvert$ | $\tfrac{Z}{2}(1-\gamma)$ |
| BPFI | balls passing a point on the inner race | $Z\,\lvert f_i - f_c\rvert$ | $\tfrac{Z}{2}(1+\gamma)$ |
| BSF | a point on a ball meets the *same* race | $\lvert f_b\rvert$ | $\tfrac{d_m}{2D}(1-\gamma^2)$ |
| 2×BSF | a spall on a ball strikes inner **and** outer race | $2\lvert f_b\rvert$ | $\tfrac{d_m}{D}(1-\gamma^2)$ |

**BSF vs 2×BSF.** In one spin revolution a spot on a ball touches the outer race once and the
inner race once. A ball defect therefore makes impacts at **2×BSF**. Some tables print BSF,
others print 2×BSF, and both call it the "ball" or "rolling element" frequency. CWRU's
"rolling element" column is 2×BSF. rotorlab gives both, `bsf` and `bsf2`, and
`rl.defect_lines(..., "ball")` uses 2×BSF.

**Identities.** BPFO + BPFI $= Z f_r$, since $(f_c - f_o) + (f_i - f_c) = f_i - f_o$. With the
outer ring fixed, BPFO $= Z\cdot$FTF. The rule of thumb BPFO ≈ 0.4 Z f<sub>r</sub>,
BPFI ≈ 0.6 Z f<sub>r</sub> is the case γ ≈ 0.2.

**The load zone.** If the load is fixed in space (gravity, a belt pull), balls pass it at
$Z\lvert f_c\rvert$. This is the "ball passage" or varying-compliance frequency, and it exists
even in a perfect bearing. A defect on the rotating inner race passes through the load zone
once per inner-ring turn, so its impacts are amplitude-modulated at $f_i$, giving sidebands
BPFI ± $n f_i$. A ball defect is modulated at the cage speed (2×BSF ± $n$·FTF). An outer-race
defect is modulated only if the outer ring turns (BPFO ± $n f_o$).

**The contact angle** enters only through γ. A larger α means a smaller γ, so the cage and
BPFO go up and BPFI goes down. Under axial load a deep-groove bearing with clearance runs at
the free contact angle $\alpha_0 = \arccos\left(1 - P_d/(2A)\right)$, with
$A = (f_i + f_o - 1)D$ (`BallBearing.free_contact_angle`).
"""),
    md(r"""
## 2 Where the thesis text is wrong

| eq. | as printed | correct |
|---|---|---|
| 3.30 | $v_o = \frac{\pi n_o}{60}(d_m - d\cos\alpha)$ | $(d_m + d\cos\alpha)$, as in 3.27 |
| 3.33 | $n_m = \tfrac12[n_i(d_m - d\cos\alpha) + n_o(d_m + d\cos\alpha)]$ | divided by $d_m$: $n_m = [n_i(d_m - d\cos\alpha) + n_o(d_m + d\cos\alpha)]/(2d_m)$ |
| 3.35 | $n_R = \tfrac12(n_m - n_i)(d_m - d\cos\alpha)/d$ | from 3.34: $n_R = (n_m - n_i)(d_m - d\cos\alpha)/d$, without the ½¹ |
| 3.36 | $n_R = \tfrac12\frac{d_m}{d}(n_m - n_i)(1-\gamma)(1+\gamma)$ | after substituting $n_m$: $(n_o - n_i)$, not $(n_m - n_i)$¹ |
| 3.37 | $n_R = \tfrac12 \frac{d_m}{d} n_i \left(1 - \frac{d\cos\alpha}{d_m}\right)^2$ | $(1-\gamma)(1+\gamma) = 1 - \gamma^2$, not $(1-\gamma)^2$ (the spin is against $n_i$: negative) |
| 3.38–3.39 | BPF $= \frac{N_b}{120}[n_i(d_m - d\cos\alpha) + n_o(d_m + d\cos\alpha)]$ | divided by $d_m$. It is then $Z f_c$, the balls passing a point **fixed in space**, which equals BPFO only if $n_o = 0$ |
| 3.40–3.41 | BPFO, BPFI $= \frac{N_b}{120}(n_i - n_o)(d_m \mp d\cos\alpha)$ | divided by $d_m$: BPFO $= \frac{Z}{2} f_r (1-\gamma)$, BPFI $= \frac{Z}{2} f_r(1+\gamma)$ |
| 3.42 | BSF $= \frac{N_b}{120}\left[\frac{d_m}{d}(n_i - n_o)\left(\frac{1 - d\cos\alpha}{d_m}\right)^2\right]$ | no factor $N_b$, brackets fixed, $1-\gamma^2$: BSF $= \frac{d_m}{2d} f_r (1-\gamma^2)$. Say whether you mean BSF or 2×BSF |

¹ Found while writing this notebook; not listed in `NOTES.md`.
"""),
    md(r"""
## 3 The thesis 6206 at 1200 rpm

The thesis simulated its 6206 (outer ring fixed) at 1200 rpm in ADAMS. It reports BPF ≈ 71 Hz
with harmonics at 142, 213 … Hz and sidebands BPF ± n·FTF, and an FTF of 7.72 Hz. It gives the
BPF order (BPF / shaft speed) as 3.55 computed and 3.58 in the measured order map.
"""),
    checked(r"""
b = rl.bearing("6206")
f = rl.bearing_frequencies(b, inner_speed=rl.rpm(1200), outer_speed=0.0)


def print_table(freqs):
    print(f"{'':6s} {'meaning':26s} {'Hz':>9s} {'order':>8s}")
    for symbol, meaning, hz, order in freqs.table():
        print(f"{symbol:6s} {meaning:26s} {hz:9.3f} {order:8.4f}")


print(f"6206, inner ring 1200 rpm = {rl.rad_s_to_hz(rl.rpm(1200)):.1f} Hz, outer ring fixed, "
      f"α = {b.contact_angle} rad, γ = {f.diameter_ratio:.5f}")
print_table(f)
print(f"cage {f.cage_hz:+.3f} Hz, ball spin relative to cage {f.ball_spin_hz:+.3f} Hz, "
      f"absolute {f.cage_hz + f.ball_spin_hz:+.3f} Hz")
print(f"balls passing the fixed load: Z·|f_c| = {f.varying_compliance_hz:.3f} Hz")
"""),
    checked(r"""
thesis = {"BPF (Hz)": 71.0, "BPF order (computed)": 3.55, "BPF order (measured)": 3.58,
          "FTF (Hz)": 7.72}
ours = {"BPF (Hz)": f.bpfo, "BPF order (computed)": f.orders.bpfo,
        "BPF order (measured)": f.orders.bpfo, "FTF (Hz)": f.ftf}
print(f"{'':22s} {'thesis':>8s} {'rotorlab':>9s} {'diff':>7s}")
for key in thesis:
    print(f"{key:22s} {thesis[key]:8.2f} {ours[key]:9.3f} {100 * (thesis[key] / ours[key] - 1):+6.1f}%")
print(f"BPF / Z from the thesis's own BPF: 71 / {b.n_balls} = {71.0 / b.n_balls:.2f} Hz")
ftf_min = rl.bearing_frequencies(b, rl.rpm(1200), contact_angle=0.0).ftf
print(f"smallest FTF any contact angle allows (α = 0): {ftf_min:.3f} Hz")
"""),
    md(r"""
**Comments.**

* The BPF of 71 Hz is BPFO (outer ring fixed, so BPF = Z·FTF = BPFO). rotorlab gives
  70.90 Hz. The computed order 3.545 rounds to the thesis's 3.55.
* The **FTF of 7.72 Hz does not fit**. rotorlab gives 7.878 Hz, and the thesis's own BPF gives
  71/9 = 7.89 Hz by the identity BPFO = Z·FTF. 7.72 Hz is 2 % lower. No contact angle can
  explain it: FTF = ½ f<sub>r</sub>(1 − γ) is smallest at α = 0, and that is still
  7.835 Hz. Perhaps the simulated cage slipped. With rigid-link cages and a friction contact
  in ADAMS that is possible. But a 2 % slip would also pull the BPF down to 69.5 Hz, which
  the text does not report. More likely the 7.72 Hz was read off the sideband spacing of a
  spectrum with limited resolution, or is a slip of the pen. With the figure missing we cannot
  tell. Use 7.88 Hz.
* The **measured order 3.58** is 1 % above 3.545. The rig's bearing need not run at the
  0.2 rad of the model. §4 below shows that the free contact angle the C3 clearance allows
  (α₀ ≈ 0.318 rad) gives order 3.574, close to 3.58. A small speed-measurement error would do
  the same.
"""),
    md(r"""
## 4 The contact-angle effect

γ = D cos α / d<sub>m</sub> is the only place α enters. Sweep it from 0 to 40° (a
deep-groove bearing to a typical angular-contact bearing), and then ask which α gives the
measured order 3.58.
"""),
    checked(r"""
print(f"{'α (°)':>6s} {'γ':>8s} {'FTF':>7s} {'BPFO':>7s} {'BPFI':>7s} {'BSF':>7s} {'2×BSF':>7s}  (orders)")
for deg in (0, 5, 10, 11.46, 15, 20, 25, 30, 40):
    o = rl.bearing_frequencies(b, rl.rpm(1200), contact_angle=math.radians(deg))
    print(f"{deg:6.2f} {o.diameter_ratio:8.5f} {o.orders.ftf:7.4f} {o.orders.bpfo:7.4f} "
          f"{o.orders.bpfi:7.4f} {o.orders.bsf:7.4f} {o.orders.bsf2:7.4f}")

gamma_meas = 1 - 2 * 3.58 / b.n_balls                 # BPFO order = (Z/2)(1 − γ)
alpha_meas = math.acos(gamma_meas * b.pitch_diameter / b.ball_diameter)
alpha_free = b.free_contact_angle
o_free = rl.bearing_frequencies(b, rl.rpm(1200), contact_angle=alpha_free).orders
print(f"contact angle for the measured order 3.58: {alpha_meas:.3f} rad = {math.degrees(alpha_meas):.1f}°")
print(f"free contact angle from the clearance (P_d = {b.clearance * 1e6:.0f} µm, "
      f"A = {b.groove_center_distance * 1e3:.4f} mm): {alpha_free:.3f} rad = "
      f"{math.degrees(alpha_free):.1f}°  ->  BPFO order {o_free.bpfo:.4f}")
"""),
    code(r"""
alpha = np.radians(np.linspace(0.0, 40.0, 81))
orders = [rl.bearing_frequencies(b, rl.rpm(1200), contact_angle=a).orders for a in alpha]
fig = go.Figure()
for name, attr in (("BPFI", "bpfi"), ("2×BSF", "bsf2"), ("BPFO", "bpfo"), ("BSF", "bsf"),
                   ("FTF", "ftf")):
    fig.add_scatter(x=np.degrees(alpha), y=[getattr(o, attr) for o in orders], name=name)
fig.add_vline(x=math.degrees(b.contact_angle), line_dash="dot", annotation_text="thesis 0.2 rad")
fig.add_vline(x=math.degrees(b.free_contact_angle), line_dash="dash", annotation_text="free α₀")
fig.update_layout(title="6206: characteristic orders against contact angle",
                  xaxis_title="contact angle α (°)", yaxis_title="order (× shaft speed)",
                  template="simple_white", height=420)
fig.show()
"""),
    md(r"""
## 5 Check against the CWRU bearing data

The Case Western Reserve University Bearing Data Center publishes defect-frequency orders
(multiples of shaft speed) for the two SKF bearings of its test rig. These are the 6205-2RS JEM
at the drive end and the 6203-2RS JEM at the fan end. The catalogue rows take Z, D and d<sub>m</sub>
from the same page (α = 0). Their "rolling element" column is 2×BSF.
"""),
    checked(r"""
CWRU = {   # published orders: BPFI, BPFO, FTF, rolling element (= 2×BSF)
    "6205": {"BPFI": 5.4152, "BPFO": 3.5848, "FTF": 0.39828, "2×BSF": 4.7135},
    "6203": {"BPFI": 4.9469, "BPFO": 3.0530, "FTF": 0.3817, "2×BSF": 3.9874},
}
for name, published in CWRU.items():
    fb = rl.bearing_frequencies(rl.bearing(name), inner_speed=rl.rpm(1797))
    o = fb.orders
    ours = {"BPFI": o.bpfi, "BPFO": o.bpfo, "FTF": o.ftf, "2×BSF": o.bsf2}
    print(f"{name} ({'drive' if name == '6205' else 'fan'} end): {'CWRU':>8s} {'rotorlab':>9s} {'diff':>8s}")
    for key, value in published.items():
        print(f"   {key:6s}{'':12s} {value:8.5g} {ours[key]:9.5f} {100 * (ours[key] / value - 1):+7.3f}%")
    print(f"   (BSF itself: {o.bsf:.4f}; at 1797 rpm: BPFI {fb.bpfi:.2f} Hz, BPFO {fb.bpfo:.2f} Hz)")
"""),
    md(r"""
All agree within 0.02 %, that is, within a few units in the last published digit. The
remainders are probably because CWRU computed its orders from less-rounded dimensions than
the inch values it prints. If you compare a ball-fault spectrum with "BSF = 2.357" from another
tool, you look at the wrong line: the impacts repeat at 4.71 × f<sub>r</sub>.

## 6 When the outer ring turns

Wheel hubs, idler pulleys and planet gears turn the outer ring, and some machines turn both
rings. The formulas above hold for any signed $f_i, f_o$.
"""),
    checked(r"""
cases = [("inner 1200 rpm, outer fixed", rl.rpm(1200), 0.0),
         ("inner fixed, outer 1200 rpm", 0.0, rl.rpm(1200)),
         ("inner 1200, outer −600 rpm (counter-rotating)", rl.rpm(1200), rl.rpm(-600)),
         ("inner 1200, outer +600 rpm (co-rotating)", rl.rpm(1200), rl.rpm(600))]
print(f"{'case':46s} {'f_r':>6s} {'f_c':>8s} {'FTF':>7s} {'BPFO':>7s} {'BPFI':>8s} "
      f"{'BSF':>7s} {'spin':>8s} {'Z·|f_c|':>8s}")
for label, wi, wo in cases:
    q = rl.bearing_frequencies(b, inner_speed=wi, outer_speed=wo)
    print(f"{label:46s} {q.relative_hz:6.2f} {q.cage_hz:+8.3f} {q.ftf:7.3f} {q.bpfo:7.3f} "
          f"{q.bpfi:8.3f} {q.bsf:7.3f} {q.ball_spin_hz:+8.3f} {q.varying_compliance_hz:8.3f}")
"""),
    md(r"""
* BPFO, BPFI and BSF depend only on the relative speed $f_r$. With the outer ring turning at
  1200 rpm they are the same 70.90 / 109.10 / 44.10 Hz. Only the sign of the spin flips.
* The cage turns faster, $f_c = \tfrac12 f_o(1+\gamma) = 12.12$ Hz instead of 7.88 Hz.
  The balls therefore pass a load fixed in space at $Z f_c = 109.10$ Hz, which is now BPFI.
  This is why thesis eq. 3.39 (Z × cage speed) is "the BPF" only for a fixed outer ring.
* Co-rotating rings (1200 and +600 rpm) see only $f_r = 10$ Hz: every defect frequency halves
  and the cage turns at 13.94 Hz. Counter-rotating rings add up to $f_r = 30$ Hz.
* Careful with `.orders`. `orders.ftf` is the cage speed *relative to the outer ring*
  divided by $f_r$. With a turning outer ring that is not `ftf / f_r`: the table prints
  12.122 Hz next to order 0.3939, and 12.122/20 = 0.606.
"""),
    checked(r"""
fo = rl.bearing_frequencies(b, inner_speed=0.0, outer_speed=rl.rpm(1200))
print_table(fo)
print(f"ftf / f_r = {fo.ftf / fo.relative_hz:.4f}, but orders.ftf = {fo.orders.ftf:.4f}")
"""),
    md(r"""
## 7 Identities as checks

A few lines of arithmetic that any set of defect frequencies must satisfy. They are tier-2
tests in rotorlab's test suite too. Here they run over random speeds and all catalogue
bearings.
"""),
    checked(r"""
rng = np.random.default_rng(2010)
worst = {"BPFO + BPFI − Z·f_r": 0.0, "BPFO − Z·FTF (f_o = 0)": 0.0,
         "2×BSF − 2·BSF": 0.0, "BPFO − Z·|f_c − f_o|": 0.0}
for name in rl.catalogue():
    bb = rl.bearing(name)
    for wi, wo in rng.uniform(-400.0, 400.0, size=(50, 2)):
        q = rl.bearing_frequencies(bb, inner_speed=wi, outer_speed=wo)
        q0 = rl.bearing_frequencies(bb, inner_speed=wi, outer_speed=0.0)
        scale = bb.n_balls * q.relative_hz
        worst["BPFO + BPFI − Z·f_r"] = max(worst["BPFO + BPFI − Z·f_r"],
                                           abs(q.bpfo + q.bpfi - scale) / scale)
        worst["BPFO − Z·FTF (f_o = 0)"] = max(worst["BPFO − Z·FTF (f_o = 0)"],
                                              abs(q0.bpfo - bb.n_balls * q0.ftf) / q0.bpfo)
        worst["2×BSF − 2·BSF"] = max(worst["2×BSF − 2·BSF"], abs(q.bsf2 - 2 * q.bsf) / q.bsf2)
        worst["BPFO − Z·|f_c − f_o|"] = max(
            worst["BPFO − Z·|f_c − f_o|"],
            abs(q.bpfo - bb.n_balls * abs(q.cage_hz - q.outer_hz)) / q.bpfo)
print(f"catalogue: {', '.join(rl.catalogue())}; 50 random (f_i, f_o) pairs each")
for key, value in worst.items():
    print(f"{key:26s} max relative error < 1e-12: {value < 1e-12}")
"""),
    md(r"""
## 8 Defect lines: harmonics and sidebands

`rl.defect_lines(freqs, defect, n_harmonics=..., n_sidebands=...)` lists the lines that a
localised defect produces under a load fixed in space. The inner race gives n·BPFI ± j·f<sub>i</sub>.
The outer race gives n·BPFO, with ± j·f<sub>o</sub> only if the outer ring turns. A ball gives
n·2×BSF ± j·FTF, and the cage n·FTF.
"""),
    checked(r"""
def print_lines(lines):
    print(f"{lines.defect} defect: fundamental {lines.fundamental_name} = {lines.fundamental_hz:.3f} Hz, "
          f"modulation {lines.modulation_name or '—'} = {lines.modulation_hz:.3f} Hz")
    for hz, label in zip(lines.frequency_hz, lines.label):
        print(f"   {hz:9.3f} Hz  {label}")


print_lines(rl.defect_lines(f, "inner", n_harmonics=3, n_sidebands=2))
"""),
    checked(r"""
for defect in ("outer", "ball"):
    print_lines(rl.defect_lines(f, defect, n_harmonics=3, n_sidebands=2))
print_lines(rl.defect_lines(fo, "outer", n_harmonics=2, n_sidebands=1))   # outer ring turning
"""),
    code(r"""
fig = go.Figure()
for defect, color in (("outer", "#1f77b4"), ("inner", "#d62728"), ("ball", "#2ca02c")):
    lines = rl.defect_lines(f, defect, n_harmonics=3, n_sidebands=2, max_frequency=400.0)
    height = np.where(lines.sideband == 0, 1.0, 0.5 ** np.abs(lines.sideband))
    x = np.repeat(lines.frequency_hz, 3)
    y = np.column_stack([np.zeros_like(height), height, np.full_like(height, np.nan)]).ravel()
    fig.add_scatter(x=x, y=y, mode="lines", name=f"{defect} defect", line=dict(color=color),
                    hovertext=np.repeat(lines.label, 3), hoverinfo="x+text")
fig.update_layout(title="6206 at 1200 rpm: where defect lines fall (heights are schematic)",
                  xaxis_title="frequency (Hz)", yaxis=dict(title="relative level", showticklabels=False),
                  template="simple_white", height=400)
fig.show()
"""),
    md(r"""
## 9 Exercises

**Exercise 1: which defect?** An envelope spectrum from the CWRU drive end (6205) at 1797 rpm
shows a peak at 162.2 Hz with sidebands 29.9 Hz either side, and a second harmonic at 324.4 Hz.
Which component is damaged? What spacing would you expect if it were the ball instead?

<details><summary>Solution</summary>

```python
fd = rl.bearing_frequencies(rl.bearing("6205"), inner_speed=rl.rpm(1797))
print(f"f_r {fd.inner_hz:.2f}  BPFI {fd.bpfi:.2f}  BPFO {fd.bpfo:.2f}  2×BSF {fd.bsf2:.2f}  FTF {fd.ftf:.2f} Hz")
# f_r 29.95  BPFI 162.19  BPFO 107.36  2×BSF 141.17  FTF 11.93 Hz
```

162.2 Hz is BPFI, and sidebands at ± f<sub>r</sub> = 29.95 Hz are the inner race turning through
the load zone, so the inner race is damaged. A ball spall would give 141.2 Hz with sidebands
at ± FTF = 11.9 Hz.

</details>

**Exercise 2: the identities.** (a) Show from the formulas of §1.3 that
BPFO + BPFI = Z·f<sub>r</sub> for any ring speeds. (b) With the inner ring fixed and the outer
ring turning, which characteristic frequency equals Z·|f<sub>c</sub>|? (c) So what does the
thesis's eq. 3.39 ("BPF = cage speed × number of balls") measure in a wheel hub?

<details><summary>Solution</summary>

(a) BPFO + BPFI $= Z(|f_c - f_o| + |f_i - f_c|)$. Since $f_c$ is a weighted mean of $f_i$ and
$f_o$ with positive weights $(1\mp\gamma)/2$, it lies between them. Both differences then have
the same sign, and the sum is $Z|f_i - f_o| = Z f_r$.

(b) With $f_i = 0$: $Z|f_c| = Z|f_i - f_c|$ = BPFI.

(c) Eq. 3.39 (divided by $d_m$) is $Z f_c$, the balls passing a point fixed in space. In a
wheel hub with a fixed load that is the varying-compliance frequency, and it coincides with
BPFI. An outer-race defect in the hub shows up at BPFO with sidebands at ± f<sub>o</sub>.

```python
q = rl.bearing_frequencies(rl.bearing("6206"), inner_speed=0.0, outer_speed=rl.rpm(1200))
print(q.varying_compliance_hz, q.bpfi)      # 109.0985... 109.0985...
```

</details>

**Exercise 3: an idler pulley.** A 6203 runs in an idler pulley: the inner ring sits on a fixed
axle, the outer ring turns at 900 rpm, and the belt load is fixed in space. List the lines of
an outer-race defect and of an inner-race defect (2 harmonics, ±1 sideband). Which one has
sidebands now, and why?

<details><summary>Solution</summary>

```python
qp = rl.bearing_frequencies(rl.bearing("6203"), inner_speed=0.0, outer_speed=rl.rpm(900))
for defect in ("outer", "inner"):
    lines = rl.defect_lines(qp, defect, n_harmonics=2, n_sidebands=1)
    print(defect, [f"{h:.2f}" for h in lines.frequency_hz])
# outer ['30.80', '45.80', '60.80', '76.59', '91.59', '106.59']
# inner ['74.20', '148.41']
```

Now the outer race carries the defect through the fixed load zone once per outer-ring turn,
so BPFO = 45.80 Hz gets sidebands at ± f<sub>o</sub> = 15 Hz. The inner race stands still, so a
defect on it sits in the load zone (or out of it) all the time: BPFI = 74.20 Hz appears with
no sidebands. This is the mirror image of the usual shaft-driven case.

</details>

**Exercise 4: contact angle from a measured order.** The thesis measured a BPF order of 3.58
on its rig. (a) What contact angle would make the kinematic BPFO order 3.58? (b) Compare it
with the free contact angle of the 6206's C3 clearance. (c) How big would a speed error of the
tachometer have to be to explain the 1 % instead?

<details><summary>Solution</summary>

(a) $\tfrac{Z}{2}(1-\gamma) = 3.58$ gives $\gamma = 0.2044$ and
$\cos\alpha = \gamma d_m/D = 0.944$, so α = 0.336 rad = 19.2° (§4).

(b) `b.free_contact_angle` = 0.318 rad = 18.2°, giving order 3.574. The axially loaded
bearing's own clearance explains the measured 3.58 to within 0.2 %. The thesis does not say
whether the rig's bearings carried any axial load.

(c) 3.58/3.545 − 1 = 1.0 %. At 1200 rpm that is a tachometer reading 12 rpm low. Two
explanations fit the one number, and you need a second line (e.g. BPFI or FTF from the same
spectrum) to choose between them.

```python
print(rl.bearing_frequencies(b, rl.rpm(1200), contact_angle=b.free_contact_angle).orders.bpfo)  # 3.5744
```

</details>
"""),
    md(r"""
## 10 Explore: the kinematics app

Set the inner- and outer-ring speeds (negative values turn the other way) and the contact
angle. Watch the rings, the cage and the balls roll, read the frequencies and orders, and see
where a defect's harmonics and sidebands fall. Exercises 2 and 3 can be done here by moving
sliders.
"""),
    code(r"""
from rotorlab.ui import BearingKinematicsApp

BearingKinematicsApp().widget
"""),
]


# =============================================================================================

def notebook(cells, prefix: str):
    nb = new_notebook(cells=cells)
    for i, cell in enumerate(nb.cells):  # stable ids: regenerating gives no spurious diff
        cell.id = f"{prefix}-{i:02d}"
    nb.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    nb.metadata["language_info"] = {"name": "python"}
    return nb


def execute(nb, path: Path):
    from nbclient import NotebookClient

    client = NotebookClient(nb, timeout=600, kernel_name="python3", record_timing=False,
                            store_widget_state=False,
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    return nb


def strip(nb):
    """Drop widget state and every output except those of NBVAL_CHECK_OUTPUT cells."""
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        cell.metadata.pop("execution", None)
        if not cell.source.startswith(CHECK):
            cell.outputs = []
            cell.execution_count = None
    return nb


def build(notebooks: dict, description: str, argv=None) -> int:
    """Command line of every generator: build each {file name: cells} notebook, execute it
    (unless --no-execute), strip widget state and unchecked outputs, validate, write."""
    parser = argparse.ArgumentParser(description=description.splitlines()[0])
    parser.add_argument("--no-execute", action="store_true", help="write without outputs")
    args = parser.parse_args(argv)
    NOTEBOOKS.mkdir(exist_ok=True)
    for name, cells in notebooks.items():
        path = NOTEBOOKS / name
        nb = notebook(copy.deepcopy(cells), name[:2])
        if not args.no_execute:
            nb = execute(nb, path)
        nb = strip(nb)
        nbformat.validate(nb)
        nbformat.write(nb, path)
        print(f"wrote {path.relative_to(ROOT)} ({path.stat().st_size / 1024:.0f} kB)")
    return 0


def main(argv=None):
    return build({"01_hertz_contact.ipynb": HERTZ, "02_bearing_kinematics.ipynb": KINEMATICS},
                 __doc__, argv)


if __name__ == "__main__":
    sys.exit(main())
