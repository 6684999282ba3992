"""Build tagged BehaviorTree.CPP releases with the lockstep driver, once per machine.

What it is for: the lockstep tests run trees in BT.CPP releases other than the 4.8.2 that
PyPI's ``behaviortreepy`` bundles (ROS 2 Humble's 3.8, the 4.3.x before ReactiveFallback's
reset change, the newest 4.x). For each tag this exports BT.CPP's source from a git
repository (``git archive``), configures it with CMake with everything optional off (ZMQ /
Groot, SQLite, coroutines, ncurses, tools, examples, unit tests, ament and catkin), and builds
only the static library and ``btcpp_driver/driver.cpp`` linked to it: a BT.CPP executor whose
leaves answer over a pipe (:mod:`btcpp_versions`). The result is cached in
``$XDG_CACHE_HOME/smtbt/btcpp/<tag>/`` (default ``~/.cache``), so a machine builds a tag once;
a changed driver source rebuilds only the driver. Concurrent builders (pytest-xdist workers)
wait on a lock file, so a tag is never built twice at the same time.

The source is ``$SMTBT_BTCPP_REPO`` (a BT.CPP git repository) if set, else the tag's files kept
in ``tests/btcpp_sources/`` (CI cannot reach GitHub), else the stored mirror, else a shallow
clone of the tag from GitHub.

Run ``python tests/btcpp_builds.py [TAG ...]`` to build (default: :data:`TAGS`) and print each
build's time and size; ``.ci/run`` does that before the tests.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

# the tags the version tests use: ROS 2 Humble's series, the releases on both sides of the
# reactive-node changes issue 19 names (3.8.5/3.8.6, 4.3.5/4.3.6), 4.8.2 (to check the driver
# against behaviortreepy) and the newest
TAGS = ("3.8.5", "3.8.6", "3.8.7", "4.3.5", "4.3.6", "4.8.2", "4.10.0")
MIRROR = Path("/work/.mirror/BehaviorTree+BehaviorTree.CPP/repo")
UPSTREAM = "https://github.com/BehaviorTree/BehaviorTree.CPP.git"
VENDORED = Path(__file__).resolve().parent / "btcpp_sources"   # see its README.md
DRIVER_SRC = Path(__file__).resolve().parent / "btcpp_driver" / "driver.cpp"

# No build type (no optimisation): the build is the CI cost, the pipe dominates a run.
# CMake options that turn off every optional part, for both the 3.x and the 4.x CMakeLists
# (an option a version does not declare is merely unused).
_OPTIONS = {
    "3": {"BUILD_SHARED_LIBS": "OFF", "BUILD_EXAMPLES": "OFF", "BUILD_UNIT_TESTS": "OFF",
          "BUILD_TOOLS": "OFF", "BUILD_MANUAL_SELECTOR": "OFF", "ENABLE_COROUTINES": "OFF",
          "CMAKE_DISABLE_FIND_PACKAGE_ZMQ": "ON"},
    "4": {"BTCPP_SHARED_LIBS": "OFF", "BTCPP_BUILD_TOOLS": "OFF", "BTCPP_EXAMPLES": "OFF",
          "BTCPP_UNIT_TESTS": "OFF", "BUILD_TESTING": "OFF", "BTCPP_GROOT_INTERFACE": "OFF",
          "BTCPP_SQLITE_LOGGING": "OFF"},
}
_COMMON = {"CMAKE_BUILD_TYPE": "", "CMAKE_DISABLE_FIND_PACKAGE_ament_cmake": "ON"}

# The driver's CMake project: BT.CPP's as a subdirectory, only its library target built.
# 3.x is a C++14 project whose headers pick std or nonstd types by the language level, so
# the driver is compiled at the library's level.
_WRAPPER = """cmake_minimum_required(VERSION 3.16)
project(smtbt_btcpp_driver LANGUAGES CXX)
add_subdirectory(src EXCLUDE_FROM_ALL)
add_executable(driver driver.cpp)
target_link_libraries(driver PRIVATE {lib})
set_target_properties(driver PROPERTIES CXX_STANDARD {std} CXX_STANDARD_REQUIRED ON)
{extra}
"""


class BuildError(RuntimeError):
    """A tag could not be exported, configured or built (the message holds the log's tail)."""


@dataclass(frozen=True)
class Build:
    """One cached build: the driver executable for a tag, and what building it cost."""

    tag: str
    driver: Path
    seconds: float        # the library and driver build (0.0: found in the cache)
    cache_bytes: int      # the whole cache folder of the tag (sources, objects, driver)
    driver_bytes: int


def cache_root() -> Path:
    """``$XDG_CACHE_HOME/smtbt/btcpp`` (``~/.cache`` when XDG_CACHE_HOME is unset or empty)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "smtbt" / "btcpp"


def major(tag: str) -> str:
    """The major version of a tag such as ``4.3.5``."""
    return tag.split(".", 1)[0]


def driver_path(tag: str) -> Path:
    """Where the driver built from the current ``driver.cpp`` for ``tag`` lives."""
    digest = hashlib.sha256(DRIVER_SRC.read_bytes()).hexdigest()[:12]
    return cache_root() / tag / f"driver-{digest}"


def missing_tools() -> list[str]:
    """The build tools (CMake, make, a C++ compiler, git) not on PATH."""
    need = {"cmake": ["cmake"], "make": ["make"], "a C++ compiler": ["c++", "g++", "clang++"],
            "git": ["git"]}
    return [what for what, names in need.items() if not any(shutil.which(n) for n in names)]


def can_run(tags: tuple[str, ...] = TAGS) -> str | None:
    """None if every tag's driver is cached or can be built here, else why not."""
    if all(driver_path(t).exists() for t in tags):
        return None
    missing = missing_tools()
    return f"cannot build BT.CPP drivers: no {', '.join(missing)}" if missing else None


def driver_for(tag: str) -> Path:
    """The driver executable of ``tag``: the cached one (no other work), else built now."""
    target = driver_path(tag)
    return target if target.exists() else ensure_built(tag).driver


def ensure_built(tag: str, jobs: int = 1) -> Build:
    """The driver for ``tag``, built (library and driver) unless already cached."""
    target = driver_path(tag)
    if target.exists():
        return _describe(tag, target, 0.0)
    folder = cache_root() / tag
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)        # another process may be building it
        if target.exists():
            return _describe(tag, target, 0.0)
        start = time.monotonic()
        _build(tag, folder, target, jobs)
        return _describe(tag, target, time.monotonic() - start)


def _describe(tag: str, target: Path, seconds: float) -> Build:
    size = sum(p.stat().st_size for p in target.parent.rglob("*") if p.is_file())
    return Build(tag, target, seconds, size, target.stat().st_size)


def _build(tag: str, folder: Path, target: Path, jobs: int) -> None:
    src, build = folder / "src", folder / "build"
    if not (src / "CMakeLists.txt").exists():
        _export(tag, src)
    v3 = major(tag) == "3"
    lib = "behaviortree_cpp_v3" if v3 else "behaviortree_cpp"
    extra = "target_compile_definitions(driver PRIVATE BT_NO_COROUTINES)" if v3 else ""
    shutil.copyfile(DRIVER_SRC, folder / "driver.cpp")
    (folder / "CMakeLists.txt").write_text(
        _WRAPPER.format(lib=lib, std=14 if v3 else 17, extra=extra))
    options = {**_COMMON, **_OPTIONS["3" if v3 else "4"]}
    _run(["cmake", "-S", str(folder), "-B", str(build), "-Wno-dev",
          *[f"-D{k}={v}" for k, v in options.items()]], tag)
    _run(["nice", "-n", "10", "cmake", "--build", str(build), "--target", "driver",
          "-j", str(jobs)], tag)
    for old in folder.glob("driver-*"):
        old.unlink()
    shutil.copyfile(build / "driver", target)
    target.chmod(0o755)
    (folder / "build.json").write_text(json.dumps({"tag": tag, "driver": target.name}))


def _export(tag: str, dest: Path) -> None:
    """BT.CPP's tree at ``tag`` into ``dest``: from ``$SMTBT_BTCPP_REPO`` if set, else from
    the sources kept in ``tests/btcpp_sources/`` (what the build reads, for machines that
    cannot reach GitHub, as CI), else from the mirror or a shallow clone."""
    repo = os.environ.get("SMTBT_BTCPP_REPO")
    kept = VENDORED / f"{tag}.tar.xz"
    if repo is None and kept.exists():
        part = dest.with_name(dest.name + ".part")
        shutil.rmtree(part, ignore_errors=True)
        part.mkdir(parents=True)
        _run(["tar", "-xJf", str(kept), "-C", str(part)], tag)
        shutil.rmtree(dest, ignore_errors=True)
        part.rename(dest)
        return
    repo = repo or (str(MIRROR) if MIRROR.exists() else None)
    with tempfile.TemporaryDirectory() as tmp:
        if repo is None:
            repo = str(Path(tmp) / "clone")
            _run(["git", "clone", "-q", "--depth", "1", "--branch", tag, UPSTREAM, repo], tag)
        archive, part = Path(tmp) / "src.tar", dest.with_name(dest.name + ".part")
        _run(["git", "-C", repo, "archive", "--format=tar", "-o", str(archive), tag], tag)
        shutil.rmtree(part, ignore_errors=True)
        part.mkdir(parents=True)
        _run(["tar", "-xf", str(archive), "-C", str(part)], tag)
        shutil.rmtree(dest, ignore_errors=True)
        part.rename(dest)               # whole or not at all: an interrupted export is redone


def _run(cmd: list[str], tag: str) -> None:
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        tail = "\n".join((out.stdout + out.stderr).splitlines()[-30:])
        raise BuildError(f"BT.CPP {tag}: {' '.join(cmd[:3])} ... failed:\n{tail}")


def main(argv: list[str]) -> int:
    """Build the given tags (default :data:`TAGS`), printing one line per tag."""
    jobs = int(os.environ.get("SMTBT_BTCPP_JOBS", "1"))
    print(f"{'tag':<8} {'build s':>8} {'cache MB':>9} {'driver MB':>10}  driver")
    for tag in argv or TAGS:
        b = ensure_built(tag, jobs)
        print(f"{b.tag:<8} {b.seconds:>8.1f} {b.cache_bytes / 1e6:>9.1f} "
              f"{b.driver_bytes / 1e6:>10.1f}  {b.driver}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
