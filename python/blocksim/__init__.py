"""blocksim: systems diagrams in C++, composed and run from Python.

The names mirror the C++ API (DiagramBuilder, AddSystem, Connect, Build, Simulator, AdvanceTo,
...); every vector and matrix is a numpy array. Blocks written in Python subclass LeafSystem.
"""
try:
    from ._blocksim import *  # noqa: F401,F403
except ImportError as error:
    # The extension works only in the interpreter it was built for (its version, with numpy):
    # say which one that was, what this one lacks, and how to build it for this one.
    import sys

    from ._build_info import BUILT_FOR, BUILT_FOR_VERSION

    here = f"{sys.executable} (Python {sys.version.split()[0]})"
    try:
        import numpy  # noqa: F401

        lack = f"the extension does not load here: {error}"
    except ImportError:
        lack = "this interpreter cannot import numpy, which the extension needs"
    raise ImportError(
        f"blocksim was built for {BUILT_FOR} (Python {BUILT_FOR_VERSION}); this is {here}: {lack}. "
        f"Use {BUILT_FOR}, or build blocksim for this interpreter: "
        f"cmake -S . -B build -DBLOCKSIM_PYTHON={sys.executable} && cmake --build build --target _blocksim "
        f"(it needs numpy and this interpreter's headers)"
    ) from error
