"""Stage 1, read and parse: a .world file (and the files it names) to a syntax tree (`read.syntax`).

`read_source` reads the file safely (regular files only, bounded); `parse_source` parses it with the
grammar of dsl/world.lark and reads the grid and sections files it names (E1xx).
"""

from .parse import parse_source, read_file, read_source

__all__ = ["parse_source", "read_file", "read_source"]
