#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The include rules of docs/architecture.md: which folders may include which third-party library.

  scripts/check_includes.py [--root DIR] [FILE...]     (default: every C/C++ file under DIR)
  scripts/check_includes.py --self-test

Prints FILE:LINE: ... for each include outside the folders its library is allowed in and exits 1
if there is any. Tests (tests/) may combine anything and are not checked.
"""
import contextlib
import io
import os
import re
import sys
import tempfile

# (library, header pattern, rule, folders). "only": the library may be included only below one of
# the folders; "not": anywhere except below them. Folder "*/cli/" means any executable's cli folder.
RULES = [
    ("hidapi", r"hidapi(/|\.h)", "only", ["controller/transport/", "sim/server/"]),
    ("libusb", r"libusb(-1\.0/|\.h)", "only", ["controller/transport/", "sim/server/"]),
    ("libmodbus", r"modbus(/|\.h)", "only", ["controller/transport/", "sim/server/"]),
    ("OSMesa/GL", r"(GL|EGL|GLES\d?)/", "only", ["pipeline/render/"]),
    ("OpenCV", r"opencv2?/", "not", ["firmware_iface/", "common/", "controller/", "sim/devices/"]),
    ("toml++", r"toml\+\+/", "only", ["common/config/"]),
    ("pugixml", r"pugixml\.hpp|pugiconfig\.hpp", "only",
     ["pipeline/mesh/", "pipeline/volume/", "pipeline/papercraft/read_net_obj.cpp"]),
    ("libplist", r"plist/", "only", ["pipeline/mesh/", "pipeline/volume/"]),
    ("libharu", r"hpdf(\.h|_)", "only", ["pipeline/print/", "pipeline/papercraft/net_pdf.cpp"]),
    ("CGAL", r"CGAL/", "only", ["pipeline/papercraft/closest_point.cpp"]),
    ("Clipper", r"polyclipping/", "only", ["pipeline/papercraft/net_check.cpp"]),
    ("libjpeg", r"j(peglib|config|morecfg|error)\.h", "only", ["pipeline/calibration/"]),
    ("CLI11", r"CLI/", "only", ["*/cli/"]),
]
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
SOURCES = (".c", ".cc", ".cpp", ".cxx", ".h", ".hh", ".hpp", ".hxx", ".inl")
SKIP_DIRS = {"tests", ".git"}


def in_folder(path, folder):
    if folder.startswith("*/"):
        return ("/" + path).find("/" + folder[2:]) >= 0
    return path.startswith(folder)


def violations(relpath, text):
    """The broken rules of one file: a list of (line number, message)."""
    out = []
    for number, line in enumerate(text.splitlines(), 1):
        m = INCLUDE.match(line)
        if not m:
            continue
        header = m.group(1)
        for library, pattern, rule, folders in RULES:
            if not re.match(pattern, header):
                continue
            inside = any(in_folder(relpath, f) for f in folders)
            if rule == "only" and not inside:
                out.append((number, f"<{header}> ({library}) may only be included in {', '.join(folders)}"))
            elif rule == "not" and inside:
                out.append((number, f"<{header}> ({library}) may not be included in {', '.join(folders)}"))
    return out


def project_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        top = rel.split(os.sep)[0]
        if top in SKIP_DIRS or top.startswith("build"):
            dirnames[:] = []
            continue
        for name in sorted(filenames):
            if name.endswith(SOURCES):
                yield os.path.normpath(os.path.join(rel, name))


def check(root, files):
    failures = 0
    for rel in files:
        rel = os.path.relpath(os.path.abspath(os.path.join(root, rel)), root) if not os.path.isabs(rel) \
            else os.path.relpath(rel, root)
        if rel.split(os.sep)[0] in SKIP_DIRS or not rel.endswith(SOURCES):
            continue
        try:
            with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
                text = f.read()
        except OSError as e:
            print(f"{rel}: failed to read: {e.strerror}")
            failures += 1
            continue
        for number, message in violations(rel, text):
            print(f"{rel}:{number}: {message} (docs/architecture.md)")
            failures += 1
    return failures


def self_test():
    """The check must be able to fail: a tree with one violation per rule and one allowed use each."""
    cases = {
        "firmware_iface/a.cpp": ("#include <opencv2/core.hpp>\n", 1),
        "controller/devices/b.cpp": ("#include <hidapi/hidapi.h>\n#include <libusb-1.0/libusb.h>\n", 2),
        "controller/transport/c.cpp": ("#include <hidapi/hidapi.h>\n#include <modbus/modbus.h>\n", 0),
        "sim/devices/d.cpp": ("#include <modbus.h>\n#include <opencv2/core.hpp>\n", 2),
        "sim/server/e.cpp": ("#include <modbus.h>\n", 0),
        "pipeline/print/f.cpp": ("#include <GL/osmesa.h>\n#include <hpdf.h>\n", 1),
        "pipeline/render/g.cpp": ("#include <GL/osmesa.h>\n#include <opencv2/core.hpp>\n", 0),
        "pipeline/recipe/h.cpp": ("#include <toml++/toml.h>\n  #  include <pugixml.hpp>\n", 2),
        "common/config/i.cpp": ('#include "toml++/toml.h"\n', 0),
        "pipeline/volume/j.cpp": ("#include <plist/plist.h>\n#include <pugixml.hpp>\n", 0),
        "pipeline/app/k.cpp": ("#include <CLI/CLI.hpp>\n#include <plist/plist.h>\n", 2),
        "sim/cli/l.cpp": ("#include <CLI/CLI.hpp>\n", 0),
        "tests/m.cpp": ("#include <modbus.h>\n", 0),
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, (text, _) in cases.items():
            os.makedirs(os.path.join(root, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        ok = True
        for rel, (text, expected) in cases.items():
            got = len(violations(rel, text)) if not rel.startswith("tests/") else 0
            if got != expected:
                print(f"self-test: {rel}: {got} violations, expected {expected}")
                ok = False
        total = sum(e for _, e in cases.values())
        listed = sorted(project_files(root))
        if "tests/m.cpp" in listed or len(listed) != len(cases) - 1:
            print(f"self-test: the file walk found {listed}")
            ok = False
        with contextlib.redirect_stdout(io.StringIO()):
            found = check(root, listed)
        if found != total:
            print(f"self-test: the tree check found {found} violations, expected {total}")
            ok = False
    print("self-test: " + ("ok" if ok else "FAILED"))
    return 0 if ok else 1


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    args = argv[1:]
    if len(args) >= 2 and args[0] == "--root":
        root, args = os.path.abspath(args[1]), args[2:]
    files = args if args else list(project_files(root))
    failures = check(root, files)
    if failures:
        print(f"check_includes: {failures} include(s) break the rules of docs/architecture.md")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
