#!/usr/bin/env python3
"""The shape issue 26 asks of the command layer, measured on the sources.

    code_shape.py ROOT            print every function over 60 lines in app/ and experiments/,
                                  every app/*_command.cpp over 150 lines, and app/'s total
    code_shape.py ROOT --check    the same, exiting 1 when any limit is passed

A function is a brace-enclosed body whose opening brace follows a parameter list (comments,
strings and preprocessor lines are blanked first); its length runs from the first line of its
signature to its closing brace. Lambdas and local classes count towards the function they sit in.
"""

import pathlib
import re
import sys

FUNCTION_LINES = 60
COMMAND_LINES = 150
APP_LINES = 3000
FOLDERS = ("app", "experiments", "play")
NOT_FUNCTION = re.compile(r"\b(if|for|while|switch|catch|namespace|struct|class|enum|union)\b")


def blank(text):
    """Comments, string and character literals and preprocessor lines as spaces (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i) or (c == "#" and (i == 0 or text[i - 1] == "\n")):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            k = text.find("(", i)
            delim = ")" + text[i + 2 : k] + '"'
            j = text.find(delim, k)
            j = n if j < 0 else j + len(delim)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, length) of each outermost function body in the file."""
    text = blank(path.read_text())
    found, stack, start = [], [], 0  # stack: True where the brace opens a function body
    for i, c in enumerate(text):
        if c == "{":
            head = text[start:i]
            in_function = any(stack)
            is_function = (
                not in_function
                and re.search(r"\)\s*(const|noexcept|override|final|->\s*[\w:<>,\s*&]+|\s)*$", head)
                and not NOT_FUNCTION.search(head.split("(")[0])
                and "=" not in head.split("(")[0]
            )
            if is_function:
                first = text.count("\n", 0, start + len(head) - len(head.lstrip())) + 1
                name = re.search(r"([\w:~<>]+)\s*\(", head)
                stack.append((name.group(1) if name else "?", first))
            else:
                stack.append(False)
            start = i + 1
        elif c == "}":
            opened = stack.pop() if stack else False
            if opened:
                last = text.count("\n", 0, i) + 1
                found.append((opened[0], opened[1], last - opened[1] + 1))
            start = i + 1
        elif c == ";":
            start = i + 1
    return found


def main():
    root = pathlib.Path(sys.argv[1])
    check = "--check" in sys.argv[2:]
    problems = []
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*.[ch]pp")):
            for name, line, length in functions(path):
                if length > FUNCTION_LINES:
                    problems.append(f"{path.relative_to(root)}:{line}: {name} is {length} lines")
    app_lines = 0
    for path in sorted((root / "app").glob("*.[ch]pp")):
        lines = path.read_text().count("\n")
        app_lines += lines
        if path.name.endswith("_command.cpp") and lines > COMMAND_LINES:
            problems.append(f"{path.relative_to(root)}: {lines} lines (at most {COMMAND_LINES})")
    if app_lines > APP_LINES:
        problems.append(f"app/: {app_lines} lines (at most {APP_LINES})")
    for p in problems:
        print(p)
    print(f"app/: {app_lines} lines; {len(problems)} over the limits")
    return 1 if check and problems else 0


if __name__ == "__main__":
    sys.exit(main())
