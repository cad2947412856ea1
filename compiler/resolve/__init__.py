"""Stage 2, resolve: the syntax tree to the model (`resolve.model`), in SI units, every name checked to
exist (E2xx, E3xx, E4xx). Each declaration kind's resolver is its entry in compiler/kinds/declarations.py.
"""

from .resolver import resolve

__all__ = ["resolve"]
