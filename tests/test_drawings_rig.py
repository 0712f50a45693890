"""The drawings of notebook 06 (rotorlab.plotting.rig): the rig on its supports and the support
models side by side are drawn to scale from the model they are given.

Every length is compared with the model's to 1e-9 relative: the drawings only scale metres to
millimetres, so anything looser would hide a wrong formula."""

import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import rig
from rotorlab.plotting.rig import disc_drawn_size, rig_drawing, support_models_drawing

TOL = 1e-9


def named(fig, name):
    return [t for t in fig.data if t.name == name]


def extent(trace):
    """(width, height) of a trace's outline, in the drawing's mm."""
    x = np.array([v for v in trace.x if v is not None], dtype=float)
    y = np.array([v for v in trace.y if v is not None], dtype=float)
    return x.max() - x.min(), y.max() - y.min()


def texts(fig):
    return [a.text for a in fig.layout.annotations if a.text]


@pytest.fixture(scope="module")
def improved():
    rotor, _, nodes = rig.thesis_rig("improved", **rig.RIG_FITTED)
    return rotor, nodes


# ------------------------------------------------------------------ the rig, to scale
def test_the_shaft_sections_are_the_models(improved):
    rotor, nodes = improved
    fig = rig_drawing(rotor, nodes=nodes)
    sections = named(fig, "shaft section")
    assert len(sections) == len(rotor.shaft)
    z = 0.0
    for trace, section in zip(sections, rotor.shaft, strict=True):
        width, height = extent(trace)
        assert min(trace.x) == pytest.approx(1e3 * z, rel=TOL, abs=1e-9)
        assert width == pytest.approx(1e3 * section.length, rel=TOL)
        assert height == pytest.approx(1e3 * section.outer_diameter, rel=TOL)
        z += section.length


def test_the_disc_is_the_cylinder_of_its_mass_and_inertias(improved):
    rotor, nodes = improved
    (disc, pulley) = named(rig_drawing(rotor, nodes=nodes), "disc")
    width, height = extent(disc)
    assert height == pytest.approx(1e3 * rig.RIG_DIMENSIONS["disc_diameter"], rel=TOL)
    assert width == pytest.approx(1e3 * rig.RIG_DIMENSIONS["disc_width"], rel=TOL)
    # the pulley, a mass and an inertia with I_d = I_p/2, is a thin plate of diameter
    # √(8 I_p/m − d²) on the Ø30 mm shaft
    dim = rig.RIG_DIMENSIONS
    expected = math.sqrt(8 * dim["pulley_polar_inertia"] / dim["pulley_mass"] - 0.030**2)
    assert extent(pulley)[1] == pytest.approx(1e3 * expected, rel=TOL)
    assert extent(pulley)[0] < 0.1 * width


@pytest.mark.parametrize("outer, width, bore", [(0.25, 0.0566, 0.030), (0.4, 0.01, 0.05),
                                                (0.1, 0.2, 0.02)])
def test_disc_drawn_size_inverts_from_geometry(outer, width, bore):
    disc = rl.Disc.from_geometry(3, outer, width, bore)
    assert disc_drawn_size(disc, bore) == pytest.approx((outer, width), rel=TOL)


def test_the_dimensions_are_the_models_lengths(improved):
    rotor, nodes = improved
    labels = texts(rig_drawing(rotor, nodes=nodes))
    dim = rig.RIG_DIMENSIONS
    for length in (dim["lead"], dim["span"], dim["overhang"], rotor.length):
        assert f"{1e3 * length:.4g}" in labels
    assert "Ø30" in labels and "Ø35" in labels
    assert "bearing a" in labels and "bearing b" in labels


def test_the_supports_of_each_variant():
    for variant in rig.RIG_VARIANTS:
        rotor, _, _ = rig.thesis_rig(variant)
        fig = rig_drawing(rotor)
        joints = len(named(fig, f"{variant} joint"))
        bearings, housings = len(named(fig, "bearing")), len(named(fig, "housing"))
        if variant in ("cylindrical", "spherical"):
            # a sleeve is two blocks per joint, a pin one triangle
            assert joints == (4 if variant == "cylindrical" else 2) and bearings == 0
        else:
            assert bearings == 2 and housings == (2 if variant == "improved" else 0)
        assert len(named(fig, "belt")) == (1 if variant == "improved" else 0)


def test_a_bearing_block_is_the_6206s_outside_diameter_and_width(improved):
    rotor, _ = improved
    b = rl.bearing("6206")
    for trace in named(rig_drawing(rotor), "bearing"):
        assert extent(trace) == pytest.approx((1e3 * b.width, 1e3 * b.outside_diameter),
                                              rel=TOL)


def test_the_diameter_scale_widens_the_shaft_only(improved):
    rotor, _ = improved
    fig = rig_drawing(rotor, diameter_scale=2.0)
    first = named(fig, "shaft section")[0]
    assert extent(first)[1] == pytest.approx(2 * 1e3 * rotor.shaft[0].outer_diameter, rel=TOL)
    assert extent(named(fig, "disc")[0])[1] == pytest.approx(
        1e3 * rig.RIG_DIMENSIONS["disc_diameter"], rel=TOL)
    assert any("× 2" in t for t in texts(fig))


def test_the_nodes_are_numbered_when_asked(improved):
    rotor, _ = improved
    assert "20" not in texts(rig_drawing(rotor))
    labels = texts(rig_drawing(rotor, show_nodes=True))
    assert all(str(n) in labels for n in range(rotor.n_nodes))


def test_rig_drawing_refuses_bad_input(improved):
    rotor, _ = improved
    with pytest.raises(TypeError, match="rotor"):
        rig_drawing("the rig")
    with pytest.raises(ValueError, match="diameter_scale"):
        rig_drawing(rotor, diameter_scale=0.5)
    with pytest.raises(ValueError, match="nodes"):
        rig_drawing(rotor, nodes={"disc": rotor.n_nodes})
    with pytest.raises(TypeError, match="nodes"):
        rig_drawing(rotor, nodes=[5, 10])
    with pytest.raises(ValueError, match="height"):
        rig_drawing(rotor, height=50)


def test_a_plain_rotor_on_linear_bearings_is_drawn():
    shaft = [rl.ShaftSection(0.5, 0.04, n_elements=4)]
    rotor = rl.Rotor(shaft, [rl.Disc.from_geometry(2, 0.3, 0.03, 0.04)],
                     [rl.LinearBearing(0, 1e7), rl.LinearBearing(4, 1e7, cxx=100.0)])
    fig = rig_drawing(rotor, diameter_scale=3.0)
    assert len(named(fig, "bearing")) == 2 and len(named(fig, "spring")) == 2
    assert {"250", "500"} <= set(texts(fig))


# ------------------------------------------------------------------ the support models
@pytest.mark.parametrize("name", ["6206", "6205", "6203"])
def test_the_ball_bearing_has_its_balls_and_rings(name):
    b = rl.bearing(name)
    fig = support_models_drawing(b)
    balls = named(fig, "ball")
    assert len(balls) == b.n_balls
    for ball in balls:
        assert extent(ball)[0] == pytest.approx(1e3 * b.ball_diameter, rel=1e-3)
        centre = 0.5 * (max(ball.x) + min(ball.x)), 0.5 * (max(ball.y) + min(ball.y))
        ring = named(fig, "outer ring")[0]
        ring_centre = 0.5 * (max(ring.x) + min(ring.x))
        # the 121-point outline of a circle is exact at 0°, 90°, ... to the vertex: 1e-3
        assert math.hypot(centre[0] - ring_centre, centre[1]) == pytest.approx(
            0.5e3 * b.pitch_diameter, rel=1e-3)
    assert extent(named(fig, "outer ring")[0])[0] == pytest.approx(1e3 * b.outside_diameter,
                                                                   rel=TOL)


def test_the_housing_is_labelled_with_the_models_values():
    housing = rl.Housing(2.5, 3e7, 4e7, name="pedestal")
    labels = texts(support_models_drawing(housing=housing))
    assert "pedestal, 2.5 kg" in labels
    assert "k<sub>y</sub> 4.0·10<sup>7</sup> N/m" in labels
    assert any("3.0·10<sup>7</sup>" in t for t in labels)
    default = texts(support_models_drawing())
    assert f"SNL 206, {rig.RIG_DIMENSIONS['housing_mass']:.3g} kg" in default


def test_support_models_drawing_refuses_bad_input():
    with pytest.raises(TypeError, match="bearing"):
        support_models_drawing("6206")
    with pytest.raises(TypeError, match="housing"):
        support_models_drawing(housing=1.4)
    with pytest.raises(ValueError, match="height"):
        support_models_drawing(height=5000)


def test_the_drawings_are_registered():
    assert rl.plotting.rig_drawing is rig_drawing
    assert rl.plotting.support_models_drawing is support_models_drawing
