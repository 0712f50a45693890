"""The pieces a lecturer draws on the board, as plotly traces and annotations, to scale.

The course's drawings (``*_drawing`` builders in the topic modules: the bearing with its
symbols, the contact ellipse, the Jeffcott rotor, the overhung disc, the rig, the load zone)
are made of these: a drawing is a :class:`Sketch` of line traces, filled shapes and labels in
the drawing's own length unit, turned into a figure with equal axis scales and no axes. The
pieces compute only geometry (where a spring's zigzag goes); the physics a drawing shows comes
from the model it is given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import plotly.graph_objects as go

from .theme import COLORS, FONT, apply_theme

INK = "#222831"
HATCH = "#8a8f98"


@dataclass
class Sketch:
    """A drawing being built: traces, annotations; :meth:`figure` finishes it."""

    traces: list = field(default_factory=list)
    annotations: list = field(default_factory=list)

    # ------------------------------------------------------------------ lines and shapes
    def line(self, x, y, *, color: str = INK, width: float = 2.0, dash: str | None = None,
             name: str = "") -> Sketch:
        """A polyline through the points (x, y)."""
        self.traces.append(go.Scatter(x=list(np.asarray(x, float)), y=list(np.asarray(y, float)),
                                      mode="lines", name=name, hoverinfo="skip",
                                      line=dict(color=color, width=width, dash=dash)))
        return self

    def polygon(self, x, y, *, fill: str, color: str = INK, width: float = 1.5,
                opacity: float = 1.0, name: str = "") -> Sketch:
        """A closed, filled polygon."""
        x, y = list(np.asarray(x, float)), list(np.asarray(y, float))
        self.traces.append(go.Scatter(x=x + x[:1], y=y + y[:1], mode="lines", fill="toself",
                                      fillcolor=fill, opacity=opacity, name=name,
                                      hoverinfo="skip", line=dict(color=color, width=width)))
        return self

    def rectangle(self, x0: float, y0: float, x1: float, y1: float, *, fill: str,
                  color: str = INK, width: float = 1.5, name: str = "") -> Sketch:
        """An axis-aligned filled rectangle between corners (x0, y0) and (x1, y1)."""
        return self.polygon([x0, x1, x1, x0], [y0, y0, y1, y1], fill=fill, color=color,
                            width=width, name=name)

    def circle(self, xc: float, yc: float, r: float, *, fill: str | None = None,
               color: str = INK, width: float = 1.5, dash: str | None = None,
               name: str = "") -> Sketch:
        """A circle of radius r about (xc, yc), filled if ``fill`` is given."""
        return self.ellipse(xc, yc, r, r, fill=fill, color=color, width=width, dash=dash,
                            name=name)

    def ellipse(self, xc: float, yc: float, a: float, b: float, *, angle: float = 0.0,
                fill: str | None = None, color: str = INK, width: float = 1.5,
                dash: str | None = None, name: str = "") -> Sketch:
        """An ellipse of semi-axes a (along ``angle``, rad) and b about (xc, yc)."""
        t = np.linspace(0.0, 2 * math.pi, 121)
        u, v = a * np.cos(t), b * np.sin(t)
        x = xc + u * math.cos(angle) - v * math.sin(angle)
        y = yc + u * math.sin(angle) + v * math.cos(angle)
        if fill is None:
            return self.line(x, y, color=color, width=width, dash=dash, name=name)
        return self.polygon(x[:-1], y[:-1], fill=fill, color=color, width=width, name=name)

    def arc(self, xc: float, yc: float, r: float, start: float, stop: float, *,
            color: str = INK, width: float = 1.5, dash: str | None = None) -> Sketch:
        """A circular arc from angle ``start`` to ``stop`` (rad, counter-clockwise)."""
        t = np.linspace(start, stop, max(8, int(abs(stop - start) / (math.pi / 60))))
        return self.line(xc + r * np.cos(t), yc + r * np.sin(t), color=color, width=width,
                         dash=dash)

    # ------------------------------------------------------------------ machine elements
    def spring(self, x0: float, y0: float, x1: float, y1: float, *, coils: int = 5,
               amplitude: float | None = None, color: str = INK, width: float = 1.5) -> Sketch:
        """A zigzag spring from (x0, y0) to (x1, y1): straight ends of 15 % each."""
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0:
            raise ValueError("spring: the two ends coincide")
        amp = 0.12 * length if amplitude is None else amplitude
        s = np.concatenate([[0.0, 0.15], np.linspace(0.15, 0.85, 2 * coils + 1)[1:-1],
                            [0.85, 1.0]])
        n = np.zeros_like(s)
        n[2:-2] = amp * np.where(np.arange(len(s) - 4) % 2 == 0, 1.0, -1.0)
        ux, uy = (x1 - x0) / length, (y1 - y0) / length
        return self.line(x0 + s * (x1 - x0) - n * uy, y0 + s * (y1 - y0) + n * ux,
                         color=color, width=width)

    def damper(self, x0: float, y0: float, x1: float, y1: float, *, size: float | None = None,
               color: str = INK, width: float = 1.5) -> Sketch:
        """A dashpot from (x0, y0) to (x1, y1): a rod entering an open cylinder."""
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0:
            raise ValueError("damper: the two ends coincide")
        w = 0.15 * length if size is None else size
        ux, uy = (x1 - x0) / length, (y1 - y0) / length
        nx, ny = -uy, ux

        def at(s, n):
            return x0 + s * length * ux + n * nx, y0 + s * length * uy + n * ny

        # rod to the piston; the cylinder (open towards the rod) and its own rod to the end
        for (sa, na), (sb, nb), extra in [((0.0, 0.0), (0.55, 0.0), 0.0),
                                         ((0.55, -0.7 * w), (0.55, 0.7 * w), 1.0),
                                         ((0.3, -w), (0.8, -w), 0.0), ((0.3, w), (0.8, w), 0.0),
                                         ((0.8, -w), (0.8, w), 0.0), ((0.8, 0.0), (1.0, 0.0), 0.0)]:
            (xa, ya), (xb, yb) = at(sa, na), at(sb, nb)
            self.line([xa, xb], [ya, yb], color=color, width=width + extra)
        return self

    def ground(self, x0: float, x1: float, y: float, *, below: bool = True,
               depth: float | None = None, color: str = HATCH) -> Sketch:
        """A fixed ground along y between x0 and x1, hatched below (or above) it."""
        depth = 0.06 * abs(x1 - x0) if depth is None else depth
        self.line([x0, x1], [y, y], color=INK, width=2)
        sign = -1.0 if below else 1.0
        xs = np.linspace(x0, x1, max(4, int(abs(x1 - x0) / depth)) + 1)[1:]
        return self._hatch(xs, np.full_like(xs, y), -depth, sign * depth, color)

    def wall(self, x: float, y0: float, y1: float, *, left: bool = True,
             depth: float | None = None, color: str = HATCH) -> Sketch:
        """A fixed vertical wall at x between y0 and y1, hatched to its left (or right)."""
        depth = 0.06 * abs(y1 - y0) if depth is None else depth
        self.line([x, x], [y0, y1], color=INK, width=2)
        sign = -1.0 if left else 1.0
        ys = np.linspace(y0, y1, max(4, int(abs(y1 - y0) / depth)) + 1)[1:]
        return self._hatch(np.full_like(ys, x), ys, sign * depth, -depth, color)

    def _hatch(self, xs, ys, dx: float, dy: float, color: str) -> Sketch:
        """Short strokes from each point (x, y) to (x + dx, y + dy), as one trace."""
        hx, hy = [], []
        for x, y in zip(xs, ys, strict=True):
            hx += [float(x), float(x + dx), None]
            hy += [float(y), float(y + dy), None]
        self.traces.append(go.Scatter(x=hx, y=hy, mode="lines", hoverinfo="skip",
                                      line=dict(color=color, width=1)))
        return self

    # ------------------------------------------------------------------ annotation
    def arrow(self, x0: float, y0: float, x1: float, y1: float, text: str = "", *,
              color: str = INK, width: float = 2.0, at_tail: bool = False) -> Sketch:
        """An arrow from (x0, y0) to (x1, y1), labelled at its tail (or at its head)."""
        self.annotations.append(dict(x=x1, y=y1, ax=x0, ay=y0, xref="x", yref="y",
                                     axref="x", ayref="y", showarrow=True, arrowhead=2,
                                     arrowsize=1.2, arrowwidth=width, arrowcolor=color,
                                     text=""))
        if text:
            tx, ty = (x0, y0) if not at_tail else (x1, y1)
            self.label(tx, ty, text, color=color,
                       shift=(-8 * np.sign(x1 - x0), -8 * np.sign(y1 - y0)))
        return self

    def dimension(self, x0: float, y0: float, x1: float, y1: float, text: str, *,
                  offset: float = 0.0, color: str = INK) -> Sketch:
        """A dimension line with arrows at both ends between (x0, y0) and (x1, y1), moved
        ``offset`` to its left, with extension lines and its text in the middle."""
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0:
            raise ValueError("dimension: the two ends coincide")
        nx, ny = -(y1 - y0) / length, (x1 - x0) / length
        a = (x0 + offset * nx, y0 + offset * ny)
        b = (x1 + offset * nx, y1 + offset * ny)
        if offset:
            for (px, py), (qx, qy) in (((x0, y0), a), ((x1, y1), b)):
                self.line([px, qx + 0.1 * offset * nx], [py, qy + 0.1 * offset * ny],
                          color=HATCH, width=1)
        for tail, head in ((a, b), (b, a)):
            self.annotations.append(dict(x=head[0], y=head[1], ax=tail[0], ay=tail[1],
                                         xref="x", yref="y", axref="x", ayref="y",
                                         showarrow=True, arrowhead=2, arrowsize=1,
                                         arrowwidth=1.2, arrowcolor=color, text=""))
        return self.label(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), text, color=color,
                          background=True)

    def label(self, x: float, y: float, text: str, *, color: str = INK, size: int | None = None,
              shift: tuple[float, float] = (0.0, 0.0), background: bool = False,
              anchor: str = "center") -> Sketch:
        """Text at (x, y) (HTML: ``<i>`` for symbols, ``<sub>`` for indices)."""
        self.annotations.append(dict(x=x, y=y, xref="x", yref="y", text=text, showarrow=False,
                                     xshift=float(shift[0]), yshift=float(shift[1]),
                                     xanchor=anchor,
                                     font=dict(color=color, size=size or FONT["size"] + 1),
                                     bgcolor="rgba(255,255,255,0.85)" if background else None))
        return self

    # ------------------------------------------------------------------ the figure
    def figure(self, *, height: int = 380, title: str | None = None,
               xrange: tuple[float, float] | None = None,
               yrange: tuple[float, float] | None = None) -> go.Figure:
        """The finished drawing: equal scales on both axes, no axes, no legend."""
        fig = go.Figure(self.traces)
        fig.update_layout(annotations=self.annotations, showlegend=False)
        fig.update_xaxes(visible=False, range=xrange)
        fig.update_yaxes(visible=False, range=yrange, scaleanchor="x", scaleratio=1)
        apply_theme(fig, height=height, title=title)
        fig.update_layout(margin=dict(l=10, r=10, t=40 if title else 10, b=10))
        return fig


__all__ = ["COLORS", "HATCH", "INK", "Sketch"]
