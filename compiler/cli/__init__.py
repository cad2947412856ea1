"""The command line: `worldc check|build|graph|describe|run` (`commands`), the run of a world over a
CSV (`runner`) and the drawing of its trees (`graph`)."""

from .commands import main

__all__ = ["main"]
