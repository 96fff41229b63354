"""Ray for every job: start an embedded local Ray, or join a cluster, failing fast and on loopback.

The embedded Ray, and a driver joining a head on 127.0.0.1, run in Ray's single-machine mode,
in which every Ray server listens on 127.0.0.1 only. SIGTERM (``kill``, ``ray job stop``) stops a
driver the way Ctrl-C does, so the CLIs say how to resume and shut their Ray down.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import socket
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from unittest import mock

import ray

from rlcore.config import ConfigError

log = logging.getLogger("rlcore")


def connect(address: str | None, num_workers: int) -> str:
    """Starts an embedded local Ray (address None) or joins a cluster; returns a description.

    Inside a submitted job ``RAY_ADDRESS`` is set and is honoured as if passed. Before joining,
    the cluster's GCS (or Ray Client server) must accept a TCP connection within 5 s: for an
    unreachable address ``ray.init`` would retry for about a quarter of an hour. The embedded
    Ray, and a driver joining a head on 127.0.0.1, run in Ray's single-machine mode, in which
    Ray keeps 127.0.0.1 as written and every Ray server it starts listens on 127.0.0.1 only.

    Raises:
        ConfigError: the address is a dashboard URL, malformed, unreachable, or Ray refused it.
    """
    source = "--address" if address else "RAY_ADDRESS"
    address = address or os.environ.get("RAY_ADDRESS")
    if not address or address == "local":  # "local" is Ray's name for a new local instance
        with _loopback_only():
            _start_embedded(num_workers)
        where = "embedded local Ray"
    elif address.startswith(("http://", "https://")):
        raise ConfigError(
            f"{source}: {address} is a dashboard address, for `ray job submit --address {address} "
            "-- python -m ars_dist.run ...`; to join a cluster give auto, host:port or ray://host:10001"
        )
    else:
        where = _join(address, source)
    _interrupt_on_sigterm()
    return where


def _interrupt_on_sigterm() -> None:
    """Makes SIGTERM (``kill``, ``ray job stop``) stop the driver the way Ctrl-C does.

    The CLIs then say how to resume and shut Ray down; the handler ray.init installs exits
    without either. Signal handlers can only be set from the main thread.
    """

    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, interrupt)


@contextlib.contextmanager
def _loopback_only() -> Iterator[None]:
    """Ray's single-machine mode for the ray.init inside: it keeps 127.0.0.1 and binds to it.

    On Linux Ray replaces 127.0.0.1 by the machine's address and binds to every interface; its
    single-machine mode (the default on macOS and Windows) does not. Ray reads the flag at
    import (private, pinned to the Ray version in pyproject): patch it for this driver, and
    set its variable for the Ray processes ray.init spawns.
    """
    from ray._private import ray_constants

    with (
        mock.patch.object(ray_constants, "ENABLE_RAY_CLUSTER", False),
        mock.patch.dict(os.environ, {ray_constants.ENABLE_RAY_CLUSTERS_ENV_VAR: "0"}),
    ):
        yield


def _start_embedded(num_workers: int) -> None:
    cores = os.cpu_count() or 1
    if num_workers > cores:
        log.warning(
            "--workers %d is more than the %d cores here: workers will share cores", num_workers, cores
        )
    ray.init(
        address="local",
        num_cpus=max(num_workers, cores),
        include_dashboard=False,
        _node_ip_address="127.0.0.1",
        logging_level=logging.WARNING,
    )


def _join(address: str, source: str) -> str:
    """Joins the cluster at address after checking that it accepts a TCP connection."""
    from ray._common.network_utils import is_localhost, parse_address
    from ray._private import services

    client = address.startswith("ray://")
    with contextlib.ExitStack() as stack:
        stack.enter_context(_loopback_only())  # so that "127.0.0.1" and "auto" stay on loopback
        try:
            target = (
                address.removeprefix("ray://") if client else services.canonicalize_bootstrap_address(address)
            )
            host, port = parse_address(target) or ("", "")
            socket.create_connection((host, int(port)), timeout=5).close()
        except (OSError, ValueError) as exc:  # nothing running, refused, timed out, bad host or port
            reason = str(exc) or type(exc).__name__
            raise ConfigError(f"{source}: cannot reach Ray at {address!r}: {reason}") from None
        if not is_localhost(host):
            stack.close()  # a remote cluster: Ray's own address handling
        try:
            ray.init(address=address if client else target, logging_level=logging.WARNING)
        except (ConnectionError, RuntimeError, ValueError) as exc:  # AuthenticationError is a ConnectionError
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise ConfigError(f"{source}: cannot connect to Ray at {address!r}: {first}") from None
    return f"Ray cluster at {address if client else target}"


def descendants(pid: int) -> set[int]:
    """PIDs of every process below pid (on Linux: Ray's GCS, raylet and workers under a driver)."""
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry.name))
    found, todo = set(), [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.add(child)
            todo.append(child)
    return found
