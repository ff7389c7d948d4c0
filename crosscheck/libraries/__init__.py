"""The established libraries ref_impl is checked against: one adapter module each, behind one
protocol, in one registry.

Each adapter module converts its library's conventions once (metres → mm, its Jacobian's frame
and row order → ⁶J₆'s [dx, dy, dz, dφx, dφy, dφz] of frame 6, its joint map → θ') and exposes
``LIBRARY``, an object satisfying `Library`.  Importing this package imports no external library;
`get(name)` imports the adapter (and so the library) on first use.

    >>> from crosscheck import libraries
    >>> libraries.available()                 # the registered libraries that are installed
    ('pinocchio', 'pytorch_kinematics', ...)
    >>> libraries.get("pinocchio").providers(robot)

Adding a library = one module here, one line in `REGISTRY`, one test file.
"""
from __future__ import annotations

import enum
import importlib
import importlib.util
from dataclasses import dataclass
from typing import Callable, Protocol, runtime_checkable

import numpy as np

import ref_impl as ri

from ..tolerances import Bounds
from ..urdf import SerialChain


class Capability(enum.Enum):
    """What a library can compute for the cross-check."""

    FK = "forward kinematics"
    JACOBIAN = "⁶J₆ from the library's own Jacobian"
    AUTODIFF = "⁶J₆ by automatic differentiation of its FK"
    IK = "analytic inverse kinematics (every branch)"
    URDF = "models read from a URDF"


@dataclass(frozen=True)
class Provider:
    """One library and model path: its FK and ⁶J₆ in ref_impl's units and rows, and its bounds.

    fk : q (N, n) [rad] → (N, 4, 4) [mm];  jacobian : q (N, n) → (N, 6, n), rows [v (mm); ω].
    q are θ' for a `Robot`, the URDF's joint values for a chain.
    """

    library: str
    path: str
    fk: Callable[[np.ndarray], np.ndarray]
    jacobian: Callable[[np.ndarray], np.ndarray]
    bounds: Bounds

    @property
    def fk_atol_mm(self) -> float:
        return self.bounds.fk_atol_mm

    @property
    def fk_rot_atol(self) -> float:
        return self.bounds.fk_rot_atol

    @property
    def jac_atol(self) -> np.ndarray:
        return self.bounds.jac_atol

    @property
    def tolerance_note(self) -> str:
        return self.bounds.note


@runtime_checkable
class Library(Protocol):
    """An external library behind its adapter."""

    name: str                                   # registry name, e.g. "pinocchio"
    title: str                                  # as the reports name it, e.g. "Pinocchio"
    package: str                                # the PyPI distribution, e.g. "pin"
    capabilities: frozenset[Capability]

    def version(self) -> str:
        """The installed version of the library."""

    def versions(self) -> dict[str, str]:
        """Package → version of everything the adapter runs on (the reports' environment block)."""

    def reference_provider(self, robot: ri.Robot) -> Provider:
        """The library's most direct float64 path, where one Jacobian per library is wanted."""

    def providers(self, robot: ri.Robot) -> list[Provider]:
        """Every model path × Jacobian kind of the library for a robot of the paper's family."""

    def chain_providers(self, urdf_text: str, tip: str, chain: SerialChain) -> list[Provider]:
        """Every model path for any serial URDF chain (root to `tip`); [] if the library has none."""


#: Registry name → adapter module.  Order is the order of the reports' rows.
REGISTRY = {
    "pinocchio": "crosscheck.libraries.pinocchio",
    "pytorch_kinematics": "crosscheck.libraries.pytorch_kinematics",
    "opw": "crosscheck.libraries.opw",
    "rtb": "crosscheck.libraries.rtb",
}
#: Registry name → the top-level module of the library itself (what must be importable).
REQUIRES = {
    "pinocchio": "pinocchio",
    "pytorch_kinematics": "pytorch_kinematics",
    "opw": "py_opw_kinematics",
    "rtb": "roboticstoolbox",
}


def names() -> tuple[str, ...]:
    """Every registered library, installed or not."""
    return tuple(REGISTRY)


def available() -> tuple[str, ...]:
    """The registered libraries whose package is installed (found without importing it)."""
    return tuple(n for n in REGISTRY if importlib.util.find_spec(REQUIRES[n]) is not None)


_loaded: dict[str, Library] = {}


def get(name: str) -> Library:
    """The adapter of a registered library.  ValueError for an unknown name, ModuleNotFoundError
    naming the package for one that is not installed."""
    if not isinstance(name, str):
        raise TypeError(f"name must be a library name (str), got {type(name).__name__} {name!r}")
    if name not in REGISTRY:
        raise ValueError(f"unknown library {name!r}; registered: {', '.join(REGISTRY)}")
    if name not in _loaded:
        if importlib.util.find_spec(REQUIRES[name]) is None:
            raise ModuleNotFoundError(f"library {name!r} needs the package {REQUIRES[name]!r}: "
                                      "pip install 'szkodny-dk-verify[crosscheck]'")
        _loaded[name] = importlib.import_module(REGISTRY[name]).LIBRARY
    return _loaded[name]


def check_names(libraries) -> tuple[str, ...]:
    """Validate a selection of library names: a non-empty sequence of registered names, no repeats."""
    if isinstance(libraries, str) or not hasattr(libraries, "__iter__"):
        raise TypeError(f"libraries must be a sequence of library names, got {libraries!r}")
    libraries = tuple(libraries)
    bad = [x for x in libraries if not isinstance(x, str) or x not in REGISTRY]
    if bad:
        raise ValueError(f"libraries must be among {', '.join(REGISTRY)}; got {bad}")
    if not libraries:
        raise ValueError("libraries must name at least one library: a cross-check against nothing is no check")
    if len(set(libraries)) != len(libraries):
        raise ValueError(f"libraries must not repeat a name, got {list(libraries)}")
    return libraries
