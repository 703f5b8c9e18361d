"""The version is written once, in include/rrl/version.h, and everything that states it agrees:
every program's --version line (its name, the version, a commit, the compiler, the standard
library, the build type), CITATION.cff, and the package version CMake wrote.

Usage: version_test.py ROOT BIN_DIR BUILD_DIR
"""
import os
import re
import subprocess
import sys

PROGRAMS = ["linear_hinf", "pendulum_swingup", "cartpole_swingup", "evaluate", "robustness_search"]
LINE = re.compile(r"^(?P<name>\S+) rrl (?P<version>\d+\.\d+\.\d+) \(commit "
                  r"(?P<commit>[0-9a-f]{40}(-dirty)?|unknown), (?P<compiler>(GCC|Clang) [^,]+), "
                  r"(?P<library>(libstdc\+\+|libc\+\+) \d+), (?P<build_type>[^)]+)\)$")


def header_version(root):
    with open(os.path.join(root, "include", "rrl", "version.h"), encoding="utf-8") as f:
        text = f.read()
    parts = [re.search(rf"#define RRL_VERSION_{p} (\d+)", text).group(1)
             for p in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def problems(root, bin_dir, build_dir):
    version = header_version(root)
    found = []
    for program in PROGRAMS:
        run = subprocess.run([os.path.join(bin_dir, program), "--version"], capture_output=True,
                             text=True, timeout=60)
        m = LINE.match(run.stdout.strip())
        if run.returncode != 0 or not m:
            found.append(f"{program} --version: exit {run.returncode}, {run.stdout.strip()!r}")
        elif m["name"] != program or m["version"] != version:
            found.append(f"{program} --version names {m['name']} {m['version']}, "
                         f"not {program} {version}")
    with open(os.path.join(root, "CITATION.cff"), encoding="utf-8") as f:
        cited = re.search(r"^version: (\S+)$", f.read(), re.M)
    if not cited or cited.group(1) != version:
        found.append(f"CITATION.cff version {cited and cited.group(1)}, header {version}")
    with open(os.path.join(build_dir, "rrlConfigVersion.cmake"), encoding="utf-8") as f:
        package = re.search(r'set\(PACKAGE_VERSION "([^"]+)"\)', f.read())
    if not package or package.group(1) != version:
        found.append(f"rrlConfigVersion.cmake {package and package.group(1)}, header {version}")
    return found


def main(argv):
    if len(argv) != 4:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    found = problems(*argv[1:])
    for line in found:
        print("version_test:", line, file=sys.stderr)
    if not found:
        print(f"version_test: {len(PROGRAMS)} programs, CITATION.cff and the package agree on "
              f"{header_version(argv[1])}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
