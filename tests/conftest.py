"""Every test runs the interpreted model unless it asks for the compiled one
(tests/model/test_compiled.py): a compile per structure would cost CI minutes. The cache
directory is a temporary one, removed when the test session ends."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile

os.environ["BHA_COMPILE"] = "off"
os.environ["BHA_CACHE_DIR"] = tempfile.mkdtemp(prefix="bha-test-cache-")
atexit.register(shutil.rmtree, os.environ["BHA_CACHE_DIR"], ignore_errors=True)
