"""The README's snippets are the example files, verbatim.

    python3 TestReadmeSnippets.py README.md FILE...

Each FILE (relative to the README's folder) must be quoted in the README as
the fenced code block right after a line `<!-- snippet: FILE -->`, and the
block must equal the file. The files are the ones the tests and
scripts/test-install.sh build and run, so the README's copy-paste runs too.
Exit code 1 on a missing or differing snippet.
"""

import difflib
import os
import re
import sys


def snippets(readme):
    """{path: block text} for every `<!-- snippet: path -->` + fenced block."""
    found = {}
    pattern = re.compile(r"^<!-- snippet: (\S+) -->\n(`{3,})[^\n]*\n(.*?)^\2[ \t]*$",
                         re.M | re.S)
    for match in pattern.finditer(readme):
        found[match.group(1)] = match.group(3)
    return found


def main():
    readme_path, files = sys.argv[1], sys.argv[2:]
    root = os.path.dirname(os.path.abspath(readme_path))
    with open(readme_path) as f:
        quoted = snippets(f.read())
    failed = False
    for path in files:
        with open(os.path.join(root, path)) as f:
            text = f.read()
        if path not in quoted:
            print("FAILED: %s is not quoted in %s (a fenced block after "
                  "'<!-- snippet: %s -->')" % (path, readme_path, path))
            failed = True
        elif quoted[path] != text:
            print("FAILED: the README's %s differs from the file:" % path)
            sys.stdout.writelines(difflib.unified_diff(
                text.splitlines(True), quoted[path].splitlines(True), path, "README.md"))
            failed = True
        else:
            print("%s: the README quotes it verbatim (%d lines)" % (path, text.count("\n")))
    unknown = sorted(set(quoted) - set(files))
    if unknown:
        print("FAILED: snippets of files no test checks: %s" % unknown)
        failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
