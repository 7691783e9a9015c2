#!/usr/bin/env python3
# The layer rules, written once: which folder of src/ may include which layer and which system library. The
# `layers` test checks every #include under src/ against them, and the README's table is made from them.
#
#   python3 tests/layers.py SOURCE_DIR            check (exit 1 and one line per violation when one is found)
#   python3 tests/layers.py SOURCE_DIR --readme   write the README's table between its markers
#
# It reads the tree as it is, so it needs no build. CMake enforces the same graph for the project's own headers
# (each target has its own include root); this also catches what CMake cannot: a "../" include, and a system
# header (GLFW, Dear ImGui, nlohmann, ...) that sits in /usr/include where every target can see it.
import re
import sys
from pathlib import Path

# The system libraries and the headers that name them (a prefix of the included path; exact for a file name).
LIBRARIES = {
    "GLM": ["glm/"],
    "SSE2 intrinsics": ["emmintrin.h"],
    "nlohmann-json": ["nlohmann/"],
    "libpng": ["png.h"],
    "the GL loader (glad)": ["glad/", "GL/gl.h", "GL/glext.h", "GL/glcorearb.h"],
    "GLFW": ["GLFW/"],
    "OSMesa": ["GL/osmesa.h"],
    "Dear ImGui": ["imgui.h", "imgui_internal.h", "imgui_stdlib.h", "imgui_impl_", "imgui/"],
    "CLI11": ["CLI/"],
    "POSIX": ["unistd.h", "fcntl.h", "spawn.h", "dlfcn.h", "sys/", "signal.h", "poll.h", "pthread.h"],
}

# The layers, from the bottom up; a file belongs to the row of the most specific folder that holds it.
# include: the prefix the layer's headers are named by (its include root); layers: what it may include besides
# itself; libraries: the system libraries it may name (the C++ standard library is always allowed).
BELOW_EDITOR = ["curves", "scene", "io", "render"]


def rooms(names):
    return ["editor/" + n for n in names.split()]


LAYERS = [
    {"folder": "src/curves", "include": "curves/", "layers": [], "libraries": ["GLM", "SSE2 intrinsics"]},
    {"folder": "src/scene", "include": "scene/", "layers": [], "libraries": []},
    {"folder": "src/io", "include": "io/", "layers": ["curves"],
     "libraries": ["GLM", "nlohmann-json", "libpng", "POSIX"]},
    {"folder": "src/render", "include": "render/", "layers": ["curves", "scene"],
     "libraries": ["GLM", "the GL loader (glad)"]},
    {"folder": "src/platform", "include": "platform/", "layers": [],
     "libraries": ["GLM", "GLFW", "OSMesa", "the GL loader (glad)", "Dear ImGui", "POSIX"]},
    # The editor's rooms (src/app/editor/CMakeLists.txt), each on the layers below and the rooms before it.
    {"folder": "src/app/editor/model", "include": "editor/model/", "layers": BELOW_EDITOR, "libraries": ["GLM"]},
    {"folder": "src/app/editor/tools", "include": "editor/tools/", "layers": BELOW_EDITOR + rooms("model"),
     "libraries": ["GLM"]},
    {"folder": "src/app/editor/edits", "include": "editor/edits/", "layers": BELOW_EDITOR + rooms("model tools"),
     "libraries": ["GLM"]},
    {"folder": "src/app/editor/tour", "include": "editor/tour/", "layers": BELOW_EDITOR + rooms("model tools"),
     "libraries": ["GLM"]},
    {"folder": "src/app/editor/files", "include": "editor/files/", "layers": BELOW_EDITOR + rooms("model tools tour"),
     "libraries": ["GLM", "POSIX"]},
    {"folder": "src/app/editor/readouts", "include": "editor/readouts/",
     "layers": BELOW_EDITOR + rooms("model tools edits"), "libraries": ["GLM"]},
    {"folder": "src/app/editor/ui", "include": "editor/ui/",
     "layers": BELOW_EDITOR + rooms("model tools edits tour files readouts"), "libraries": ["GLM", "Dear ImGui"]},
    {"folder": "src/app/editor/window", "include": "editor/window/",
     "layers": BELOW_EDITOR + ["platform"] + rooms("model tools edits tour files readouts ui"), "libraries": ["GLM"]},
    {"folder": "src/app/commands", "include": "commands/",
     "layers": BELOW_EDITOR + ["platform"] + rooms("model tools edits tour files readouts ui window"),
     "libraries": ["GLM", "CLI11"]},
    {"folder": "src/app", "include": None, "layers": ["commands"], "libraries": []},
]

# The C++ standard library (C++20) and the C headers it carries.
STD = set("""
algorithm any array atomic barrier bit bitset charconv chrono compare complex concepts condition_variable coroutine
deque exception execution expected filesystem format forward_list fstream functional future initializer_list iomanip
ios iosfwd iostream istream iterator latch limits list locale map memory memory_resource mutex new numbers numeric
optional ostream queue random ranges ratio regex scoped_allocator semaphore set shared_mutex source_location span
sstream stack stdexcept stop_token streambuf string string_view syncstream system_error thread tuple type_traits
typeindex typeinfo unordered_map unordered_set utility valarray variant vector version
cassert cctype cerrno cfenv cfloat cinttypes climits clocale cmath csetjmp csignal cstdarg cstddef cstdint cstdio
cstdlib cstring ctime cuchar cwchar cwctype
""".split())

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(folder):
    """The row whose folder holds `folder` (a path relative to the source tree), the most specific one."""
    rows = [r for r in LAYERS if folder == r["folder"] or folder.startswith(r["folder"] + "/")]
    return max(rows, key=lambda r: len(r["folder"])) if rows else None


def name_of(row):
    return row["include"].rstrip("/") if row["include"] else row["folder"]


def layer_named_by(path):
    """The row whose headers an include path names ("io/document.hpp" -> io), the most specific one."""
    rows = [r for r in LAYERS if r["include"] and path.startswith(r["include"])]
    return max(rows, key=lambda r: len(r["include"])) if rows else None


def library_of(path):
    for lib, prefixes in LIBRARIES.items():
        for p in prefixes:
            if path == p or (p.endswith(("/", "_")) and path.startswith(p)):
                return lib
    return None


def violations(source):
    found = []
    for file in sorted((source / "src").rglob("*")):
        if file.suffix not in (".cpp", ".hpp", ".h", ".c", ".inl") or not file.is_file():
            continue
        rel = file.relative_to(source).as_posix()
        row = layer_of(file.parent.relative_to(source).as_posix())
        if row is None:
            found.append(f"{rel}: its folder is in no row of the layer table (tests/layers.py)")
            continue
        own = name_of(row)
        for n, line in enumerate(file.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, path = m.groups()
            where = f"{rel}:{n}: #include {kind}{path}{'>' if kind == '<' else kind}"
            if path.startswith("../") or "/../" in path or path.startswith("./"):
                found.append(f"{where}: climbs out of its folder; name the header by its layer's root")
                continue
            if kind == "<":
                if path in STD:
                    continue
                lib = library_of(path)
                if lib is None:
                    found.append(f"{where}: a system header the layer table does not know (tests/layers.py LIBRARIES)")
                elif lib not in row["libraries"]:
                    found.append(f"{where}: {own} may not use {lib} (the README's layer table)")
                continue
            target = layer_named_by(path)
            if target is None:
                found.append(f"{where}: names no layer; include a header by its layer's root (\"io/document.hpp\")")
            elif target is not row and name_of(target) not in row["layers"]:
                found.append(f"{where}: {own} may not include {name_of(target)} (the README's layer table)")
    return found


BEGIN = "<!-- layers: made from tests/layers.py (python3 tests/layers.py . --readme) -->"
END = "<!-- /layers -->"


def readme_table():
    lines = ["| folder | may include | may use |", "|---|---|---|"]
    for row in LAYERS:
        layers = ", ".join(row["layers"]) or "-"
        libs = ", ".join(["std"] + row["libraries"])
        lines.append(f"| `{row['folder']}` | {layers} | {libs} |")
    return "\n".join(lines)


def readme_with_table(text):
    start, end = text.find(BEGIN), text.find(END)
    if start < 0 or end < start:
        return None
    return text[: start + len(BEGIN)] + "\n" + readme_table() + "\n" + text[end:]


def self_test():
    """The check must be able to fail: a planted tree with one violation of each sort, and one allowed include."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        planted = {
            "src/curves/a.cpp": '#include "../render/view_transform.hpp"\n#include <GLFW/glfw3.h>\n#include <vector>\n',
            "src/io/b.cpp": '#include <nlohmann/json.hpp>\n#include "curves/a.hpp"\n#include "render/x.hpp"\n',
            "src/render/c.cpp": '#include <imgui.h>\n#include <not_a_known_library.h>\n',
        }
        for name, text in planted.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        got = [v.split(": ", 1)[0] for v in violations(root)]
        want = ["src/curves/a.cpp:1", "src/curves/a.cpp:2", "src/io/b.cpp:3",
                "src/render/c.cpp:1", "src/render/c.cpp:2"]
        if got != want:
            print(f"tests/layers.py: the self-test found {got}, expected {want}")
            return False
    return True


def main(argv):
    if len(argv) < 2:
        print("usage: layers.py SOURCE_DIR [--readme]", file=sys.stderr)
        return 2
    source = Path(argv[1])
    readme = source / "README.md"
    text = readme.read_text(encoding="utf-8")
    wanted = readme_with_table(text)
    if wanted is None:
        print(f"README.md: no layer table between {BEGIN} and {END}", file=sys.stderr)
        return 1
    if len(argv) > 2 and argv[2] == "--readme":
        readme.write_text(wanted, encoding="utf-8")
        return 0
    if not self_test():
        return 1
    found = violations(source)
    if wanted != text:
        found.append("README.md: the layer table differs from tests/layers.py (python3 tests/layers.py . --readme)")
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} layer rule(s) broken")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
