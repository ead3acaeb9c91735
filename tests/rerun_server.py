"""A rerun gRPC server on localhost for the tests, started by them: rerun's own command line
(``rerun --port P --save FILE``) receives what a run streams and writes it to a file, as a viewer would show it."""

from __future__ import annotations

import contextlib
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


class LocalServer:
    """``rerun --port P --save FILE`` in a process of its own; :attr:`url` is where a run streams to."""

    def __init__(self, saved: Path):
        self.saved = Path(saved)
        self.port = _free_port()
        self.url = f"rerun+http://127.0.0.1:{self.port}/proxy"
        self.process = subprocess.Popen([sys.executable, "-m", "rerun", "--port", str(self.port), "--save",
                                         str(self.saved)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", self.port), timeout=1):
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
        self.process.terminate()
        try:
            self.process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.process.kill()
