"""Runs every Python recipe of a Markdown page, each on its own, in the current folder.

    python3 tests/apps/python_recipes.py docs/python.md

A recipe is a fenced block opened with ```python. Each runs in a fresh namespace, as a
reader who copies that one block would run it; the `assert` lines in the recipes are their
checks. Prints one line per recipe ("ok LINE: first line of the block") and the count;
exits 1 at the first recipe that fails, with its traceback.
"""
import sys
import traceback


def recipes(path):
    """(line number, code) of every ```python block."""
    out, code, start = [], None, 0
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            stripped = line.strip()
            if code is None and stripped == "```python":
                code, start = [], n + 1
            elif code is not None and stripped == "```":
                out.append((start, "".join(code)))
                code = None
            elif code is not None:
                code.append(line)
    if code is not None:
        sys.exit(f"{path}:{start}: a ```python block is not closed")
    return out


def main(path):
    blocks = recipes(path)
    if not blocks:
        sys.exit(f"{path}: no ```python block")
    for start, code in blocks:
        try:
            exec(compile(code, f"{path}:{start}", "exec"), {"__name__": "__recipe__"})
        except Exception:
            print(f"FAILED {path}:{start}")
            traceback.print_exc(limit=-3)
            sys.exit(1)
        first = code.strip().splitlines()[0]
        print(f"ok {start}: {first}")
    print(f"{len(blocks)} recipes ran")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python_recipes.py PAGE.md")
    main(sys.argv[1])
