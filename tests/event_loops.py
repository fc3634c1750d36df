"""Running a coroutine from a synchronous test, whatever else runs in the test process.

``asyncio.run`` refuses to start while an event loop runs in the calling thread, and
Playwright's sync API keeps one running in the main thread once a browser test of the same
process has started. A coroutine is therefore run on its own loop in its own thread.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
from collections.abc import Coroutine
from typing import Any, TypeVar

T = TypeVar("T")


def run_in_own_loop(main: Coroutine[Any, Any, T]) -> T:
    """``asyncio.run(main)`` on a new thread; its result, or its exception."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(asyncio.run, main).result()
