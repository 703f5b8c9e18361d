"""The library's layers run one way: a file under include/rrl/ or src/ may include headers of its
own folder and of the layers below it, never one above. The order (README, "Layout"):

    plant, hinf, autodiff.h,  the plant concept and plants; the game Riccati solver; Jets;
    detect.h, random.h,       the concept checks' detection idiom; rrl's own random numbers;
    constants.h, parallel.h,  π; jobs over threads; the error of a diverged run (below both
    divergence.h, version.h   the learners and the work units); the version and the build
    approx                    function approximators (NGnet, quadratic form, linear map)
    reward                    costs and output functions
    problem                   plant + reward + trial protocol, knowing no learner
    learn                     critic, policies, model, trial runner, learners
    io                        files, JSON forms of settings, networks and controllers
    run                       work units over threads and MPI processes, their journal
    recipes                   the paper's sections: grids, printed settings, our defaults
    search                    robustness searches around the learners
    study                     the studies (a learning run, Table 1, the searches, the grid, the
                              map, evaluate, diagnose) as typed requests and their life cycle
    cli                       the programs' flags, mapped onto the studies' requests

Each folder is one namespace: a file under include/rrl/FOLDER/ or src/FOLDER/ opens only
namespace rrl::FOLDER and namespaces nested in it (details such as rrl::plant::internal), a .cc
file also anonymous ones; the files directly under include/rrl/ and src/ (autodiff.h,
detect.h, random.h, constants.h, parallel.h, divergence.h, version.h, version.cc) open only rrl.

The unit tests mirror the source: a folder of tests/ with *_test.cc files is a layer's (or
examples/). The Python bindings (python/src/) build the studies' typed requests themselves: they
include no header of cli/, the programs' flags.

Usage: layers_test.py ROOT         check the tree at ROOT (exit 1 listing every upward include
                                   and every namespace outside a file's folder)
       layers_test.py --self-test  check that an upward include and a header of plant/ opening
                                   namespace rrl, in a scratch tree, are caught
"""
import os
import re
import sys
import tempfile

LAYERS = [["plant", "hinf", "autodiff.h", "detect.h", "random.h", "constants.h", "parallel.h",
           "divergence.h", "version.h", "version.cc"],
          ["approx"],
          ["reward"], ["problem"], ["learn"], ["io"], ["run"],
          ["recipes"], ["search"], ["study"], ["cli"]]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}
INCLUDE = re.compile(r'^\s*#\s*include\s+"rrl/([^/"]+)')
# What hides a brace or a namespace from the scan: comments, string and character literals, and
# preprocessor lines (with their continuations).
NOISE = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|(?<!\w)\'(?:\\.|[^\'\\\n])+\'|'
                   r'^[ \t]*#(?:[^\n]*\\\n)*[^\n]*', re.S | re.M)
# `namespace a::b {`, `namespace {`, a brace; aliases (`namespace fs = ...;`) and using-directives
# open nothing.
NAMESPACE_OR_BRACE = re.compile(r'(?<![\w:])namespace\s*((?:\w+\s*::\s*)*\w+)?\s*\{|[{}]')


def folder_of(root, path):
    """The layer name of a file: its folder under include/rrl/ or src/ (or autodiff.h)."""
    rel = os.path.relpath(path, root).split(os.sep)
    parts = rel[2:] if rel[:2] == ["include", "rrl"] else rel[1:]
    return parts[0]


def namespaces(text):
    """(line, path) of every namespace a C++ text opens, path a tuple such as ("rrl", "plant")
    (an anonymous namespace adds "")."""
    text = NOISE.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    opened, stack = [], [()]
    for m in NAMESPACE_OR_BRACE.finditer(text):
        if m.group(0) == "}":
            if len(stack) > 1:
                stack.pop()
        elif m.group(0) == "{":
            stack.append(stack[-1])
        else:
            names = tuple(n.strip() for n in m.group(1).split("::")) if m.group(1) else ("",)
            stack.append(stack[-1] + names)
            opened.append((text.count("\n", 0, m.start()) + 1, stack[-1]))
    return opened


def namespace_violations(path, layer, text):
    """A namespace of the file at `path`, of folder `layer`, other than its folder's."""
    top_level = layer.endswith((".h", ".cc"))  # a file directly under include/rrl/ or src/
    own = ("rrl",) if top_level else ("rrl", layer)
    found = []
    for number, ns in namespaces(text):
        if path.endswith(".cc") and ns[-1] == "":
            continue  # a .cc file's anonymous namespace: the named ones around it are checked
        inside = ns == own or (not top_level and ns[:len(own)] == own and "" not in ns)
        if not inside:
            found.append(f"{path}:{number}: {layer} opens namespace "
                         f"{'::'.join(n or '(anonymous)' for n in ns)}, not {'::'.join(own)}")
    return found


def violations(root):
    found = []
    for top in (os.path.join(root, "include", "rrl"), os.path.join(root, "src")):
        for folder, _, files in os.walk(top):
            for name in files:
                if not name.endswith((".h", ".cc")):
                    continue
                path = os.path.join(folder, name)
                layer = folder_of(root, path)
                if layer not in RANK:
                    found.append(f"{path}: folder '{layer}' is in no layer (add it to LAYERS)")
                    continue
                with open(path, encoding="utf-8") as f:
                    text = f.read()
                found += namespace_violations(path, layer, text)
                for number, line in enumerate(text.splitlines(), 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    if target not in RANK:
                        found.append(f"{path}:{number}: includes rrl/{target}, in no layer")
                    elif RANK[target] > RANK[layer]:
                        found.append(f"{path}:{number}: {layer} includes rrl/{target}, "
                                     "a layer above it")
    return found


def test_folder_violations(root):
    """A folder of tests/ holding unit tests (*_test.cc) that is no layer of include/rrl/ (nor
    examples/, the example plants' tests): the unit tests mirror the source."""
    found = []
    tests = os.path.join(root, "tests")
    for folder, _, files in os.walk(tests):
        if folder == tests or not any(f.endswith("_test.cc") for f in files):
            continue
        name = os.path.relpath(folder, tests).split(os.sep)[0]
        if name not in RANK and name != "examples":
            found.append(f"{folder}: unit tests in a folder that mirrors no layer of include/rrl/")
    return found


def python_violations(root):
    """An include of rrl/cli/ in the Python bindings."""
    found = []
    src = os.path.join(root, "python", "src")
    for folder, _, files in os.walk(src):
        for name in sorted(files):
            if not name.endswith((".h", ".cc")):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if m and m.group(1) == "cli":
                        found.append(f"{path}:{number}: the Python bindings include rrl/cli "
                                     "(build the study's request instead)")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "include", "rrl", "plant"))
        with open(os.path.join(root, "include", "rrl", "plant", "bad.h"), "w") as f:
            f.write('#include "rrl/plant/plant.h"\n#include "rrl/learn/learner.h"\n')
        # Its own namespace and a detail nested in it are fine; plain rrl is not.
        with open(os.path.join(root, "include", "rrl", "plant", "bad_namespace.h"), "w") as f:
            f.write('namespace rrl::plant {\nnamespace internal {\n}  // "namespace rrl {"\n}\n'
                    'namespace rrl {\nstruct Pendulum {};\n}  // namespace rrl\n')
        os.makedirs(os.path.join(root, "include", "rrl", "study"))
        with open(os.path.join(root, "include", "rrl", "study", "bad_study.h"), "w") as f:
            f.write('#include "rrl/cli/program.h"\n')
        os.makedirs(os.path.join(root, "python", "src"))
        with open(os.path.join(root, "python", "src", "bad_binding.h"), "w") as f:
            f.write('#include "rrl/study/grid.h"\n#include "rrl/cli/grid_program.h"\n')
        found = sorted(violations(root)) + python_violations(root)
    expected = ["plant includes rrl/learn", "plant opens namespace rrl, not rrl::plant",
                "study includes rrl/cli", "the Python bindings include rrl/cli"]
    if len(found) != len(expected) or any(e not in v for e, v in zip(expected, found)):
        print("layers_test: the checker missed an upward include or a namespace:", found)
        return 1
    for v in found:
        print("layers_test: caught:", v.split(": ", 1)[1])
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    found = violations(argv[1]) + test_folder_violations(argv[1]) + python_violations(argv[1])
    for v in found:
        print(v)
    print(f"layers_test: {len(found)} upward includes or namespaces outside their folder" if found
          else "layers_test: every include runs down the layers, every folder is its namespace")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
