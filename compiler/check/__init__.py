"""Stage 3, check: the rules that need the whole model (cycles, where WGS-84 has a meaning, constant
ranges, what each query may ask). Diagnostics only; the plan runs on a model without errors.
"""

from .rules import check

__all__ = ["check"]
