"""Every test runs the interpreted model unless it asks for the compiled one
(tests/model/test_compiled.py): a compile per structure would cost CI minutes."""

from __future__ import annotations

import os
import tempfile

os.environ["BHA_COMPILE"] = "off"
os.environ["BHA_CACHE_DIR"] = tempfile.mkdtemp(prefix="bha-test-cache-")
