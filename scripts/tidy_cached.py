#!/usr/bin/python3
"""clang-tidy over the sources of a build, skipping the files whose verdict is known.

Usage: tidy_cached.py BUILD_DIR ROOT CACHE_DIR JOBS REGEX

A file passed before with the same clang-tidy, the same .clang-tidy, the same compile command
and the same contents of itself and of every header it includes (the build's own dependency
list, from `ninja -t deps`) passes again, so it is not run. A file without a dependency list
is always run. Findings go to stdout; the exit code is 1 when there are any.
"""

import concurrent.futures
import hashlib
import json
import os
import re
import subprocess
import sys


def ninja_deps(build):
    """object path (relative to the build) -> the files it was compiled from."""
    out = subprocess.run(["ninja", "-C", build, "-t", "deps"], capture_output=True, text=True,
                         check=False).stdout
    deps, current = {}, None
    for line in out.splitlines():
        if not line.startswith(" ") and ": #deps" in line:
            name, _, status = line.partition(": #deps")
            current = name if "(VALID)" in status else None
            if current:
                deps[current] = []
        elif current and line.strip():
            deps[current].append(line.strip())
    return deps


def main():
    build, root, cache, jobs, pattern = sys.argv[1:6]
    build, root = os.path.abspath(build), os.path.abspath(root)
    os.makedirs(cache, exist_ok=True)
    with open(os.path.join(build, "compile_commands.json"), encoding="utf-8") as f:
        entries = [e for e in json.load(f) if re.search(pattern, e["file"])]
    entries = [e for e in entries if not e["file"].startswith(build)]  # generated sources
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True, text=True,
                             check=True).stdout
    with open(os.path.join(root, ".clang-tidy"), "rb") as f:
        profile = f.read()
    deps = ninja_deps(build)
    contents = {}

    def digest_of(path):
        if path not in contents:
            try:
                with open(path, "rb") as f:
                    contents[path] = hashlib.sha256(f.read()).hexdigest()
            except OSError:
                contents[path] = "missing"
        return contents[path]

    def object_of(entry):
        if "output" in entry:
            return entry["output"]
        words = (entry.get("command") or "").split() or entry.get("arguments", [])
        return words[words.index("-o") + 1] if "-o" in words[:-1] else ""

    def key_of(entry):
        files = deps.get(object_of(entry))
        if files is None:
            return None
        h = hashlib.sha256()
        h.update(version.encode())
        h.update(profile)
        # Paths inside the clone and the build folder are hashed relative to them, so another
        # clone of the same sources finds the same keys.
        command = entry.get("command") or " ".join(entry.get("arguments", []))
        h.update(command.replace(build, "<build>").replace(root, "<root>").encode())
        for name in [entry["file"]] + files:
            path = os.path.normpath(os.path.join(build, name))
            h.update(path.replace(build, "<build>").replace(root, "<root>").encode())
            h.update(digest_of(path).encode())
        return h.hexdigest()

    todo = []
    for entry in entries:
        key = key_of(entry)
        if key is None or not os.path.exists(os.path.join(cache, key)):
            todo.append((entry, key))
    print(f"check-tidy: {len(entries) - len(todo)} of {len(entries)} files unchanged since they "
          f"passed; running clang-tidy on {len(todo)}", file=sys.stderr)

    def run(item):
        entry, key = item
        p = subprocess.run(["clang-tidy", "-quiet", "-p", build, entry["file"]],
                           capture_output=True, text=True, check=False)
        findings = p.returncode != 0 or "warning:" in p.stdout or "error:" in p.stdout
        if not findings and key:
            open(os.path.join(cache, key), "w", encoding="utf-8").close()
        return findings, p.stdout + p.stderr

    failed = False
    with concurrent.futures.ThreadPoolExecutor(max_workers=int(jobs)) as pool:
        for findings, text in pool.map(run, todo):
            if findings:
                failed = True
                print(text, end="")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
