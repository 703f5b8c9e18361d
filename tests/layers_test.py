"""The library's layers run one way: a file under include/rrl/ or src/ may include headers of its
own folder and of the layers below it, never one above. The order (README, "Layout"):

    plant, hinf, autodiff.h   the plant concept and plants; the game Riccati solver
    approx                    function approximators (NGnet, quadratic form, linear map)
    reward                    costs and output functions
    problem                   plant + reward + trial protocol, knowing no learner
    learn                     critic, policies, model, trial runner, learners
    io                        files, JSON forms of settings, networks and controllers
    recipes                   the paper's sections: grids, printed settings, our defaults
    search                    robustness searches around the learners
    cli                       the programs' command-line pieces

Usage: layers_test.py ROOT         check the tree at ROOT (exit 1 listing every upward include)
       layers_test.py --self-test  check that an upward include in a scratch tree is caught
"""
import os
import re
import sys
import tempfile

LAYERS = [["plant", "hinf", "autodiff.h"], ["approx"], ["reward"], ["problem"], ["learn"], ["io"],
          ["recipes"], ["search"], ["cli"]]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}
INCLUDE = re.compile(r'^\s*#\s*include\s+"rrl/([^/"]+)')


def folder_of(root, path):
    """The layer name of a file: its folder under include/rrl/ or src/ (or autodiff.h)."""
    rel = os.path.relpath(path, root).split(os.sep)
    parts = rel[2:] if rel[:2] == ["include", "rrl"] else rel[1:]
    return parts[0]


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
                    for number, line in enumerate(f, 1):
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


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "include", "rrl", "plant"))
        with open(os.path.join(root, "include", "rrl", "plant", "bad.h"), "w") as f:
            f.write('#include "rrl/plant/plant.h"\n#include "rrl/learn/learner.h"\n')
        found = violations(root)
    if len(found) != 1 or "plant includes rrl/learn" not in found[0]:
        print("layers_test: the checker missed an upward include:", found)
        return 1
    print("layers_test: an upward include is caught:", found[0].split(": ", 1)[1])
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    found = violations(argv[1])
    for v in found:
        print(v)
    print(f"layers_test: {len(found)} upward includes" if found else
          "layers_test: every include runs down the layers")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
