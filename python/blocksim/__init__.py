"""blocksim: systems diagrams in C++, composed and run from Python.

The names mirror the C++ API (DiagramBuilder, AddSystem, Connect, Build, Simulator, AdvanceTo,
...); every vector and matrix is a numpy array. Blocks written in Python subclass LeafSystem.
"""
from ._blocksim import *  # noqa: F401,F403
