"""Where the tests find the tools, the build and the generated types (set by tests/tools/CMakeLists.txt)."""

import os
import sys

SOURCE_DIR = os.environ.get("CSB_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BUILD_DIR = os.environ.get("CSB_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))
TOOLS_DIR = os.path.join(SOURCE_DIR, "tools")
TYPES_DIR = os.path.join(BUILD_DIR, "lcmtypes", "python")
for path in (os.path.join(TOOLS_DIR, "python"), TYPES_DIR):
    if path not in sys.path:
        sys.path.insert(0, path)

from csb_tools.channels import DEFAULT_LCM_URL as LCM_URL  # noqa: E402  (the stack's URL: tests use it as is)


def tool(name):
    return os.path.join(TOOLS_DIR, name)
