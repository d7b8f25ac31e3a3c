"""quatkit.dask on a real dask.distributed LocalCluster (2 worker processes).

References: the in-memory quatkit calls (bit-identical is the contract: the kernels give
each element a result independent of its batch position, tests/chunk_invariance.rs), scipy's
Rotation for the mean, and numpy's eigh on the outer-product sum built in the test.
"""

from __future__ import annotations

import pickle
import subprocess
import sys

import numpy as np
import pytest

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")

import quatkit  # noqa: E402
import quatkit.dask as qd  # noqa: E402
from quatkit import interpolate as qi  # noqa: E402


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    )
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


N = 1000
CHUNKS = 300  # 4 chunks, the last one 100 long (uneven)


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(16)
    q = rng.normal(size=(N, 4))
    q[7] = [0, 0, 0, 1]  # identity: gimbal lock for symmetric sequences
    return {
        "q": q,
        "v": rng.normal(size=(N, 3)),
        "rv": rng.normal(size=(N, 3)) * 2,
        "t": rng.uniform(-0.5, 1.5, N),
        "m": quatkit.Rotation.from_quat(rng.normal(size=(N, 4))).as_matrix(),
    }


def lazy(x, chunks=CHUNKS):
    return da.from_array(x, chunks=(chunks,) + x.shape[1:])


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape and a.dtype == b.dtype, (a.shape, b.shape, a.dtype, b.dtype)
    assert np.array_equal(a, b), f"max difference {np.max(np.abs(a - b))}"


def test_import_quatkit_does_not_import_dask():
    code = "import sys, quatkit, quatkit.cli; print('dask' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_conversions_are_bit_identical_on_the_cluster(client, data):
    r = qd.Rotation.from_quat(lazy(data["q"]))
    ref = quatkit.Rotation.from_quat(data["q"])
    assert r.chunks == ((300, 300, 300, 100),)
    cases = {
        "as_quat": (r.as_quat(), ref.as_quat()),
        "canonical": (r.as_quat(canonical=True), ref.as_quat(canonical=True)),
        "as_matrix": (r.as_matrix(), ref.as_matrix()),
        "as_rotvec": (r.as_rotvec(), ref.as_rotvec()),
        "as_rotvec_deg": (r.as_rotvec(degrees=True), ref.as_rotvec(degrees=True)),
        "as_mrp": (r.as_mrp(), ref.as_mrp()),
        "magnitude": (r.magnitude(), ref.magnitude()),
        "apply": (r.apply(lazy(data["v"])), ref.apply(data["v"])),
        "apply_inv": (r.apply(lazy(data["v"]), inverse=True), ref.apply(data["v"], inverse=True)),
        "inv": (r.inv().as_quat(), ref.inv().as_quat()),
        "pow": ((r**0.37).as_quat(), ref**0.37),
        "mul": ((r * r.inv()[::-1]).as_quat(), ref * ref.inv()[::-1]),
        "getitem": (r[10:777:3].as_quat(), ref[10:777:3]),
    }
    for seq in ("xyz", "ZXZ", "zyx", "XYX"):
        cases[seq] = (r.as_euler(seq), ref.as_euler(seq, suppress_warnings=True))
    computed = client.compute([c[0] for c in cases.values()], sync=True)
    for (name, (_, want)), got in zip(cases.items(), computed):
        if isinstance(want, quatkit.Rotation):
            want = want.as_quat()
        same(got, want), name
    # apply keeps the rotations' chunks
    assert r.apply(lazy(data["v"])).chunks[0] == (300, 300, 300, 100)


def test_constructors_are_bit_identical_on_the_cluster(client, data):
    ref = {
        "quat": quatkit.Rotation.from_quat(data["q"]),
        "quat_sf": quatkit.Rotation.from_quat(data["q"], scalar_first=True),
        "matrix": quatkit.Rotation.from_matrix(data["m"]),
        "rotvec": quatkit.Rotation.from_rotvec(data["rv"]),
        "mrp": quatkit.Rotation.from_mrp(data["rv"] / 3),
        "euler": quatkit.Rotation.from_euler("zxy", data["rv"]),
        "euler_deg": quatkit.Rotation.from_euler("XYZ", data["rv"] * 50, degrees=True),
    }
    got = {
        "quat": qd.Rotation.from_quat(lazy(data["q"])),
        "quat_sf": qd.Rotation.from_quat(lazy(data["q"]), scalar_first=True),
        "matrix": qd.Rotation.from_matrix(lazy(data["m"])),
        "rotvec": qd.Rotation.from_rotvec(lazy(data["rv"])),
        "mrp": qd.Rotation.from_mrp(lazy(data["rv"] / 3)),
        "euler": qd.Rotation.from_euler("zxy", lazy(data["rv"])),
        "euler_deg": qd.Rotation.from_euler("XYZ", lazy(data["rv"] * 50), degrees=True),
    }
    arrays = client.compute([g.as_quat() for g in got.values()], sync=True)
    for name, arr in zip(got, arrays):
        same(arr, ref[name].as_quat()), name
    # compute() gives an in-memory Rotation
    r = got["rotvec"].compute()
    assert isinstance(r, quatkit.Rotation) and len(r) == N


def test_other_chunkings_reproduce_bit_for_bit(client, data):
    outs = []
    for chunks in (1000, 333, 64, 65, 7):
        r = qd.Rotation.from_quat(lazy(data["q"], chunks))
        outs.append(client.compute(r.as_euler("xyz"), sync=True))
    for o in outs[1:]:
        same(o, outs[0])


def test_float32_stays_float32(client, data):
    q32 = data["q"].astype(np.float32)
    r = qd.Rotation.from_quat(lazy(q32))
    assert r.dtype == np.float32 and r.as_matrix().dtype == np.float32
    same(client.compute(r.as_matrix(), sync=True), quatkit.Rotation.from_quat(q32).as_matrix())


def test_nothing_computes_until_asked(data):
    calls = []

    def counted(block):
        calls.append(block.shape)
        return block

    q = lazy(data["q"]).map_blocks(counted, dtype=np.float64, meta=np.empty((0, 0)))
    r = qd.Rotation.from_quat(q)
    graph = [
        r.as_matrix(),
        r.as_euler("xyz"),
        (r * r).inv().as_quat(),
        (r**2).magnitude(),
        r.apply(lazy(data["v"])),
        qd.slerp(r, r.inv(), 0.5).as_quat(),
        r[5:50],
    ]
    assert calls == [] and len(graph) == 7
    graph[0].compute(scheduler="synchronous")
    assert len(calls) == 4  # one call per chunk, when asked


def test_single_rotation_broadcasts(client, data):
    one = quatkit.Rotation.from_rotvec([0.1, 0.2, 0.3])
    r = qd.Rotation.from_quat(lazy(data["q"]))
    lazy_one = qd.Rotation.from_rotation(one)
    assert lazy_one.single and lazy_one.shape == ()
    same(
        client.compute((r * one).as_quat(), sync=True),
        (quatkit.Rotation.from_quat(data["q"]) * one).as_quat(),
    )
    same(client.compute(lazy_one.apply(lazy(data["v"])), sync=True), one.apply(data["v"]))
    with pytest.raises(TypeError, match="not subscriptable"):
        lazy_one[0]


def test_slerp_elementwise(client, data):
    a = quatkit.Rotation.from_quat(data["q"])
    b = quatkit.Rotation.from_rotvec(data["rv"])
    want = quatkit.slerp(a, b, data["t"]).as_quat()
    got = qd.slerp(
        qd.Rotation.from_quat(lazy(data["q"])),
        qd.Rotation.from_rotvec(lazy(data["rv"], 250)),
        lazy(data["t"], 170),
    )
    same(client.compute(got.as_quat(), sync=True), want)
    # scalar t
    same(
        client.compute(
            qd.slerp(
                qd.Rotation.from_quat(lazy(data["q"])),
                qd.Rotation.from_rotvec(lazy(data["rv"])),
                0.25,
            ).as_quat(),
            sync=True,
        ),
        quatkit.slerp(a, b, np.full(N, 0.25)).as_quat(),
    )


def test_mean_tree_reduction(client, data):
    r = qd.Rotation.from_quat(lazy(data["q"], 64))
    ref = quatkit.Rotation.from_quat(data["q"])
    w = np.random.default_rng(3).uniform(0, 2, N)
    for weights, lazy_w in ((None, None), (w, lazy(w, 64)), (w, w)):
        got = qd.mean(r, weights=lazy_w).as_quat()
        want = ref.mean(weights=weights).as_quat()
        assert np.max(np.abs(got - want)) <= 1e-12
        # independent reference: numpy's eigenvector of Σ w q qᵀ of the normalized keys
        u = ref.as_quat()
        ww = np.ones(N) if weights is None else weights
        vec = np.linalg.eigh(np.einsum("n,ni,nj->ij", ww, u, u))[1][:, -1]
        assert min(np.max(np.abs(got - vec)), np.max(np.abs(got + vec))) <= 1e-12
    # scipy's mean as an outside oracle (same rotation up to sign)
    scipy_rot = pytest.importorskip("scipy.spatial.transform").Rotation
    s = scipy_rot.from_quat(data["q"]).mean().as_quat()
    got = qd.mean(r).as_quat()
    assert min(np.max(np.abs(got - s)), np.max(np.abs(got + s))) <= 1e-12


def test_mean_errors(client, data):
    r = qd.Rotation.from_quat(lazy(data["q"]))
    with pytest.raises(ValueError, match="sum to zero"):
        qd.mean(r, weights=np.zeros(N))
    bad = np.ones(N)
    bad[650] = -1
    with pytest.raises(ValueError, match=r"non-negative.*starting at index \(600,\)"):
        qd.mean(r, weights=lazy(bad))
    with pytest.raises(ValueError, match="batch shape"):
        qd.mean(r, weights=np.ones(3))


def test_errors_name_what_and_where(client, data):
    q = data["q"].copy()
    q[612] = 0
    r = qd.Rotation.from_quat(lazy(q))  # lazy: no error yet
    with pytest.raises(
        ValueError,
        match=r"zero norm.*index 12\. \(in the chunk of `quat` starting at index \(600,\)\)",
    ):
        client.compute(r.as_quat(), sync=True)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        qd.Rotation.from_quat(da.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3, 3\)"):
        qd.Rotation.from_matrix(da.zeros((5, 3)))
    with pytest.raises(TypeError, match="real array"):
        qd.Rotation.from_quat(da.zeros((5, 4), dtype=complex))
    with pytest.raises(ValueError):
        qd.Rotation.from_euler("xyq", da.zeros((5, 3)))
    with pytest.raises(ValueError, match="do not broadcast"):
        qd.Rotation.from_quat(lazy(data["q"])).apply(da.zeros((7, 3)))
    with pytest.raises(ValueError, match="exponent"):
        qd.Rotation.from_quat(lazy(data["q"])) ** np.ones(3)


def test_inputs_are_not_mutated(client, data):
    q = data["q"].copy()
    r = qd.Rotation.from_quat(da.from_array(q, chunks=(300, 4)))
    client.compute([r.as_matrix(), r.inv().as_quat(), qd.mean(r).as_quat()[None]], sync=True)
    assert np.array_equal(q, data["q"])


def test_everything_sent_to_workers_pickles(data):
    import cloudpickle

    r = qd.Rotation.from_quat(lazy(data["q"]))
    arrays = [r.as_matrix(), r.as_euler("xyz"), qd.slerp(r, r, 0.5).as_quat()]
    times = np.arange(N, dtype=float)
    res = qd.resample(lazy(times), r, lazy(np.linspace(0, N - 1, 50), 20), method="squad")
    for obj in [r, res, *arrays]:
        back = pickle.loads(cloudpickle.dumps(obj))
        a = back.as_quat() if isinstance(back, qd.Rotation) else back
        b = obj.as_quat() if isinstance(obj, qd.Rotation) else obj
        same(a.compute(scheduler="synchronous"), b.compute(scheduler="synchronous"))
    # and every task of a graph pickles (what the distributed scheduler sends)
    for task in dict(arrays[1].__dask_graph__()).values():
        pickle.loads(cloudpickle.dumps(task))


# -- resampling ------------------------------------------------------------------------------


def _keys(n, seed):
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.2, 1.5, n))
    # a smooth-ish random walk with sign flips, so hemisphere alignment matters
    rv = np.cumsum(rng.normal(scale=0.4, size=(n, 3)), axis=0)
    q = quatkit.Rotation.from_rotvec(rv).as_quat()
    q[rng.random(n) < 0.3] *= -1
    return times, q, rng.normal(size=(n, 3))


REFERENCE = {
    "slerp": lambda t, r, w, kw: qi.PiecewiseSlerp(t, r, **kw),
    "catmull-rom": lambda t, r, w, kw: qi.CatmullRom(t, r, **kw),
    "squad": lambda t, r, w, kw: qi.Squad(t, r, **kw),
    "kochanek-bartels": lambda t, r, w, kw: qi.KochanekBartels(t, r, **kw),
    "hermite": lambda t, r, w, kw: qi.Hermite(t, r, w, **kw),
    "cumulative-bspline": lambda t, r, w, kw: qi.CumulativeBSpline(t, r, **kw),
}


@pytest.mark.parametrize(
    "method,kwargs",
    [
        ("slerp", {}),
        ("catmull-rom", {}),
        ("catmull-rom", {"parameterization": "centripetal"}),
        ("squad", {}),
        ("kochanek-bartels", {"tension": 0.3, "bias": -0.2}),
        ("hermite", {}),
        ("cumulative-bspline", {}),
    ],
)
def test_resample_matches_the_in_memory_curve_across_chunk_boundaries(client, method, kwargs):
    n = 203
    times, q, w = _keys(n, 5)
    ref = REFERENCE[method](times, quatkit.Rotation.from_quat(q), w, kwargs)
    # new times: every key time (the chunk boundaries of the keys included), points just
    # either side of each key-chunk boundary, a dense sweep and a little extrapolation
    edges = times[[0, 40, 80, 120, 160, 200]]
    dense = np.linspace(times[0] - 1, times[-1] + 1, 1501)
    near = np.concatenate([edges - 1e-9, edges + 1e-9, times])
    new = np.concatenate([dense, near])
    want = ref(new).as_quat()
    extra = {"angular_velocities": da.from_array(w, chunks=(40, 3))} if method == "hermite" else {}
    for key_chunks, new_chunks in ((40, 250), (7, 1000), (203, 97)):
        got = qd.resample(
            da.from_array(times, chunks=key_chunks),
            qd.Rotation.from_quat(da.from_array(q, chunks=(key_chunks, 4))),
            da.from_array(new, chunks=new_chunks),
            method=method,
            **extra,
            **kwargs,
        )
        assert got.chunks == da.from_array(new, chunks=new_chunks).chunks
        out = client.compute(got.as_quat(), sync=True)
        err = np.max(np.abs(out - want))
        assert err <= 1e-14, f"{method} keys/{key_chunks} new/{new_chunks}: {err:.3g}"


def test_resample_no_task_holds_the_whole_series(data, monkeypatch):
    n = 1000
    times = np.arange(n, dtype=float)
    r = qd.Rotation.from_quat(lazy(data["q"], 100))
    seen = []
    real = qd._window_eval

    def spy(method, kwargs, halo, n_keys, first_key, t_new, ts, qs, *vel):
        seen.append((first_key, len(ts)))
        return real(method, kwargs, halo, n_keys, first_key, t_new, ts, qs, *vel)

    monkeypatch.setattr(qd, "_window_eval", spy)
    new = lazy(np.linspace(0, n - 1, 400), 40)
    out = qd.resample(lazy(times, 100), r, new, "catmull-rom")
    got = out.as_quat().compute(scheduler="synchronous")
    want = qi.CatmullRom(times, quatkit.Rotation.from_quat(data["q"]))(new.compute()).as_quat()
    assert np.max(np.abs(got - want)) <= 1e-14
    # ten output chunks, each given at most its own key chunk and one neighbour each side
    assert len(seen) == 10
    assert max(k for _, k in seen) <= 300, seen


def test_resample_global_methods_say_they_need_memory(data):
    r = qd.Rotation.from_quat(lazy(data["q"]))
    t = lazy(np.arange(N, dtype=float))
    for method in qd.GLOBAL_METHODS:
        with pytest.raises(ValueError, match="needs the keys in memory"):
            qd.resample(t, r, t, method=method)
    with pytest.raises(ValueError, match="unknown method"):
        qd.resample(t, r, t, method="cubic")
    with pytest.raises(ValueError, match="angular_velocities"):
        qd.resample(t, r, t, method="hermite")
    with pytest.raises(ValueError, match="shape of `times`"):
        qd.resample(t[:10], r, t, method="slerp")


def test_zarr_round_trip(client, data, tmp_path):
    zarr = pytest.importorskip("zarr")
    src = tmp_path / "q.zarr"
    dst = tmp_path / "m.zarr"
    z = zarr.open_array(str(src), mode="w", shape=(N, 4), chunks=(CHUNKS, 4), dtype="f8")
    z[:] = data["q"]
    r = qd.Rotation.from_quat(da.from_zarr(str(src)))
    r.as_matrix().to_zarr(str(dst), compute=True)
    back = zarr.open_array(str(dst), mode="r")
    assert back.shape == (N, 3, 3)
    same(back[:], quatkit.Rotation.from_quat(data["q"]).as_matrix())
