"""Stage 4, plan: every decision about the generated code, as typed data (`plan.ir`), from a checked model.

`planner` plans poses, twists, inputs and queries; `wind` and `aero` bind the wind fields and lifting
lines; `sources` spreads the definitions over source files.
"""

from .planner import Plan, plan

__all__ = ["Plan", "plan"]
