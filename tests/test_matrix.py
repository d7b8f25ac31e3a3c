"""quatkit.matrix: polar decomposition, nearest rotation, affine decomposition and matrix
animation, against scipy.linalg.polar and closed forms."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from quatkit import Rotation
from quatkit.matrix import (
    AffineInterpolator,
    compose_affine,
    decompose_affine,
    interpolate_direct,
    nearest_rotation,
    polar,
)

from conftest import record_accuracy

EPS = np.finfo(float).eps
KAPPAS = [1.0, 1e3, 1e6, 1e12]


def conditioned(kappa, rng, n=100):
    """Random 3x3 matrices with singular values (1, sqrt(kappa), kappa) times a scale."""
    out = []
    for _ in range(n):
        u, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        v, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        out.append(u @ np.diag(np.array([1, kappa**0.5, kappa]) * rng.uniform(0.5, 2)) @ v.T)
    return np.array(out)


@pytest.mark.parametrize("kappa", KAPPAS)
def test_polar_reconstructs_with_orthogonal_q_and_psd_s(kappa):
    m = conditioned(kappa, np.random.default_rng(int(np.log10(kappa))))
    q, s = polar(m)
    recon = np.linalg.norm(q @ s - m, axis=(1, 2)) / np.linalg.norm(m, axis=(1, 2))
    orth = np.abs(np.swapaxes(q, 1, 2) @ q - np.eye(3)).max(axis=(1, 2))
    record_accuracy(f"polar |QS - M|/|M|, kappa = {kappa:g}", recon.max() / EPS, "eps", 16)
    assert recon.max() <= 16 * EPS
    assert orth.max() <= 16 * EPS
    assert np.array_equal(s, np.swapaxes(s, 1, 2))
    assert np.all(np.linalg.eigvalsh(s) >= -16 * EPS * np.linalg.norm(m, axis=(1, 2))[:, None])


@pytest.mark.parametrize("kappa", KAPPAS)
def test_polar_agrees_with_scipy(kappa):
    m = conditioned(kappa, np.random.default_rng(7), n=30)
    q, s = polar(m)
    for mi, qi, si in zip(m, q, s):
        qs, ss = scipy.linalg.polar(mi)
        # the polar factor's own sensitivity is ~ eps * kappa / (sigma_2 + sigma_3)
        assert np.allclose(qi, qs, atol=1e-15 * max(1.0, kappa**0.5) * 10)
        assert np.allclose(si, ss, atol=1e-14 * np.linalg.norm(mi))


@pytest.mark.parametrize("kappa, limit", [(1e3, 8), (1e6, 9), (1e12, 10)])
def test_newton_iteration_counts_stay_bounded(kappa, limit):
    m = conditioned(kappa, np.random.default_rng(11))
    res = polar(m, method="newton")
    assert res.iterations.max() <= limit
    recon = np.linalg.norm(res.Q @ res.S - m, axis=(1, 2)) / np.linalg.norm(m, axis=(1, 2))
    assert np.all(recon < 1e-15 * kappa + 1e-14)  # not backward stable: grows with kappa
    assert np.abs(np.swapaxes(res.Q, 1, 2) @ res.Q - np.eye(3)).max() <= 8 * EPS
    record_accuracy(
        f"polar Newton iterations (max), kappa = {kappa:g}", res.iterations.max(), "it", limit
    )


def test_polar_special_cases():
    r = Rotation.random(rng=1).as_matrix()
    q, s = polar(r)
    assert np.abs(s - np.eye(3)).max() <= 4 * EPS and np.abs(q - r).max() <= 4 * EPS
    q, s = polar(np.diag([2.0, 3, 4]))
    assert np.array_equal(q, np.eye(3)) and np.allclose(s, np.diag([2.0, 3, 4]))
    q, s = polar(np.zeros((3, 3)))
    assert np.array_equal(q, np.eye(3)) and np.array_equal(s, np.zeros((3, 3)))


@pytest.mark.parametrize(
    "m",
    [
        np.outer([1, 2, 3.0], [0.5, 0, 1]),
        np.diag([1.0, 2, 0]),
        np.array([[1, 2, 3], [2, 4, 6], [1, 0, 1.0]]),
    ],
    ids=["rank1", "rank2-diagonal", "rank2"],
)
def test_polar_rank_deficient_matrices_work(m):
    q, s = polar(m)
    assert np.allclose(q @ s, m, atol=8 * EPS * np.linalg.norm(m))
    assert np.allclose(q.T @ q, np.eye(3), atol=8 * EPS)
    assert np.isclose(np.linalg.det(q), 1), "singular input gets a rotation factor"
    assert np.all(np.linalg.eigvalsh(s) >= -8 * EPS * np.linalg.norm(m))
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(s))


def test_polar_reflection_conventions():
    m = np.diag([1.0, 2, -3]) @ Rotation.random(rng=2).as_matrix()
    q, s = polar(m)
    assert np.isclose(np.linalg.det(q), -1) and np.all(np.linalg.eigvalsh(s) > 0)
    r = polar(m, rotation_only=True)
    assert np.isclose(np.linalg.det(r.Q), 1)
    assert np.allclose(r.Q @ r.S, m, atol=8 * EPS * 3)
    assert np.allclose(r.S, r.S.T)
    assert np.sum(np.linalg.eigvalsh(r.S) < 0) == 1  # the reflection moved into S
    assert np.allclose(r.Q, nearest_rotation(m), atol=1e-14)


def test_nearest_rotation_is_procrustes():
    rng = np.random.default_rng(3)
    m = rng.normal(size=(50, 3, 3))
    r = nearest_rotation(m)
    for mi, ri in zip(m, r):
        u, _, vt = np.linalg.svd(mi)
        expected = u @ np.diag([1, 1, np.linalg.det(u @ vt)]) @ vt
        assert np.allclose(ri, expected, atol=1e-13)
    drifted = Rotation.random(5, rng=4).as_matrix() + 1e-6 * rng.normal(size=(5, 3, 3))
    fixed = nearest_rotation(drifted)
    assert np.abs(np.swapaxes(fixed, 1, 2) @ fixed - np.eye(3)).max() < 4 * EPS


def random_affine(rng, n=1, det_sign=1.0):
    a = np.zeros((n, 4, 4))
    a[:, :3, :3] = rng.normal(size=(n, 3, 3))
    a[:, :3, :3] *= np.sign(np.linalg.det(a[:, :3, :3]))[:, None, None] * det_sign
    a[:, :3, 3] = rng.normal(size=(n, 3))
    a[:, 3, 3] = 1
    return a


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_compose_inverts_decompose(sign):
    a = random_affine(np.random.default_rng(5), n=40, det_sign=sign)
    parts = decompose_affine(a)
    assert np.all(parts.f == sign)
    assert np.max(np.abs(compose_affine(parts) - a)) <= 32 * EPS * np.abs(a).max()
    assert np.allclose(np.linalg.norm(parts.r, axis=1), 1) and np.allclose(
        np.linalg.norm(parts.u, axis=1), 1
    )
    three_by_four = decompose_affine(a[:, :3, :])
    assert np.allclose(compose_affine(three_by_four), a)


def test_snuggle_keeps_the_stretch_rotation_continuous_when_axes_swap_order():
    # the stretch's scale factors cross: (1, 2, 3) -> (3, 2, 1) along the keys
    # (8 keys: none lands exactly on the crossing, where the axes are not unique)
    angles = np.linspace(0, 0.3, 8)
    u = Rotation.from_rotvec(np.outer(angles, [0.2, 0.5, 1.0]))
    k = np.linspace([1.0, 2.0, 3.0], [3.0, 2.5, 1.0], 8)
    a = np.zeros((8, 4, 4))
    a[:, :3, :3] = np.einsum("nij,nj,nkj->nik", u.as_matrix(), k, u.as_matrix())
    a[:, 3, 3] = 1
    parts = decompose_affine(a)
    steps = Rotation.from_quat(parts.u[1:]).angle_to(Rotation.from_quat(parts.u[:-1]))
    true_step = Rotation.from_rotvec([0.2, 0.5, 1.0]).magnitude() * 0.3 / 7
    assert steps.max() < 1.5 * true_step, "U does not jump between consecutive keys"
    assert np.allclose(compose_affine(parts), a, atol=1e-13)


def lecture_shear_keys():
    from quatkit.demo import shear_keys

    return shear_keys()


def test_decomposed_interpolation_keeps_rotation_and_volume_direct_does_not():
    keys = lecture_shear_keys()
    t = np.linspace(0, 1, 101)
    for stretch in ("linear", "decomposed"):
        out = AffineInterpolator([0, 1], keys, stretch=stretch)(t)
        det = np.linalg.det(out[:, :3, :3])
        assert np.all(det > 0.5), stretch
        rot = polar(out[:, :3, :3]).Q
        assert np.all(np.linalg.det(rot) > 0)
    direct = interpolate_direct([0, 1], keys, t)
    det_direct = np.linalg.det(direct[:, :3, :3])
    assert det_direct.min() < 0.2 * min(1.0, np.linalg.det(keys[1, :3, :3]))  # the collapse
    ends = AffineInterpolator([0, 1], keys)(np.array([0.0, 1.0]))
    assert np.allclose(ends, keys, atol=1e-14)


def test_affine_interpolator_options_and_spline_rotations():
    rng = np.random.default_rng(6)
    keys = random_affine(rng, n=5)
    times = [0, 1, 2.5, 3, 4]
    for rotation in ("slerp", "catmull-rom", "squad", "min-accel"):
        for stretch, scale in (
            ("linear", "linear"),
            ("decomposed", "linear"),
            ("decomposed", "log"),
        ):
            f = AffineInterpolator(times, keys, rotation=rotation, stretch=stretch, scale=scale)
            assert np.allclose(f(np.array(times)), keys, atol=1e-12), (rotation, stretch, scale)
    assert AffineInterpolator(times, keys)(np.zeros((2, 3))).shape == (2, 3, 4, 4)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: polar(np.eye(4)), r"shape \(\.\.\., 3, 3\)"),
        (lambda: polar(np.full((3, 3), np.nan)), "non-finite"),
        (lambda: polar(np.eye(3), method="qdwh"), "`method`"),
        (lambda: nearest_rotation(np.zeros((2, 3, 3))), "zero matrix"),
        (
            lambda: nearest_rotation([np.eye(3), np.full((3, 3), np.inf)]),
            r"non-finite.*First at index 1",
        ),
        (lambda: decompose_affine(np.zeros((4, 4)) + np.eye(4) * [0, 0, 0, 1]), "zero matrix"),
        (
            lambda: decompose_affine(np.array([np.eye(4), np.eye(4) + np.eye(4)[3] * 0.1])),
            r"perspective .* 1",
        ),
        (lambda: decompose_affine(np.eye(3)), r"shape \(\.\.\., 4, 4\) or \(\.\.\., 3, 4\)"),
        (lambda: decompose_affine(np.full((4, 4), np.nan)), "non-finite"),
        (
            lambda: AffineInterpolator([0, 1], [np.eye(4), np.diag([-1.0, 1, 1, 1])]),
            "reflection sign changes",
        ),
        (
            lambda: AffineInterpolator([0, 1], [np.eye(4), np.eye(4)], rotation="cubic"),
            "`rotation`",
        ),
        (lambda: AffineInterpolator([0, 1], [np.eye(4), np.eye(4)], stretch="x"), "`stretch`"),
        (lambda: interpolate_direct([0, 0], [np.eye(3), np.eye(3)], 0.5), "strictly increasing"),
    ],
)
def test_bad_input_raises_clear_errors(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_float32_is_kept_and_inputs_not_mutated():
    m = np.float32(np.diag([1, 2, 3]))
    copy = m.copy()
    q, s = polar(m)
    assert q.dtype == np.float32 and np.array_equal(m, copy)
    assert decompose_affine(np.float32(np.eye(4))).r.dtype == np.float32
