"""Stage 5, emit: the plan spelled in C++ (`spell`, `printed`), printed by the templates (`render`),
wrapped at 100 columns (`wrap`), and written (`files`, the only writer of files).
"""

from .files import (OutputError, check_file, check_folder, check_readable, is_special, reason, remove_files, stale_sources,
                    touch_stamp, write_bytes, write_depfile, write_files, write_into)
from .fmu import described_columns, fmu_files
from .render import emit_driver, emit_graph, emit_world, render

__all__ = ["OutputError", "described_columns", "fmu_files", "check_file", "check_folder", "check_readable", "emit_driver", "emit_graph", "emit_world", "is_special",
           "reason", "remove_files", "render", "stale_sources", "touch_stamp", "write_bytes", "write_depfile", "write_files", "write_into"]
