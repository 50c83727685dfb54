"""Modules loaded on first use (start-up).

``scipy.sparse`` is slow to import (a sizeable part of the editor's start, mostly scipy's
array-API layer; benchmarks/README.md has the figure), and the editor's first frame needs none
of it: the samplers that draw a design combine the
local basis values themselves (:class:`core.geometry.cache.DirectionMatrix`). The core's
modules therefore name ``sparse`` from here: a module object that runs ``scipy.sparse`` the first
time one of its attributes is read, by the standard library's ``importlib.util.LazyLoader``
(the mechanism of the Scientific Python SPEC 1). Anything that uses it sees the real module.

A lazy module must be handed out by :func:`lazy_import` and not by an ``import`` statement:
the import system reads ``__spec__`` of a module it finds in ``sys.modules``, which would load it.
"""
from __future__ import annotations

import importlib.util
import sys
from types import ModuleType


def lazy_import(name: str) -> ModuleType:
    """``name`` as a module that loads on first attribute access (the loaded one if it is)."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    if spec is None or spec.loader is None:
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    loader.exec_module(module)
    return module


def is_loaded(name: str) -> bool:
    """Whether ``name`` has really run (a lazy module not yet touched has not)."""
    module = sys.modules.get(name)
    if module is None:
        return False
    return type(module).__name__ != "_LazyModule"


#: ``scipy.sparse``, loaded when first used
sparse = lazy_import("scipy.sparse")
