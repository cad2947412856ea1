"""Stage 5, emit: the only writer of files.

`write_files` writes a file only when its bytes change, so build systems do not rebuild needlessly, and
through a temporary file and a rename, so that no reader sees a torn file. A path that cannot be written
is an `OutputError` (the user's mistake), never a bare OSError.
"""

from __future__ import annotations

import errno
import os
import re
import stat
import tempfile
from pathlib import Path


class OutputError(Exception):
    """A path the user gave that cannot be written (or read): a user error, exit 1, not a bug of worldc."""

    def __init__(self, path: Path, reason: str, what: str = "the output", verb: str = "write") -> None:
        super().__init__(f"{path}: error: cannot {verb} {what}: {reason}")


_REASONS = {
    errno.EISDIR: "it is a folder",
    errno.ENOTDIR: "a part of the path is not a folder",
    errno.ENOENT: "no such file or folder",
    errno.EACCES: "permission denied",
    errno.EPERM: "permission denied",
    errno.EROFS: "the file system is read-only",
    errno.ENOSPC: "no space left on the device",
    errno.ENAMETOOLONG: "the name is too long for the file system",
    errno.ELOOP: "too many symbolic links",
}


def reason(error: OSError) -> str:
    """Why a file operation failed, in words; the errno's text for the rare cases."""
    return _REASONS.get(error.errno, (error.strerror or str(error)).lower())


def check_folder(path: Path, what: str = "the output") -> None:
    """Raise OutputError unless `path` is a folder, or one write_files may create, that we may write into.

    Checked before any work, so that a bad path changes nothing; write_files still translates the
    OSError of a write that fails anyway (a race, or a file system that refuses what access() allowed).
    """
    try:
        if path.exists() and not path.is_dir():
            raise OutputError(path, "it is a file, not a folder", what)
        _check_creatable(path, path, what)
    except OSError as error:  # a name too long, a loop of links: the path cannot be used
        raise OutputError(path, reason(error), what) from None


def check_file(path: Path, what: str = "the output", make_folder: bool = True) -> None:
    """Raise OutputError unless `path` names a file we may write (its folder made if `make_folder`)."""
    try:
        _check_file(path, what, make_folder)
    except OSError as error:  # a name too long, a loop of links: the path cannot be used
        raise OutputError(path, reason(error), what) from None


def _check_file(path: Path, what: str, make_folder: bool) -> None:
    if path.is_dir():
        raise OutputError(path, "it is a folder", what)
    if is_special(path):
        return  # written into, not next to: its folder need not be writable (write_into says why it fails)
    if not make_folder and not path.parent.is_dir():
        raise OutputError(path, f"no such folder: {path.parent}" if not path.parent.exists()
                          else f"{path.parent} is not a folder", what)
    _check_creatable(path.parent, path, what)


def _check_creatable(folder: Path, path: Path, what: str) -> None:
    """The nearest existing ancestor of `folder` (itself included) is a folder we may write into."""
    existing = folder.absolute()
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise OutputError(path, f"{existing} is not a folder", what)
    if not os.access(existing, os.W_OK | os.X_OK):
        raise OutputError(path, f"permission denied in {existing}", what)


def check_readable(path: Path, what: str) -> None:
    """Raise OutputError (verb 'read') unless `path` is a file that can be opened for reading (opened
    without blocking, so that a named pipe without a writer does not hang worldc)."""
    if path.is_dir():
        raise OutputError(path, "it is a folder", what, "read")
    try:
        os.close(os.open(path, os.O_RDONLY | os.O_NONBLOCK))
    except OSError as error:
        raise OutputError(path, "no such file" if error.errno == errno.ENOENT else reason(error), what, "read") from None


def is_special(path: Path) -> bool:
    """An existing path (through symbolic links) that is neither a regular file nor a folder: a device
    (/dev/null, /dev/stdout's pipe) or a named pipe."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def write_into(path: Path, data: bytes) -> None:
    """`data` written into a device or a named pipe, as a shell's `> path` would: a rename would replace
    it by a regular file (as root, /dev/null itself). Opened without blocking, so that a named pipe
    without a reader is an error at once, not a wait."""
    try:
        handle = os.open(path, os.O_WRONLY | os.O_NONBLOCK)
    except OSError as error:
        raise OutputError(path, "it is a named pipe with no reader" if error.errno == errno.ENXIO else reason(error)) from None
    try:
        os.set_blocking(handle, True)
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
    except OSError as error:
        raise OutputError(path, reason(error)) from None


def write_files(directory: Path, files: dict[str, str]) -> list[Path]:
    """Write each file whose bytes differ from what is there; returns the paths written."""
    return _write(directory, {directory / name: files[name].encode("ascii") for name in sorted(files)})


def write_bytes(path: Path, data: bytes) -> bool:
    """Write `data` unless the file already holds exactly these bytes; True if it was written."""
    return bool(_write(path.parent, {path: data}, named=path))


def _write(directory: Path, files: dict[Path, bytes], named: Path | None = None) -> list[Path]:
    """Write the files of `directory` whose bytes changed: an unchanged file keeps its mtime (build
    systems rely on it). Each file goes to a temporary file next to it, renamed over the old one
    (os.replace is atomic), so that no reader and no interrupted build sees a torn file; every temporary
    file is written before the first rename, so that the likeliest failure (a full disk) changes nothing.
    An error names `named` (the path the user gave), else the folder or the file that failed.
    """
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise OutputError(named or directory, f"cannot make the folder {directory}: {reason(error)}") from None
    # A device or a named pipe is written into; a symbolic link is written through, as a plain write
    # would, not replaced by a file.
    special = [path for path in files if is_special(path)]
    for path in special:
        write_into(path, files[path])
    files = {Path(os.path.realpath(path)) if path.is_symlink() else path: data for path, data in files.items() if path not in special}
    changed = [path for path, data in files.items() if not _holds(path, data)]
    staged: dict[Path, str] = {}
    try:
        for path in changed:
            staged[path] = _stage(path, files[path])
        for path in changed:
            _replace(staged[path], path)
            del staged[path]
    finally:
        for temporary in staged.values():
            _unlink_quietly(temporary)
    return special + changed


def _holds(path: Path, data: bytes) -> bool:
    try:
        return path.is_file() and path.stat().st_size == len(data) and path.read_bytes() == data
    except OSError:
        return False  # unreadable: writing it will say why


def _stage(path: Path, data: bytes) -> str:
    """`data` in a new temporary file next to `path`, with the mode a plain write would have given."""
    try:
        # A short name of its own: the target's name may already be as long as the file system allows.
        handle, temporary = tempfile.mkstemp(prefix=".worldc-", suffix=".tmp", dir=path.parent)
    except OSError as error:
        raise OutputError(path, reason(error)) from None
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        os.chmod(temporary, _mode(path))
    except BaseException as error:
        _unlink_quietly(temporary)
        if isinstance(error, OSError):
            raise OutputError(path, reason(error)) from None
        raise
    return temporary


def _replace(temporary: str, path: Path) -> None:
    try:
        os.replace(temporary, path)
    except OSError as error:
        raise OutputError(path, reason(error)) from None


def _unlink_quietly(path: str) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def _mode(path: Path) -> int:
    """The mode of the file being replaced, else what a plain open() would create (0666 less the umask)."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def stale_sources(directory: Path, plan, files: dict[str, str]) -> tuple[list[Path], list[Path]]:
    """The source files of this world in `directory` that this build does not write (NAME_k.cpp of an
    earlier build with more --sources, which would define everything twice): (worldc's, the user's).

    A file is worldc's when its first line is the banner this build writes into the world's sources,
    which names the same .world file; a file of that name without it is the user's, and is kept.
    """
    banner = files[plan.source].split("\n", 1)[0].encode("ascii")
    pattern = re.compile(re.escape(plan.source[: -len(".cpp")]) + r"_([2-9]|[1-9][0-9]+)\.cpp")
    ours, theirs = [], []
    try:
        names = sorted(os.listdir(directory))
    except OSError:
        return ours, theirs
    for name in names:
        if name in files or not pattern.fullmatch(name) or not (directory / name).is_file():
            continue
        try:
            with open(directory / name, "rb") as stream:
                first = stream.readline(len(banner) + 2).rstrip(b"\r\n")
        except OSError:
            first = b""
        (ours if first == banner else theirs).append(directory / name)
    return ours, theirs


def remove_files(paths: list[Path]) -> None:
    for path in paths:
        try:
            path.unlink()
        except FileNotFoundError:
            pass
        except OSError as error:
            raise OutputError(path, reason(error), "the stale file", "remove") from None


def write_depfile(depfile: Path, outputs: list[Path], world: Path, dependencies: tuple[str, ...]) -> None:
    """For build systems (Make's syntax, which CMake and Ninja read): the outputs (the generated files, or
    the build's stamp) depend on the .world file and on the files it names (relative to its folder)."""
    folder = world.resolve().parent
    inputs = [world.resolve()] + [(folder / name).resolve() for name in dependencies]
    targets = " ".join(_make_escape(str(path.resolve())) for path in outputs)
    text = f"{targets}: " + " ".join(_make_escape(str(p)) for p in inputs) + "\n"
    write_bytes(depfile, text.encode("utf-8"))


def touch_stamp(stamp: Path) -> None:
    """The build system's record that a build ran: its time is now, its bytes empty. The generated files
    keep their times when their bytes did not change, so a build system that compares them with their
    inputs would run worldc again at every build; it compares the stamp instead."""
    try:
        stamp.touch()
    except OSError as error:
        raise OutputError(stamp, reason(error), "the stamp", "write") from None


def _make_escape(path: str) -> str:
    return path.replace("$", "$$").replace(" ", "\\ ").replace("#", "\\#")
