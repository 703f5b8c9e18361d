"""The largest files and functions of the C++ and Python sources under the given folders, to
check the rule of thumb "a function fits on a screen (about 60 lines), a file holds one idea
(about 500 lines)".

Usage: code_size.py [--top N] [--max-function L] [--max-file L] FOLDER...
Prints the N largest files and functions; exits 1 if any is over the given limits.

Functions: Python by its syntax tree (def to last line); C++ by a brace count from a line
ending in `{` whose statement holds a parameter list and is not a control statement, a class or
a namespace (a heuristic: lambdas count towards the function that holds them).
"""
import argparse
import ast
import os
import re
import sys

NOT_FUNCTION = re.compile(r"^\s*(\}\s*)?(if|for|while|switch|else|do|try|catch|namespace|class|"
                          r"struct|union|enum|return|case|default)\b|=\s*\[|\)\s*->.*\]|^\s*\[")


def cpp_functions(path, lines):
    found, depth, start, start_depth, statement = [], 0, None, 0, ""
    for number, line in enumerate(lines, 1):
        code = re.sub(r"//.*", "", line)
        code = re.sub(r'"(\\.|[^"\\])*"', '""', code)
        if start is None:
            statement = (statement + " " + code.strip().replace("{}", ""))[-400:]
            if code.rstrip().endswith("{") and ")" in statement and not NOT_FUNCTION.search(
                    code) and not NOT_FUNCTION.search(statement.split(";")[-1].split("}")[-1]):
                head = statement.split(";")[-1].split("}")[-1].split("{")[0].strip()
                name = re.findall(r"([~\w:]+)\s*$", head.split("(")[0])
                start, start_depth, label = number, depth, name[0] if name else "?"
        depth += code.count("{") - code.count("}")
        if start is not None and depth <= start_depth:
            found.append((number - start + 1, f"{path}:{start} {label}"))
            start = None
        if code.strip().endswith((";", "}", "{")) or not code.strip():
            statement = "" if start is None else statement
    return found


def py_functions(path, text):
    found = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            found.append((node.end_lineno - node.lineno + 1, f"{path}:{node.lineno} {node.name}"))
    return found


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--top", type=int, default=10)
    p.add_argument("--max-function", type=int, default=0)
    p.add_argument("--max-file", type=int, default=0)
    p.add_argument("folders", nargs="+")
    a = p.parse_args(argv[1:])
    files, functions = [], []
    for top in a.folders:
        for folder, _, names in os.walk(top):
            for name in sorted(names):
                path = os.path.join(folder, name)
                if not name.endswith((".h", ".cc", ".py")):
                    continue
                text = open(path, encoding="utf-8").read()
                lines = text.split("\n")
                files.append((len(lines) - (text.endswith("\n")), path))
                functions += py_functions(path, text) if name.endswith(".py") else \
                    cpp_functions(path, lines)
    print("largest files (lines):")
    for n, where in sorted(files, reverse=True)[:a.top]:
        print(f"  {n:5d}  {where}")
    print("largest functions (lines):")
    for n, where in sorted(functions, reverse=True)[:a.top]:
        print(f"  {n:5d}  {where}")
    over = [f for f in functions if a.max_function and f[0] > a.max_function] + \
           [f for f in files if a.max_file and f[0] > a.max_file]
    for n, where in over:
        print(f"over the limit: {n} lines, {where}")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
