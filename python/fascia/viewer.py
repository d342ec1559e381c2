"""The live viewer: runs a scene and serves a page that shows it and lets you grab its organs.

    python3 -m fascia.viewer SCENE [--port N] [--host H --allow-remote]
    fascia view SCENE [--port N]                      (the CLI runs this)

One server (Python's `websockets`) answers both the page's files and its WebSocket (/ws). It
listens on 127.0.0.1 unless --allow-remote is given with --host, and serves only the files of
the page's own folder (an allow-list made at start: any other path, `..` included, is a 404).

The simulation runs in one worker thread (the module releases the GIL while it steps), so the
server stays responsive while a step takes a second. The page's commands only set what the next
round of work does (play, grab a point, move its target, ...), and the worker applies them
between steps: a drag that sends a hundred targets during a slow step costs one move.

Messages (docs/python.md, "The viewer"): the page sends JSON commands; the server sends a JSON
"hello", JSON events, and binary messages that start with a 4-byte kind ("MESH" once per
connection, "FRAM" at the display rate), a uint32 length and that many bytes of JSON, padded to 4
bytes, then the arrays that the JSON lists, little-endian, one after the other.
"""

import argparse
import asyncio
import collections
import concurrent.futures
import http
import json
import mimetypes
import os
import pathlib
import signal
import struct
import sys
import time
import urllib.parse

import numpy as np

import fascia

try:
    import websockets
except ImportError:  # pragma: no cover - a clear message instead of a traceback
    websockets = None

DISPLAY_PERIOD_S = 1.0 / 30.0  # at most this many frames a second are sent
RATE_WINDOW_S = 5.0  # steps a second are counted over this window
LOOPBACK_HOSTS = {"127.0.0.1", "localhost", "::1"}
DEFAULT_PAGE_DIR = pathlib.Path(__file__).resolve().parent / "viewer_page"


# ---- The page's files -------------------------------------------------------------------------
def page_files(folder):
    """{url path: file} for every file in the page's folder: the only paths the server answers."""
    folder = pathlib.Path(folder)
    files = {}
    for path in folder.rglob("*"):
        if path.is_file():
            files["/" + path.relative_to(folder).as_posix()] = path
    if "/index.html" in files:
        files["/"] = files["/index.html"]
    return files


def http_response(status, body, content_type="text/plain; charset=utf-8"):
    headers = [("Content-Type", content_type), ("Content-Length", str(len(body))), ("Connection", "close"),
               ("Cache-Control", "no-store"), ("X-Content-Type-Options", "nosniff")]
    return status, headers, body


def answer_file_request(files, raw_path):
    """The HTTP answer to a GET of `raw_path`: a page file, or 404 for anything else."""
    path = urllib.parse.unquote(urllib.parse.urlsplit(raw_path).path)
    segments = path.split("/")
    if ".." in segments or "\\" in path or "\0" in path or path not in files:
        return http_response(http.HTTPStatus.NOT_FOUND, b"not found\n")
    file = files[path]
    content_type = mimetypes.guess_type(file.name)[0] or "application/octet-stream"
    if content_type.startswith("text/") or content_type.endswith("javascript"):
        content_type += "; charset=utf-8"
    return http_response(http.HTTPStatus.OK, file.read_bytes(), content_type)


# ---- Binary messages --------------------------------------------------------------------------
def pack_message(kind, header, arrays):
    """kind (4 ASCII bytes), uint32 JSON length, the JSON padded to 4 bytes, then the arrays."""
    header = dict(header)
    header["arrays"] = [[name, "f32" if a.dtype == np.float32 else "i32", int(a.size)] for name, a in arrays]
    text = json.dumps(header, separators=(",", ":"), allow_nan=False).encode()
    text += b" " * (-len(text) % 4)
    parts = [kind.encode("ascii"), struct.pack("<I", len(text)), text]
    parts += [np.ascontiguousarray(a).astype(a.dtype.newbyteorder("<"), copy=False).tobytes() for _, a in arrays]
    return b"".join(parts)


def value_range(values):
    """[min, max, 2nd percentile, 98th percentile] of the finite values: the page's colour map
    spans the percentiles, so that one hot spot (under a ligament, at a grab) does not wash out
    the rest; the legend gives both."""
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return [0.0, 0.0, 0.0, 0.0]
    low, high = np.percentile(finite, [2.0, 98.0])
    return [float(finite.min()), float(finite.max()), float(low), float(high)]


def vector3(value, name):
    """Three finite numbers, or ValueError."""
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ValueError(f"{name} must be a list of 3 numbers")
    try:
        v = [float(x) for x in value]
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a list of 3 numbers") from None
    if not all(np.isfinite(v)):
        raise ValueError(f"{name} must be finite")
    return v


# ---- The simulation side (runs in the worker thread) ------------------------------------------
class Work:
    """What the page asked for since the last round, taken at once by the worker."""

    def __init__(self):
        self.reset = False
        self.steps = 0  # single steps asked for ("step" while paused)
        self.grab = None  # (body, triangle, barycentric, target)
        self.target = None
        self.release = False

    def pending(self):
        return bool(self.reset or self.steps or self.grab or self.target or self.release)


class SceneRunner:
    """The simulation and what the viewer keeps about it: surfaces, the current grab, rates."""

    def __init__(self, sim):
        self.sim = sim
        self.dynamic = sim.dynamic
        self.bodies = list(sim.bodies)
        self.meshes = {}
        for name in self.bodies:
            s = sim.surface(name)
            self.meshes[name] = {"triangles": np.asarray(s["triangles"], dtype=np.int32),
                                 "rest_points": np.asarray(s["rest_points"], dtype=np.float64),
                                 "von_mises": "von_mises" in s}
        self.grab_id = None
        self.step_times = collections.deque()
        self.status = sim.status
        self.error = None  # the last command's error, shown once
        self.diverged_message = None

    def mesh_message(self):
        arrays, bodies = [], []
        for name in self.bodies:
            t = self.meshes[name]["triangles"]
            bodies.append({"name": name, "points": int(len(self.meshes[name]["rest_points"])), "triangles": int(len(t)),
                           "von_mises": self.meshes[name]["von_mises"]})
            arrays.append((name + ".triangles", t.reshape(-1)))
        return pack_message("MESH", {"bodies": bodies, "dynamic": self.dynamic}, arrays)

    def frame_message(self, playing, wall_s):
        arrays, bodies = [], []
        for name in self.bodies:
            s = self.sim.surface(name)
            points = np.asarray(s["points"], dtype=np.float32).reshape(-1)
            displacement = np.linalg.norm(np.asarray(s["displacement"]), axis=1).astype(np.float32)
            body = {"name": name, "displacement": value_range(displacement), "von_mises": None}
            arrays += [(name + ".points", points), (name + ".displacement", displacement)]
            if "von_mises" in s:  # shells have none (sim/body_output.hpp)
                von_mises = np.asarray(s["von_mises"], dtype=np.float32)
                body["von_mises"] = value_range(von_mises)
                arrays.append((name + ".von_mises", von_mises))
            bodies.append(body)
        header = {"time": self.sim.time, "dt": self.sim.dt if self.dynamic else 0.0, "steps": self.sim.steps_done,
                  "wall": wall_s, "steps_per_s": self.steps_per_s(), "status": self.status, "playing": playing,
                  "grab": self.grab_id is not None, "bodies": bodies, "error": self.error or self.diverged_message}
        return pack_message("FRAM", header, arrays)

    def steps_per_s(self):
        """Over the steps of the last RATE_WINDOW_S seconds (slow scenes take a second a step)."""
        now = time.monotonic()
        while self.step_times and now - self.step_times[0] > RATE_WINDOW_S:
            self.step_times.popleft()
        if len(self.step_times) < 2:
            return 0.0
        return (len(self.step_times) - 1) / max(self.step_times[-1] - self.step_times[0], 1e-9)

    def rest_point(self, body, triangle, barycentric):
        mesh = self.meshes[body]
        corners = mesh["rest_points"][mesh["triangles"][triangle]]
        return np.asarray(barycentric, dtype=np.float64) @ corners, corners.mean(axis=0)

    def start_grab(self, body, triangle, barycentric, target):
        """A spring from the material point under the pointer to `target`. A point of the
        surface may lie a rounding error outside the body's shape: then it is taken a little inside."""
        if body not in self.meshes or not (0 <= triangle < len(self.meshes[body]["triangles"])):
            raise ValueError(f"grab: no triangle {triangle} on body '{body}'")
        point, inside = self.rest_point(body, triangle, barycentric)
        last = None
        for inward in (0.0, 1e-3, 1e-2, 0.05, 0.2):
            try:
                self.grab_id = self.sim.grab(body, point + inward * (inside - point), target)
                return
            except ValueError as e:
                last = e
        raise last

    def apply(self, work):
        """The page's commands, between steps."""
        if work.reset:
            self.sim.reset()
            self.status = self.sim.status
            self.diverged_message = None
            self.grab_id = None
            self.step_times.clear()
        if work.release and self.grab_id is not None:
            self.sim.release(self.grab_id)
            self.grab_id = None
        if work.grab is not None:
            if self.grab_id is not None:
                self.sim.release(self.grab_id)
                self.grab_id = None
            self.start_grab(*work.grab)
        if work.target is not None and self.grab_id is not None:
            self.sim.move_grab(self.grab_id, work.target)

    def advance(self, steps, budget_s, sim_time_limit):
        """Up to `steps` steps, stopping after `budget_s` of wall time or at `sim_time_limit`
        (simulated time may not run ahead of the wall clock). A static scene is solved once a
        round: its equilibrium under the grab as it is now. Returns the steps done."""
        started = time.monotonic()
        done = 0
        if not self.dynamic:
            steps = min(steps, 1)
        while done < steps:
            if self.dynamic and sim_time_limit is not None and self.sim.time >= sim_time_limit:
                break
            self.status = self.sim.step(1) if self.dynamic else self.sim.solve_static()
            done += 1
            self.step_times.append(time.monotonic())
            if self.status == "diverged":
                message = self.sim.summary()["solver"].get("message", "no message")
                self.diverged_message = f"the simulation diverged at t = {self.sim.time:.4g} s: {message}"
                break
            if time.monotonic() - started >= budget_s:
                break
        return done


# ---- The server -------------------------------------------------------------------------------
class Viewer:
    def __init__(self, runner, files):
        self.runner = runner
        self.files = files
        self.clients = set()
        self.work = Work()
        self.playing = False
        self.play_started = None  # (wall clock, simulated time) when play was pressed
        self.wake = asyncio.Event()
        self.started = time.monotonic()
        self.executor = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="fascia-sim")

    # Commands from the page (asyncio thread: they only record what to do).
    def command(self, message):
        """One command from the page; ValueError for anything malformed (the page is told)."""
        if not isinstance(message, dict):
            raise ValueError("a command is a JSON object")
        cmd = message.get("cmd")
        if cmd == "play":
            self.playing = True
            self.play_started = None
        elif cmd == "pause":
            self.playing = False
        elif cmd == "step":
            self.work.steps += 1
        elif cmd == "reset":
            self.work = Work()
            self.work.reset = True
            self.playing = False
        elif cmd == "grab":
            target = vector3(message.get("target"), "target")
            barycentric = vector3(message.get("barycentric"), "barycentric")
            triangle = message.get("triangle")
            if not isinstance(triangle, int) or isinstance(triangle, bool):
                raise ValueError("triangle must be an integer")
            self.work.grab = (str(message.get("body")), triangle, barycentric, target)
            self.work.target = None
            self.work.release = False
        elif cmd == "drag":
            self.work.target = vector3(message.get("target"), "target")
        elif cmd == "release":
            self.work.release = True
            self.work.grab = None
            self.work.target = None
        else:
            raise ValueError(f"unknown command {cmd!r}")
        self.wake.set()

    def take_work(self):
        work, self.work = self.work, Work()
        return work

    def round_of_work(self, work, playing, sim_time_limit):
        """In the worker thread: the commands, some steps, and the frame to show."""
        self.runner.error = None
        try:
            self.runner.apply(work)
        except (ValueError, KeyError, IndexError, TypeError) as e:
            self.runner.error = str(e)
        steps = work.steps + (1_000_000 if playing else 0)
        if steps and self.runner.status != "diverged":
            self.runner.advance(steps, DISPLAY_PERIOD_S, sim_time_limit if playing else None)
        return self.runner.frame_message(playing, time.monotonic() - self.started)

    def sim_time_limit(self):
        """While playing, simulated time keeps to wall time (no faster than real time)."""
        now = time.monotonic()
        if self.play_started is None:
            self.play_started = (now, self.runner.sim.time)
        wall0, sim0 = self.play_started
        return sim0 + (now - wall0)

    async def simulation_loop(self):
        loop = asyncio.get_running_loop()
        while True:
            if not (self.playing or self.work.pending()):
                self.wake.clear()
                await self.wake.wait()
                continue
            playing = self.playing
            limit = self.sim_time_limit() if playing else None
            work = self.take_work()
            round_started = time.monotonic()
            frame = await loop.run_in_executor(self.executor, self.round_of_work, work, playing, limit)
            if playing and self.runner.status == "diverged":
                self.playing = False  # diverged: the frame says so, the state is the last good one
            await self.broadcast(frame)
            spare = DISPLAY_PERIOD_S - (time.monotonic() - round_started)
            if spare > 0:
                await asyncio.sleep(spare)

    async def broadcast(self, message):
        for ws in list(self.clients):
            try:
                await ws.send(message)
            except websockets.ConnectionClosed:
                self.clients.discard(ws)

    async def process_request(self, path, request_headers):
        if urllib.parse.urlsplit(path).path == "/ws":
            return None  # the WebSocket handshake goes on
        return answer_file_request(self.files, path)

    async def client(self, ws, path=None):
        self.clients.add(ws)
        try:
            loop = asyncio.get_running_loop()
            hello = {"type": "hello", "bodies": self.runner.bodies, "dynamic": self.runner.dynamic}
            await ws.send(json.dumps(hello))
            await ws.send(self.runner.mesh_message())
            frame = await loop.run_in_executor(self.executor, self.runner.frame_message, self.playing,
                                               time.monotonic() - self.started)
            await ws.send(frame)
            async for text in ws:
                try:
                    self.command(json.loads(text))
                except (ValueError, KeyError, TypeError) as e:
                    await ws.send(json.dumps({"type": "error", "message": f"bad command: {e}"}))
        except websockets.ConnectionClosed:
            pass
        finally:
            self.clients.discard(ws)


async def serve(viewer, host, port, ready):
    """Serves until SIGINT or SIGTERM (also when the parent ignores SIGINT, as a shell does for
    a job in the background)."""
    loop = asyncio.get_running_loop()
    stop = asyncio.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    async with websockets.serve(viewer.client, host, port, process_request=viewer.process_request,
                                max_size=1 << 16, compression=None) as server:
        bound = server.sockets[0].getsockname()
        shown = f"[{bound[0]}]" if ":" in bound[0] else bound[0]
        ready(f"http://{shown}:{bound[1]}/")
        simulation = asyncio.create_task(viewer.simulation_loop())
        stopped = asyncio.create_task(stop.wait())
        await asyncio.wait({simulation, stopped}, return_when=asyncio.FIRST_COMPLETED)
        simulation.cancel()
        if simulation.done() and not simulation.cancelled() and simulation.exception():
            raise simulation.exception()


def parse_arguments(argv):
    p = argparse.ArgumentParser(prog="fascia view", description="Run a scene live and serve a page that shows it.")
    p.add_argument("scene", help="scene file (YAML)")
    p.add_argument("--port", type=int, default=8080, help="port (0: any free one; default 8080)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--allow-remote", action="store_true",
                   help="allow --host to be an address other than loopback (anyone who reaches it can steer the run)")
    p.add_argument("--page", default=str(DEFAULT_PAGE_DIR), help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.host not in LOOPBACK_HOSTS and not args.allow_remote:
        p.error(f"--host {args.host} is not a loopback address: add --allow-remote to serve on it")
    if not 0 <= args.port <= 65535:
        p.error(f"--port {args.port} is not a port number (0 to 65535)")
    return args


def main(argv=None):
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    if websockets is None:
        print("error: the viewer needs Python's websockets (Debian: python3-websockets)", file=sys.stderr)
        return 2
    files = page_files(args.page)
    if "/index.html" not in files:
        print(f"error: the viewer's page is not built: no index.html in {args.page} "
              "(build the target fascia_viewer_page; it needs npm)", file=sys.stderr)
        return 2
    try:
        sim = fascia.Simulation(args.scene)
    except fascia.SceneError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"error: {args.scene}: {e}", file=sys.stderr)
        return 2
    viewer = Viewer(SceneRunner(sim), files)

    def ready(url):
        print(f"fascia view: {args.scene} on {url} (Ctrl-C stops)", flush=True)

    try:
        asyncio.run(serve(viewer, args.host, args.port, ready))
    except KeyboardInterrupt:
        pass
    except OSError as e:
        print(f"error: cannot listen on {args.host}:{args.port}: {e.strerror or e}", file=sys.stderr)
        return 2
    finally:
        viewer.executor.shutdown(wait=False, cancel_futures=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
