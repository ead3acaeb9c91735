"""A rerun gRPC server on localhost for the tests, started by them: rerun's own command line
(``rerun --port P --save FILE``) receives what a run streams and writes it to a file, as a viewer would show it."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path


def rrd_rows(path) -> dict[str, int]:
    """Rows per entity path in a .rrd file (a file still being written is read as far as it goes)."""
    import warnings

    from rerun.chunk import RrdReader

    rows: dict[str, int] = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a file without its footer yet (being written) is read by a whole scan
        for chunk in RrdReader(str(path)).stream().to_chunks():
            rows[chunk.entity_path] = rows.get(chunk.entity_path, 0) + chunk.num_rows
    return rows


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _accepts(port: int) -> bool:
    with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", port), timeout=1):
        return True
    return False


def _start(argv: list[str], **popen) -> subprocess.Popen:
    """``python -m rerun ARGV`` in a session (process group) of its own: ``python -m rerun`` runs rerun's binary as
    a child, which outlived a terminated wrapper (orphaned servers and headless viewers were found still running
    an hour after their tests)."""
    return subprocess.Popen([sys.executable, "-m", "rerun", *argv], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True, **popen)


def _stop(process: subprocess.Popen) -> None:
    """End the wrapper and rerun's binary with it (the whole process group), killing what ignores SIGTERM."""
    for sig, wait in ((signal.SIGTERM, 20), (signal.SIGKILL, 5)):
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, sig)
        try:
            process.wait(timeout=wait)
            break
        except subprocess.TimeoutExpired:
            continue


class LocalServer:
    """``rerun --port P --save FILE`` in a process of its own; :attr:`url` is where a run streams to."""

    def __init__(self, saved: Path):
        self.saved = Path(saved)
        self.port = _free_port()
        self.url = f"rerun+http://127.0.0.1:{self.port}/proxy"
        self.process = _start(["--port", str(self.port), "--save", str(self.saved)])
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if _accepts(self.port):
                return
            if self.process.poll() is not None:
                raise RuntimeError(f"the rerun server ended at its start (status {self.process.returncode})")
            time.sleep(0.2)
        self.close()
        raise RuntimeError("the rerun server did not listen within 60 s")

    def rows_when(self, wanted: dict[str, int], timeout: float = 60.0) -> dict[str, int]:
        """The saved file's rows once every entity of ``wanted`` has its rows there (or as they are after
        ``timeout`` s)."""
        deadline = time.monotonic() + timeout
        rows: dict[str, int] = {}
        while time.monotonic() < deadline:
            if self.saved.exists():
                with contextlib.suppress(Exception):  # a message half written
                    rows = rrd_rows(self.saved)
                if all(rows.get(entity) == count for entity, count in wanted.items()):
                    break
            time.sleep(0.5)
        return rows

    def close(self) -> None:
        _stop(self.process)


VULKAN_DRIVERS = Path("/usr/share/vulkan/icd.d")
"""Where the Vulkan loader finds its drivers (Debian's mesa-vulkan-drivers puts the software one, lavapipe, here)."""


def software_vulkan() -> bool:
    """Whether this machine has a Vulkan driver for rerun's viewer to render with without a GPU or a display
    (Mesa's lavapipe: Debian's package mesa-vulkan-drivers)."""
    return VULKAN_DRIVERS.is_dir() and any(VULKAN_DRIVERS.glob("lvp_icd*.json"))


class HeadlessViewer:
    """rerun's own viewer, headless (``rerun --headless``, an offscreen window rendered by lavapipe), driven through
    rerun's viewer client: what a reviewing engineer sees, checked without a screen.

    The viewer picks OpenGL by default, which fails offscreen here ("Failed to get render context"); it is told to
    render with Vulkan (``WGPU_BACKEND``)."""

    def __init__(self, window: str = "1920x1080"):
        import os

        from rerun.experimental import ViewerClient

        environment = os.environ | {"WGPU_BACKEND": "vulkan", "XDG_RUNTIME_DIR": os.environ.get("XDG_RUNTIME_DIR",
                                                                                                   "/tmp")}
        port = _free_port()
        self.process = _start(["--headless", "--hide-welcome-screen", "--window-size", window, "--port", str(port)],
                              env=environment)
        deadline = time.monotonic() + 60
        while not _accepts(port):
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise RuntimeError(f"rerun's headless viewer did not start (status {self.process.returncode})")
            time.sleep(0.2)
        self.client = ViewerClient(f"rerun+http://127.0.0.1:{port}/proxy")

    def open(self, path, timeout: float = 120.0):
        """Open a recording and wait until it is loaded; the viewer's state (:meth:`ViewerClient.get_state`)."""
        self.client.open(str(path))
        deadline = time.monotonic() + timeout
        while True:
            state = self.client.get_state()
            if state.recordings and not state.loading and state.views:
                return state
            if time.monotonic() > deadline:
                raise RuntimeError(f"the viewer did not load {path} within {timeout} s (loading: {state.loading})")
            time.sleep(0.5)

    def show_tab(self, name: str) -> None:
        """Bring the tab (a view or a container) named ``name`` to the front of the tab container holding it: a view
        behind another tab is not drawn, so it has no screenshot."""
        blueprint = self.client.get_blueprint().blueprint
        named = [path for path, parts in blueprint.items() for part in parts.values()
                 if isinstance(part, dict) and part.get("display_name") == name]
        if not named:
            raise KeyError(f"no view or container named {name!r} in the viewer's blueprint")
        for parts in blueprint.values():
            tabs = parts.get("ContainerBlueprint")
            if tabs and tabs.get("container_kind") == "Tabs" and named[0] in tabs.get("contents", []):
                tabs["active_tab"] = named[0]
                self.client.set_blueprint(blueprint, of="recording")
                return
        raise KeyError(f"{name!r} is not in a tab container")

    def only(self, container: str) -> None:
        """Show the container named ``container`` alone in the viewport (a tab's views over the whole window)."""
        blueprint = self.client.get_blueprint().blueprint
        named = [path for path, parts in blueprint.items() if path.startswith("/container/")
                 and parts.get("ContainerBlueprint", {}).get("display_name") == container]
        if not named:
            raise KeyError(f"no container named {container!r} in the viewer's blueprint")
        blueprint["/viewport"]["ViewportBlueprint"]["root_container"] = named[0].rpartition("/")[2]
        shown, todo = set(), [named[0]]
        while todo:  # what the new root reaches; the viewer refuses a blueprint with parts nothing shows
            path = todo.pop()
            shown.add(path)
            todo += blueprint.get(path, {}).get("ContainerBlueprint", {}).get("contents", [])
        kept = {path.split("/")[2] for path in shown}
        for path in list(blueprint):
            if path.startswith(("/container/", "/view/")) and path.split("/")[2] not in kept:
                blueprint[path] = {"Clear": {"is_recursive": True}}
        self.client.set_blueprint(blueprint, of="recording")

    def screenshot(self, view_id=None, settle_s: float = 2.0) -> bytes:
        """A PNG of the whole viewer or of one view, after ``settle_s`` s for the viewer to draw."""
        time.sleep(settle_s)
        return self.client.take_screenshot(view_id)

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.client.quit()
        _stop(self.process)
