"""The surface closest point's branch and bound (``core/ops/closest_surface.py``): exact answers on
a sphere, a plane and a creased roof, and never worse than OpenCASCADE's
``GeomAPI_ProjectPointOnSurf`` (plus the edges it does not report) or than dense samples on
random surfaces of every mode and degree, rational or not, with C0 joints (knots of multiplicity
the degree) where a patch's gradient test alone would lose a minimum on the joint.

Tolerance: a distance comes from evaluating the surface at a converged parameter, whose rounding
is a few ulps of its size per basis term, ``8 (p + 1) (q + 1) eps`` times the size; a point on
the surface is found to the square root of that (the distance is flat at its minimum only
to second order, so only the distance is compared there).
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineSurface, closest_point
from core.construct.conics import rational_sphere

EPS = np.finfo(float).eps

#: a random rational surface, degree (5, 1), v closed: its nearest point to JOINT_POINT lies on
#: the C0 joint v = 0.75, where both patches' gradients point at the joint
JOINT_NET = np.array([-0.9632066578594891, 0.9585003376279819, 0.33209044896729467, -0.24127174954846176,
    0.5983378469598764, 0.5881269972899732, 0.4009460091452248, -0.5296144073972344, -0.8136606838646185,
    0.7122769462333285, 0.776742457111407, -0.3089648898224788, -0.22693364361478086, -0.19363759202356623,
    -0.4465408418716055, 0.8766657996794478, 0.06315382261018732, 0.4188492432638329, 0.21048318114018083,
    -0.8208109930885092, -0.8556174452712302, -0.704792477854262, -0.006209188333033966, 0.2556690140609559,
    0.991571562809165, 0.8013762460221399, 0.4780536245121383, -0.2331355645371458, -0.3107265522628573,
    0.3943665107965413, -0.3085583330008692, 0.5311478507236813, 0.45705725461635094, -0.7601101583388461,
    0.6077952921194172, -0.813233919129617, -0.3645763498758887, 0.9501451126181226, 0.30251689940768434,
    0.7129097531200674, 0.8535177893677826, -0.47066928315852374, 0.5913705891212473, -0.2553791336708937,
    -0.8703510063912392, -0.7863849862249737, -0.7475144396456712, 0.26282300177655205, 0.2833013309803767,
    0.6949915050198152, -0.40983600228016903, 0.5251292373046017, -0.46646894448771237, -0.3727043525892868,
    0.31164001630222127, -0.21496161752126608, 0.996049770228955, -0.36689868302240547, -0.5251377042564176,
    0.7583789380482522, 0.7462053558739767, -0.6741587168200329, -0.3248659059305221, 0.02024944456876998,
    -0.8674545600037031, -0.2583884500590101, 0.5404475144793575, 0.5367762070540696, -0.7024589555200664,
    -0.3930211292669219, -0.4632028769429517, 0.3692582748931621, -0.7362283382483776, 0.9719182469163679,
    -0.767982250672181, 0.05746990126567075, 0.4066738195395603, 0.8965162282410706, 0.22828922249341455,
    0.7109467017119186, 0.061902770004719665, -0.5581608550451029, -0.15805992787075396,
    0.21395056333363494]).reshape(7, 4, 3)
JOINT_WEIGHTS = np.array([0.7653392764257835, 1.058535039182115, 1.8552122194976852, 1.9626658054030564,
    1.2086570649468196, 0.9148613217136017, 0.984067917148258, 1.85248375577232, 1.1577899464870982,
    0.7977102540329556, 1.7524905451273625, 1.264999100015074, 1.140802058503653, 1.8549961075008041,
    1.6192160506393765, 0.5213427410455891, 1.9497837455746958, 1.1819334758883508, 0.7698746367859708,
    1.865314437774272, 1.1293371475460585, 1.5269311687751557, 1.6261997487928812, 0.7919190821698139,
    1.975280840332973, 1.3442847756340601, 0.5854712560030668, 1.3050943926182828]).reshape(7, 4)
JOINT_POINT = np.array([-1.4700653490029452, -0.5153135792861704, 0.21881877000150096])


def tolerance(surface: BSplineSurface, q: np.ndarray) -> float:
    (pu, pv), size = surface.degree, max(float(np.abs(surface.control_net).max()), float(np.abs(q).max()))
    return 8 * (pu + 1) * (pv + 1) * EPS * size


def test_a_sphere_gives_the_radial_foot_point() -> None:
    rng = np.random.default_rng(41)
    sphere = rational_sphere(2.0)
    for q in rng.uniform(-5, 5, (12, 3)):
        if np.linalg.norm(q) < 0.2:
            continue
        (u, v), point, distance = closest_point(sphere, q)
        tol = tolerance(sphere, q) * 8          # weights sqrt(1/2): the quotient's rounding
        assert abs(distance - abs(np.linalg.norm(q) - 2.0)) <= tol
        np.testing.assert_allclose(point, 2.0 * q / np.linalg.norm(q), rtol=0, atol=np.sqrt(tol))
        np.testing.assert_allclose(sphere.evaluate([u], [v])[0, 0], point, rtol=0, atol=0)


@pytest.mark.parametrize("z", [5.0, 0.5, -0.5, -5.0])
def test_a_point_on_a_sphere_axis_finds_its_pole(z: float) -> None:
    """A pole is a collapsed side: the gradient vanishes along it, so only the loose sign test
    beside a searched side (a domain edge) can drop the patches around it."""
    sphere = rational_sphere(2.0)
    q = np.array([0.0, 0.0, z])
    (u, v), point, distance = closest_point(sphere, q)
    tol = tolerance(sphere, q) * 8
    assert abs(distance - abs(abs(z) - 2.0)) <= tol
    np.testing.assert_allclose(point, [0.0, 0.0, 2.0 * np.sign(z)], rtol=0, atol=np.sqrt(tol))

def test_a_plane_gives_the_orthogonal_projection_or_the_nearest_edge_point() -> None:
    rng = np.random.default_rng(42)
    xs = np.linspace(-1, 2, 4)
    net = np.stack([*np.meshgrid(xs, xs, indexing="ij"), np.zeros((4, 4))], axis=2)
    plane = BSplineSurface(net, 3)
    for q in rng.uniform(-3, 4, (12, 3)):
        (u, v), point, distance = closest_point(plane, q)
        foot = np.array([np.clip(q[0], -1, 2), np.clip(q[1], -1, 2), 0.0])
        tol = tolerance(plane, q)
        assert abs(distance - np.linalg.norm(q - foot)) <= tol
        np.testing.assert_allclose(point, foot, rtol=0, atol=np.sqrt(tol))


def test_a_point_above_a_c0_ridge_finds_the_ridge() -> None:
    """Degree 1 across a roof: every patch's gradient points to the ridge (a C0 joint), so the
    ridge must be searched as a line. The nearest point is on the ridge, straight below q."""
    x = np.linspace(0, 3, 4)
    y = np.array([0.0, 1.0, 2.0])
    z = np.array([0.0, 1.0, 0.0])
    net = np.stack([np.repeat(x[:, None], 3, axis=1), np.tile(y, (4, 1)), np.tile(z, (4, 1))], axis=2)
    roof = BSplineSurface(net, (3, 1))
    for qx in (0.4, 1.3, 2.9):
        q = np.array([qx, 1.0, 1.7])
        (u, v), point, distance = closest_point(roof, q)
        assert abs(distance - 0.7) <= tolerance(roof, q)
        assert abs(v - 0.5) <= 8 * EPS


def test_a_nearest_point_on_a_c0_joint_is_not_lost(monkeypatch: pytest.MonkeyPatch) -> None:
    """Both patches beside the joint are dropped by their gradient signs (each one's nearest point
    is on the joint), so the joint is searched as a line: the distance equals the joint curve's
    own global closest distance and dense samples cannot beat it. One Newton start only (the
    several starts from the best samples happen to land on the joint): the guarantee is the
    search's, not the starts'."""
    from core.ops import closest_surface

    monkeypatch.setattr(closest_surface, "NEWTON_STARTS", 1)
    surface = BSplineSurface(JOINT_NET, (5, 1), weights=JOINT_WEIGHTS, mode=("clamped", "closed"))
    (u, v), point, distance = closest_point(surface, JOINT_POINT)
    tol = tolerance(surface, JOINT_POINT)
    uu = np.linspace(0.0, 1.0, 20001)
    along = np.linalg.norm(surface.evaluate(uu, [0.75])[:, 0] - JOINT_POINT, axis=1).min()
    assert distance <= along + tol
    grid = surface.evaluate(np.linspace(0, 1, 401), np.linspace(0, 1, 401))
    assert distance <= float(np.linalg.norm(grid - JOINT_POINT, axis=-1).min()) + tol


def test_repeated_and_equal_surfaces_give_the_same_answer() -> None:
    rng = np.random.default_rng(43)
    net = rng.uniform(-1, 1, (6, 5, 3))
    first, second = BSplineSurface(net, 3), BSplineSurface(net.copy(), 3)
    for q in rng.uniform(-1.5, 1.5, (4, 3)):
        a, b, c = closest_point(first, q), closest_point(first, q), closest_point(second, q)
        assert a[0] == b[0] == c[0] and a[2] == b[2] == c[2]


def c0_knots(n: int, p: int, rng: np.random.Generator) -> np.ndarray:
    """A clamped knot vector for n points of degree p with one interior knot of multiplicity p."""
    inner = n - p - 1
    if inner < p:
        return np.concatenate([np.zeros(p + 1), np.sort(rng.uniform(0.1, 0.9, inner)), np.ones(p + 1)])
    free = np.sort(rng.uniform(0.1, 0.9, inner - p))
    return np.concatenate([np.zeros(p + 1), np.sort(np.concatenate([free, np.full(p, 0.5)])), np.ones(p + 1)])


@pytest.mark.parametrize("mode", ["clamped", "open", "closed", "c0"])
def test_random_surfaces_never_lose_to_occt_or_to_samples(mode: str) -> None:
    pytest.importorskip("OCP")
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    from core.exchange.occt_geometry import to_geom_surface
    from core.exchange.occt_knots import surface_data

    rng = np.random.default_rng({"clamped": 51, "open": 52, "closed": 53, "c0": 54}[mode])
    for trial in range(6):
        pu, pv = int(rng.integers(1, 6)), int(rng.integers(1, 6))
        nu, nv = pu + int(rng.integers(1, 6)), pv + int(rng.integers(1, 6))
        weights = rng.uniform(0.5, 2.0, (nu, nv)) if trial % 2 else None
        if mode == "c0":
            nu, nv = nu + pu, nv + pv
            weights = rng.uniform(0.5, 2.0, (nu, nv)) if trial % 2 else None
            knots = (c0_knots(nu, pu, rng), c0_knots(nv, pv, rng))
            surface = BSplineSurface(rng.uniform(-1, 1, (nu, nv, 3)), (pu, pv), knots=knots, weights=weights)
        else:
            modes = (mode, ["clamped", "open", "closed"][trial % 3])
            surface = BSplineSurface(rng.uniform(-1, 1, (nu, nv, 3)), (pu, pv), weights=weights, mode=modes)
        geom = to_geom_surface(surface_data(surface))
        (u0, u1), (v0, v1) = surface.domain
        uu, vv = np.linspace(u0, u1, 241), np.linspace(v0, v1, 241)
        grid = surface.evaluate(uu, vv)
        for q in rng.uniform(-1.5, 1.5, (3, 3)):
            (u, v), point, distance = closest_point(surface, q)
            tol = tolerance(surface, q)
            assert abs(np.linalg.norm(surface.evaluate([u], [v])[0, 0] - q) - distance) <= tol
            projection = GeomAPI_ProjectPointOnSurf(gp_Pnt(*q), geom)
            occt = projection.LowerDistance() if projection.NbPoints() else np.inf
            assert distance <= occt + tol
            assert distance <= float(np.linalg.norm(grid - q, axis=-1).min()) + tol
