"""The viewer's server side without a browser (python/fascia/viewer.py): which paths it serves,
the binary message format, a grab through the viewer's runner, and the command line. The page
itself is tested in a real browser by python/viewer_page/test_viewer.mjs (ctest viewer_in_browser)."""

import http
import json
import struct

import numpy as np
import pytest

import fascia
from fascia import viewer

from conftest import SOURCE_DIR

ORGAN = SOURCE_DIR / "python" / "viewer_page" / "organ.yaml"


@pytest.fixture
def page(tmp_path):
    folder = tmp_path / "page"
    (folder / "sub").mkdir(parents=True)
    (folder / "index.html").write_text("<html>page</html>")
    (folder / "main.js").write_text("console.log(1)")
    (folder / "sub" / "a.txt").write_text("a")
    (tmp_path / "secret.txt").write_text("secret")
    return viewer.page_files(folder)


def test_serves_the_page_files(page):
    for path, body in [("/", b"<html>page</html>"), ("/index.html", b"<html>page</html>"), ("/main.js", b"console.log(1)"),
                       ("/sub/a.txt", b"a"), ("/main.js?v=2", b"console.log(1)")]:
        status, headers, content = viewer.answer_file_request(page, path)
        assert status == http.HTTPStatus.OK and content == body, path
    assert "javascript" in dict(viewer.answer_file_request(page, "/main.js")[1])["Content-Type"]


@pytest.mark.parametrize("path", ["/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt",
                                  "/..\\secret.txt", "/sub/..", "/missing.js", "//secret.txt", "/index.html%00",
                                  "/sub", "/sub/"])
def test_refuses_every_other_path(page, path):
    status, _, content = viewer.answer_file_request(page, path)
    assert status == http.HTTPStatus.NOT_FOUND and b"secret" not in content


def unpack(message):
    """The page's decoder (main.js, unpack) in Python."""
    kind = message[:4].decode()
    (length,) = struct.unpack("<I", message[4:8])
    assert (8 + length) % 4 == 0
    header = json.loads(message[8:8 + length])
    arrays, offset = {}, 8 + length
    for name, dtype, count in header["arrays"]:
        arrays[name] = np.frombuffer(message, dtype="<f4" if dtype == "f32" else "<i4", count=count, offset=offset)
        offset += 4 * count
    assert offset == len(message)
    return kind, header, arrays


def test_messages_carry_the_surfaces():
    sim = fascia.Simulation(str(ORGAN))
    runner = viewer.SceneRunner(sim)
    kind, header, arrays = unpack(runner.mesh_message())
    surface = sim.surface("organ")
    assert kind == "MESH" and header["bodies"][0]["name"] == "organ" and header["dynamic"] is True
    np.testing.assert_array_equal(arrays["organ.triangles"].reshape(-1, 3), surface["triangles"])
    sim.set_gravity([0, -9.81, 0])
    sim.step(5)
    kind, header, arrays = unpack(runner.frame_message(playing=True, wall_s=1.5))
    surface = sim.surface("organ")
    assert kind == "FRAM" and header["time"] == pytest.approx(0.05) and header["steps"] == 5 and header["dt"] == 0.01
    np.testing.assert_allclose(arrays["organ.points"].reshape(-1, 3), surface["points"], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(arrays["organ.von_mises"], surface["von_mises"], rtol=1e-6)
    np.testing.assert_allclose(arrays["organ.displacement"], np.linalg.norm(surface["displacement"], axis=1), rtol=1e-6)
    vm = header["bodies"][0]["von_mises"]
    assert vm[1] == pytest.approx(surface["von_mises"].max(), rel=1e-6)
    assert vm[0] <= vm[2] <= vm[3] <= vm[1] and vm[3] == pytest.approx(np.percentile(arrays["organ.von_mises"], 98), rel=1e-6)


def test_a_grab_on_a_triangle_pulls_that_point_and_lets_go():
    sim = fascia.Simulation(str(ORGAN))
    runner = viewer.SceneRunner(sim)
    triangles = runner.meshes["organ"]["triangles"]
    rest = runner.meshes["organ"]["rest_points"]
    top = int(np.argmax(rest[triangles].mean(axis=1)[:, 2]))  # a triangle of the top face
    point = rest[triangles[top]].mean(axis=0)
    work = viewer.Work()
    work.grab = ("organ", top, [1 / 3, 1 / 3, 1 / 3], (point + [0.03, 0, 0]).tolist())
    runner.apply(work)
    assert runner.grab_id is not None
    runner.advance(300, budget_s=60, sim_time_limit=None)
    moved = sim.surface("organ")["points"][triangles[top]].mean(axis=0) - point
    assert 0.005 < moved[0] < 0.03 and abs(moved[1]) < 0.2 * moved[0]
    work = viewer.Work()
    work.release = True
    runner.apply(work)
    runner.advance(400, budget_s=60, sim_time_limit=None)
    assert runner.status == "converged"
    back = sim.surface("organ")["points"][triangles[top]].mean(axis=0) - point
    assert np.linalg.norm(back) < 0.02 * moved[0]


def test_a_bad_grab_is_an_error_not_a_crash():
    runner = viewer.SceneRunner(fascia.Simulation(str(ORGAN)))
    work = viewer.Work()
    work.grab = ("organ", 10 ** 6, [1, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="no triangle"):
        runner.apply(work)
    work.grab = ("liver", 0, [1, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="no triangle"):
        runner.apply(work)


def test_the_command_line_keeps_to_loopback():
    assert viewer.parse_arguments(["s.yaml"]).host == "127.0.0.1"
    assert viewer.parse_arguments(["s.yaml", "--port", "0"]).port == 0
    with pytest.raises(SystemExit):
        viewer.parse_arguments(["s.yaml", "--host", "0.0.0.0"])
    assert viewer.parse_arguments(["s.yaml", "--host", "0.0.0.0", "--allow-remote"]).host == "0.0.0.0"
    with pytest.raises(SystemExit):
        viewer.parse_arguments(["s.yaml", "--port", "70000"])


def test_a_bad_scene_exits_2_with_its_message(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(ORGAN.read_text().replace("poisson: 0.4", "poisson: 0.5"))
    page = tmp_path / "page"
    page.mkdir()
    (page / "index.html").write_text("<html></html>")
    assert viewer.main([str(bad), "--port", "0", "--page", str(page)]) == 2
    assert "bad.yaml:" in capsys.readouterr().err


def test_a_shell_has_displacement_and_no_von_mises():
    # A shell's surface is its mid-surface: no strain of its own, so no false zero stress.
    sim = fascia.Simulation(str(SOURCE_DIR / "examples" / "shell_plate.yaml"))
    name = sim.bodies[0]
    assert "von_mises" not in sim.surface(name) and sim.surface(name)["displacement"].shape[1] == 3
    runner = viewer.SceneRunner(sim)
    _, header, arrays = unpack(runner.frame_message(playing=False, wall_s=0.0))
    assert header["bodies"][0]["von_mises"] is None and name + ".von_mises" not in arrays
    assert unpack(runner.mesh_message())[1]["bodies"][0]["von_mises"] is False


@pytest.mark.parametrize("message", [[1], "play", {"cmd": "jump"}, {"cmd": "drag", "target": [0, 0]},
                                     {"cmd": "drag", "target": [0, "x", 0]}, {"cmd": "drag", "target": [0, float("nan"), 0]},
                                     {"cmd": "grab", "body": "organ", "triangle": 1.5, "barycentric": [1, 0, 0], "target": [0, 0, 0]},
                                     {"cmd": "grab", "body": "organ", "triangle": 0, "target": [0, 0, 0]}])
def test_a_malformed_command_is_refused_with_a_message(message):
    v = viewer.Viewer(viewer.SceneRunner(fascia.Simulation(str(ORGAN))), {})
    with pytest.raises(ValueError):
        v.command(message)
    assert v.work.grab is None and v.work.target is None


def test_a_static_scene_is_solved_once_a_round():
    # Play on a static scene solves its equilibrium again each round (under the grab as it is),
    # once: not as many times as fit in the display period.
    sim = fascia.Simulation(str(SOURCE_DIR / "examples" / "shell_plate.yaml"))
    runner = viewer.SceneRunner(sim)
    assert not runner.dynamic
    assert runner.advance(10 ** 6, budget_s=5.0, sim_time_limit=None) == 1
    assert runner.status == "converged"
