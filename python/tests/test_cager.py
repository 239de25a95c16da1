"""The Python package against the CLI (bit for bit) and against the properties of its results."""

import _thread
import signal
import threading
import time

import numpy as np
import pytest

import cager
from conftest import DATA, need, run_cli


def test_fit_matches_cli_bit_for_bit(cli_fit, py_fit):
    path, summary = cli_fit
    cli = cager.read(str(path))
    assert py_fit.cages.shape == cli.cages.shape == (6, 252, 3)
    # The file stores float32: the Python fit rounded the same way gives the same bits.
    assert np.array_equal(py_fit.cages.astype(np.float32), cli.cages.astype(np.float32))
    assert np.array_equal(py_fit.handles, cli.handles)
    assert py_fit.frame_names == cli.frame_names
    assert py_fit.params == cli.params
    # The measured errors are computed from the float64 cages: equal to the last bit as well.
    assert py_fit.summary["error"] == summary["error"]
    assert py_fit.summary["per_frame"] == summary["per_frame"]
    assert py_fit.summary["cond_phi"] == summary["cond_phi"]


def test_save_writes_the_cli_file(cli_fit, py_fit, tmp_path):
    out = tmp_path / "py.cager"
    py_fit.save(str(out))
    again = cager.read(out)
    cli = cager.read(cli_fit[0])
    assert np.array_equal(again.cages, cli.cages)
    assert np.array_equal(again.rest_vertices, cli.rest_vertices)
    assert np.array_equal(again.rest_faces, cli.rest_faces)
    assert np.array_equal(again.cage_vertices, cli.cage_vertices)
    assert np.array_equal(again.cage_faces, cli.cage_faces)
    assert again.summary["error"] == cli.summary["error"]


def test_fit_from_arrays_equals_fit_from_files(crane_files, crane_cage, py_fit):
    frames, faces = cager.read_frames([str(f) for f in crane_files])
    assert frames.shape == (6, 10002, 3) and frames.dtype == np.float64
    assert faces.shape == (20000, 3) and faces.dtype == np.int64
    cv, cf = py_fit.cage_vertices, py_fit.cage_faces
    arr = cager.fit(frames, (cv, cf), faces=faces)
    assert np.array_equal(arr.cages, py_fit.cages)
    assert np.array_equal(arr.rest_faces, faces)


def test_mean_value_coordinates_match_cli(cager_bin, crane_files, py_fit, tmp_path):
    out = tmp_path / "phi.npy"
    run_cli(cager_bin, "coords", "--cage", DATA / "cages" / "crane_f0_nestedcage_500.obj",
            "--points", crane_files[0], "-o", out)
    cli = np.load(out)
    pts = py_fit.rest_vertices
    phi = cager.mean_value_coordinates(py_fit.cage_vertices, py_fit.cage_faces, pts)
    assert phi.shape == (10002, 252) and phi.flags["C_CONTIGUOUS"]
    assert np.array_equal(phi, cli)
    assert np.allclose(phi.sum(axis=1), 1.0, atol=1e-12)
    assert np.allclose(phi @ py_fit.cage_vertices, pts, atol=1e-9)
    assert np.array_equal(py_fit.phi, phi)


def test_cage_fit_solves_the_frames_of_fit(crane_files, py_fit):
    frames, _ = cager.read_frames([str(f) for f in crane_files])
    solver = cager.CageFit(py_fit.phi, py_fit.cage_vertices, py_fit.cage_faces)
    assert np.array_equal(solver.handles, py_fit.handles)
    # The pipeline solves up to 16 consecutive frames in one product, as solve_block does.
    assert np.array_equal(solver.solve_block(frames), py_fit.cages)
    one = solver.solve(frames[0])
    assert one.shape == (252, 3)
    assert np.allclose(one, py_fit.cages[0], rtol=0, atol=1e-12)
    two = solver.solve(frames[1], prev=one)
    assert np.allclose(two, py_fit.cages[1], rtol=0, atol=1e-12)


def test_options_change_the_fit_and_defaults_round_trip(crane_files, crane_cage, py_fit):
    files = [str(f) for f in crane_files]
    explicit = cager.fit(files, str(crane_cage), **cager.default_options())
    assert np.array_equal(explicit.cages, py_fit.cages)
    other = cager.fit(files, str(crane_cage), rows="handles", hard_split=True)
    assert not np.array_equal(other.cages, py_fit.cages)
    assert other.params["fit"]["rows"] == {"kind": "handles"}
    assert other.params["fit"]["prior_weight"] is None


def test_reconstruct_and_deform_are_phi_times_the_cage(py_fit):
    phi = py_fit.phi
    for k in (0, -1):
        assert np.allclose(py_fit.reconstruct(k), phi @ py_fit.cages[k], rtol=0, atol=1e-12)
    moved = py_fit.cages[2].copy()
    moved[7] += [0.01, -0.02, 0.03]
    assert np.allclose(py_fit.deform(moved), phi @ moved, rtol=0, atol=1e-12)
    with pytest.raises(IndexError, match="frame 6 out of range"):
        py_fit.reconstruct(6)
    # The summary's RMS error is that of reconstruct against the frames.
    assert py_fit.summary["error"]["rms"] > 0


def test_with_cages_saves_the_edit(py_fit, tmp_path):
    cages = py_fit.cages.copy()
    cages[3, 5] += 0.05
    edited = py_fit.with_cages(cages)
    out = tmp_path / "edited.cager"
    edited.save(out)
    back = cager.read(out)
    assert np.array_equal(back.cages, cages.astype(np.float32).astype(np.float64))
    assert back.summary["edited_cages"] is True
    with pytest.raises(ValueError, match="#CV = 252"):
        py_fit.with_cages(cages[:, :10])


def test_select_handles_dominates(py_fit):
    phi = py_fit.phi
    rows = cager.select_handles(phi)
    assert rows.dtype == np.int64 and len(set(rows.tolist())) == 252
    b = phi @ np.linalg.inv(phi[rows])
    assert np.abs(b).max() <= 1.01 + 1e-9
    rect = cager.select_handles(phi, k=300)
    assert len(set(rect.tolist())) == 300


def test_compress_matches_cli_and_bounds_the_error(cager_bin, cli_fit, crane_files, tmp_path):
    frames, _ = cager.read_frames([str(f) for f in crane_files])
    cli_out = tmp_path / "cli.cgz"
    run_cli(cager_bin, "compress", cli_fit[0], "--frames", *crane_files, "--max-error", "0.1",
            "-o", cli_out, "--json")
    py_out = tmp_path / "py.cgz"
    report = cager.compress(str(cli_fit[0]), str(py_out), frames=frames, max_error=0.1)
    assert py_out.read_bytes() == cli_out.read_bytes()
    assert report["worst_frame_error"] <= 0.1
    decoded, faces = cager.read(py_out)
    assert decoded.shape == frames.shape and faces.shape == (20000, 3)
    diag = np.linalg.norm(frames[0].max(0) - frames[0].min(0))
    rms = 100 * np.sqrt(((decoded - frames) ** 2).sum(-1).mean(-1)) / diag
    assert rms.max() <= 0.1
    again, _ = cager.decompress(str(py_out))
    assert np.array_equal(again, decoded)


def test_read_frames_md2():
    md2 = need(DATA / "md2" / "faerie.md2")
    frames, faces = cager.read_frames(md2)
    assert frames.shape == (198, 366, 3)
    assert faces.shape[1] == 3 and faces.max() < 366 and faces.min() >= 0


def test_bad_arrays_name_the_argument():
    cv = np.eye(4, 3)
    cf = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2]])
    with pytest.raises(ValueError, match=r"cage_v: expected a #CV by 3 float64 array, got shape \(4, 2\)"):
        cager.mean_value_coordinates(np.zeros((4, 2)), cf, np.zeros((1, 3)))
    with pytest.raises(TypeError, match="points: .*dtype <U1"):
        cager.mean_value_coordinates(cv, cf, np.array([["a", "b", "c"]]))
    with pytest.raises(TypeError, match="cage_f: expected a #F by 3 integer array"):
        cager.mean_value_coordinates(cv, cf.astype(float), np.zeros((1, 3)))
    with pytest.raises(ValueError, match="cage_f: face 1 has the negative vertex index -1"):
        cager.mean_value_coordinates(cv, [[0, 1, 2], [0, -1, 3]], np.zeros((1, 3)))
    with pytest.raises(cager.CagerError):
        cager.mean_value_coordinates(cv, [[0, 1, 9]], np.zeros((1, 3)))
    with pytest.raises(TypeError, match="unexpected option 'tua'"):
        cager.fit(np.zeros((2, 5, 3)), (cv, cf), tua=0.1)
    with pytest.raises(ValueError, match="option laplacian: unknown Laplacian 'x'"):
        cager.fit(np.zeros((2, 5, 3)), (cv, cf), laplacian="x")


def test_non_contiguous_and_integer_inputs_are_converted(py_fit):
    cv, cf = py_fit.cage_vertices, py_fit.cage_faces
    pts = py_fit.rest_vertices[:50]
    ref = cager.mean_value_coordinates(cv, cf, pts)
    fortran = np.asfortranarray(pts)
    assert np.array_equal(cager.mean_value_coordinates(cv, cf.astype(np.int32), fortran), ref)
    assert np.array_equal(cager.mean_value_coordinates(cv.tolist(), cf.tolist(), pts[::1]), ref)


def test_library_errors_are_cager_errors(tmp_path):
    with pytest.raises(cager.CagerError, match="no-such.cager"):
        cager.read(str(tmp_path / "no-such.cager"))
    bad = tmp_path / "bad.cager"
    bad.write_bytes(b"CAGER\0\r\n" + b"\0" * 10)
    with pytest.raises(cager.CagerError, match="bad.cager"):
        cager.read(bad)


def test_frames_of_the_wrong_size_are_refused(py_fit):
    solver = cager.CageFit(py_fit.phi, py_fit.cage_vertices, py_fit.cage_faces)
    with pytest.raises(ValueError, match="frame: expected #V = 10002 vertices"):
        solver.solve(np.zeros((10, 3)))
    with pytest.raises(ValueError, match="prev: expected #CV = 252 vertices"):
        solver.solve(py_fit.rest_vertices, prev=np.zeros((3, 3)))


def test_progress_callback_and_its_exception(crane_files, crane_cage):
    seen = []
    files = [str(f) for f in crane_files]
    cager.fit(files, str(crane_cage), block=2, progress=lambda d, t: seen.append((d, t)))
    assert seen == [(2, 6), (4, 6), (6, 6)]

    def stop(done, total):
        raise RuntimeError(f"stop at {done}")

    with pytest.raises(RuntimeError, match="stop at 2"):
        cager.fit(files, str(crane_cage), block=2, progress=stop)


def test_ctrl_c_interrupts_a_long_call(py_fit):
    # Φ of 200k points takes seconds; Ctrl-C (SIGINT's handler, as interrupt_main runs it) stops
    # the wait at once.
    # A process started in the background by a shell inherits SIGINT ignored, and then Python
    # installs no handler for interrupt_main to run: the test puts Python's own handler in place.
    pts = np.repeat(py_fit.rest_vertices, 20, axis=0)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.2, _thread.interrupt_main)
        t0 = time.perf_counter()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            cager.mean_value_coordinates(py_fit.cage_vertices, py_fit.cage_faces, pts)
        waited = time.perf_counter() - t0
        timer.join()
    finally:
        signal.signal(signal.SIGINT, previous)
    assert waited < 2.0


def test_gil_is_released_during_a_fit(crane_files, crane_cage):
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    try:
        cager.fit([str(f) for f in crane_files], str(crane_cage))
    finally:
        done.set()
        t.join()
    assert len(ticks) > 10


def test_generate_cage_matches_cli(cager_bin, tmp_path):
    hand = need(DATA / "meshes" / "hand.off")
    out = tmp_path / "cli_cage.obj"
    run_cli(cager_bin, "cage", hand, "--vertices", 60, "-o", out)
    frames, faces = cager.read_frames(hand)
    cv, cf, quality = cager.generate_cage(frames[0], faces, vertices=60)
    cli_v, cli_f = cager.read_frames(out)
    assert np.array_equal(cv, cli_v[0]) and np.array_equal(cf, cli_f)
    assert quality["closed_manifold"] and quality["vertices_outside"] == 0
    assert abs(quality["vertices"] - 60) <= 0.2 * 60
    # The cage is usable: Φ of the mesh in it is a partition of unity.
    phi = cager.mean_value_coordinates(cv, cf, frames[0])
    assert np.allclose(phi.sum(axis=1), 1.0, atol=1e-12)


def test_top_k_is_a_sparse_phi_near_the_dense_product(py_fit):
    cols, weights, report = py_fit.top_k(16)
    n, m = py_fit.phi.shape
    assert cols.shape == weights.shape == (n, min(16, m))
    assert cols.min() >= 0 and cols.max() < m
    assert np.allclose(weights.sum(1), 1, rtol=0, atol=1e-9)
    diag = np.linalg.norm(py_fit.rest_vertices.max(0) - py_fit.rest_vertices.min(0))

    def gap_of(cols, weights):
        """Largest |sparse - dense| over every frame, % of the diagonal."""
        return max(
            np.linalg.norm((weights[..., None] * c[cols]).sum(1) - py_fit.reconstruct(k), axis=1).max()
            for k, c in enumerate(py_fit.cages)
        ) / diag * 100

    gap = gap_of(cols, weights)
    # The reported gap is measured on sampled vertices, the bound holds on all of them.
    assert 0 < report["gap_max_percent"] <= gap * 1.0001 <= report["bound_percent"] * 1.0001
    assert report["bytes"] == n * min(16, m) * 12
    # More coordinates close the gap.
    assert gap_of(*py_fit.top_k(32)[:2]) < gap
    with pytest.raises(cager.CagerError, match="at least 1"):
        py_fit.top_k(0)
