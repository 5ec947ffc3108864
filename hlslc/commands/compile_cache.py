"""The compile command's on-disk cache: a repeated `hlslc compile` of unchanged inputs reads
its output instead of parsing, lowering and writing it again.

Stage: commands (only `hlslc.commands.compile` uses it).  What a cold run pays -- importing the
front end, the IR, the passes and a writer, then running them -- is most of a command's time;
a hit pays the interpreter, the preprocessor and one file read.

Correctness (why a hit is exactly what a cold run would print and write):
- The preprocessor always runs, so include resolution, `#if` and macros are never guessed.
  Everything after it is a function of its result and the command line, so the key is a
  SHA-256 over: this format, hlslc's version and install folder, the Python version and
  executable, every option of the command line but `-o` (the file name included), the
  working directory, the `HLSLC_*` environment variables, the preprocessed text, its origin
  map (the file, offset and macro span of every segment) and the full text of every file the
  map names (diagnostics quote source lines).
- The code: an entry lists every hlslc module file the cold run had imported, with its size
  and modification time; a hit re-reads those and any difference is a miss (an upgrade, a
  reinstall, an edit in an editable install).
- Only successes are stored, with the exact warning text the cold run printed; errors always
  run the pipeline.  An entry holds its own key and is checked on load; a torn, foreign or
  unreadable entry is a miss.  Writes go to a temporary file then `os.replace` (atomic).
- Per user, never shared: $HLSLC_CACHE_DIR, else $XDG_CACHE_HOME/hlslc/compile, else
  ~/.cache/hlslc/compile, created 0700; the folder is used only when it is a real directory
  owned by this user and writable by no one else (so, where permission bits say nothing, as on
  Windows, it is never used).  Any OS error disables the cache for the run.
- `--no-cache` or HLSLC_CACHE=0 turn it off; it keeps at most MAX_ENTRIES files (the oldest
  go first).  Only the process's own command line uses it (`cli.main(None)`), never an
  in-process caller.
"""

from __future__ import annotations

import marshal
import os
import sys

from hlslc import __version__

FORMAT = 1
MAX_ENTRIES = 256
_SUFFIX = ".entry"


def _sha256():
    # CPython's own SHA-256 (hashlib would load OpenSSL: milliseconds of start-up).
    try:
        if sys.version_info >= (3, 12):
            from _sha2 import sha256
        else:
            from _sha256 import sha256
    except ImportError:
        from hashlib import sha256
    return sha256()


def cache_dir() -> str:
    env = os.environ.get("HLSLC_CACHE_DIR")
    if env:
        return os.path.join(env, "compile")
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "hlslc", "compile")


def enabled(args) -> bool:
    return not getattr(args, "no_cache", False) and os.environ.get("HLSLC_CACHE", "1") != "0"


_CHECKED: dict[str, str | None] = {}  # cache_dir() -> _private_dir()'s answer, per process


def _private_dir() -> str | None:
    """The cache folder, created if missing; None when it is not safe to use."""
    path = cache_dir()
    if path not in _CHECKED:
        _CHECKED[path] = _checked_dir(path)
    return _CHECKED[path]


def _checked_dir(path: str) -> str | None:
    try:
        os.makedirs(path, mode=0o700, exist_ok=True)
        st = os.lstat(path)
    except OSError:
        return None
    import stat

    if not stat.S_ISDIR(st.st_mode) or st.st_mode & 0o022:
        return None
    if hasattr(os, "getuid") and st.st_uid != os.getuid():
        return None
    return path


# Options that do not change what is printed or written: where the output goes, the cache.
_NOT_KEYED = ("output", "no_cache", "use_cache")


def key(args, pre) -> str | None:
    """The key of one compilation (see the module docstring), as hex; None when the origin
    map does not show its segments (then nothing is cached: a key must see all of them)."""
    segments = getattr(pre.origin, "_segments", None)
    if type(segments) is not list:
        return None
    h = _sha256()

    def put(*parts: object) -> None:
        for part in parts:
            data = part if isinstance(part, str) else repr(part)
            h.update(b"%d:" % len(data))
            h.update(data.encode("utf-8", "surrogatepass"))

    options = sorted((k, v) for k, v in vars(args).items() if k not in _NOT_KEYED)
    env = sorted((k, os.environ[k]) for k in os.environ if k.startswith("HLSLC_"))
    # Where this hlslc lives: two installs of one version may differ (an entry's code check
    # compares the files of the install that wrote it).
    here = os.path.dirname(os.path.abspath(__file__))
    put(f"hlslc compile cache {FORMAT}", __version__, sys.version, sys.executable, here,
        repr(options), os.getcwd(), repr(env), pre.text, repr(list(pre.includes)))
    files: dict[int, object] = {}
    for seg in segments:  # the map's own record: (out_start, file, src_start, span)
        span = seg.span
        where = None if span is None else _span_key(span)
        put(seg.out_start, seg.file.path, seg.src_start, where)
        files.setdefault(id(seg.file), seg.file)
    for f in files.values():
        put(f.path, f.text)
    return h.hexdigest()


def _span_key(span) -> tuple:
    out = []
    while span is not None:
        out.append((span.file.path, span.line, span.col, span.length))
        span = span.expanded_from
    return tuple(out)


def _stat(path: str):
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_size, st.st_mtime_ns


def load(digest: str):
    """(output text, warning text, sources) of a valid entry, else None."""
    folder = _private_dir()
    if folder is None:
        return None
    try:
        with open(os.path.join(folder, digest + _SUFFIX), "rb") as fh:
            entry = marshal.loads(fh.read())
    except (OSError, EOFError, ValueError, TypeError):
        return None
    if (type(entry) is not tuple or len(entry) != 6 or entry[0] != FORMAT
            or entry[1] != digest):
        return None
    _, _, code, text, warnings, sources = entry
    if type(code) is not tuple or type(text) is not str or type(warnings) is not str:
        return None
    for path, size_mtime in code:
        if _stat(path) != size_mtime:
            return None
    return text, warnings, tuple(sources)


def _code_files() -> tuple:
    """(file, (size, mtime)) of every hlslc module this process imported."""
    out = []
    for name, mod in list(sys.modules.items()):
        if name == "hlslc" or name.startswith("hlslc."):
            path = getattr(mod, "__file__", None)
            if path:
                out.append((path, _stat(path)))
    return tuple(sorted(out))


def store(digest: str, text: str, warnings: str, sources: tuple[str, ...]) -> None:
    """Keep a cold run's result (best effort: any OS error leaves the cache as it was)."""
    folder = _private_dir()
    if folder is None:
        return
    data = marshal.dumps((FORMAT, digest, _code_files(), text, warnings, tuple(sources)))
    final = os.path.join(folder, digest + _SUFFIX)
    tmp = f"{final}.{os.getpid()}.tmp"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
            os.replace(tmp, final)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
        _prune(folder)
    except OSError:
        pass


def _prune(folder: str) -> None:
    names = [n for n in os.listdir(folder) if n.endswith(_SUFFIX)]
    if len(names) <= MAX_ENTRIES:
        return
    aged = []
    for n in names:
        st = _stat(os.path.join(folder, n))
        if st is not None:
            aged.append((st[1], n))
    aged.sort()
    for _, n in aged[: len(aged) - MAX_ENTRIES * 3 // 4]:
        try:
            os.unlink(os.path.join(folder, n))
        except OSError:
            pass


def clear() -> int:
    """Remove every entry; returns how many were removed."""
    folder = _private_dir()
    removed = 0
    if folder is None:
        return 0
    for n in os.listdir(folder):
        if n.endswith(_SUFFIX):
            try:
                os.unlink(os.path.join(folder, n))
                removed += 1
            except OSError:
                pass
    return removed
