#!/usr/bin/env python3
"""The layering of src/, checked by ci/lint.

A file of src/<stage>/ includes only its own stage and the ones before it:
core <- io <- map <- grid <- plan <- cover <- output <- batch; demo and import sit
on map; cli and tools may use any stage.

That holds for the internal headers (src/<stage>/x.hpp) by their folder, and for the
public headers (include/laneplan/x.hpp) by the stage that implements them: the
stage whose objects define what the header declares (its classes' members and its
free functions), read from the release build's object files with nm (one a file,
or one a stage in a unity build: CMakeLists.txt groups the batches so). A public
header implemented by two stages is itself an error; one that only declares
types and inline code belongs to no stage and may be included anywhere.

  ci/layering.py [BUILD_DIR]   # default build/release; without objects, internal headers only
"""
import pathlib
import re
import subprocess
import sys

ORDER = ["core", "io", "map", "grid", "plan", "cover", "output", "batch"]
ALLOWED = {s: set(ORDER[: i + 1]) for i, s in enumerate(ORDER)}
ALLOWED["demo"] = {"core", "io", "map", "demo"}
ALLOWED["import"] = {"core", "io", "map", "import"}

CLASS = re.compile(r"^(?:class|struct)\s+(\w+)\s*(?:final\s*)?[:{]")
# A free function at namespace scope: starts in column 0, a name, then "(".
FUNCTION = re.compile(r"^(?!return|using|typedef|namespace|inline constexpr)"
                      r"[\w:<>,*& ]*?\b(\w+)\(([^)]*)")
STRING = "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >"
QUALIFIER = re.compile(r"\b(?:const|volatile|std|laneplan|detail|io|import|demo)\b|::|[&*]")


def first_type(params):
    """The last identifier of the first parameter's type ("" when none)."""
    first = params.split(",")[0]
    words = re.findall(r"\w+", QUALIFIER.sub(" ", first.split("=")[0]))
    if not words:
        return ""
    return words[-2] if len(words) > 1 and "<" not in first else words[0]


def declared(header):
    """{("class", name)} and {("function", name, first param type)} of a header."""
    names = set()
    depth = 0
    for line in header.read_text().splitlines():
        stripped = line.split("//")[0]
        if stripped.startswith("}") and depth == 0:
            continue  # the end of a namespace, whose start is not counted either
        if depth == 0 or line.startswith(("class", "struct")):
            m = CLASS.match(stripped)
            if m:
                names.add(("class", m.group(1)))
            else:
                m = FUNCTION.match(stripped)
                if m and not stripped.startswith((" ", "}", "#")):
                    names.add(("function", m.group(1), first_type(m.group(2))))
        if not stripped.startswith("namespace"):
            depth += stripped.count("{") - stripped.count("}")
    return names


def defined(obj):
    """The same keys for the strong text symbols an object file defines."""
    out = subprocess.run(["nm", "-C", "--defined-only", str(obj)], capture_output=True,
                         text=True, check=True).stdout
    keys = set()
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) < 3 or parts[1] not in "TDRB":
            continue
        sym = parts[2].replace(STRING, "std::string").replace("__cxx11::", "")
        if "(anonymous namespace)" in sym or "::detail::" in sym or "(" not in sym:
            continue
        qual, args = sym.split("(", 1)
        qual = re.sub(r"<.*>", "", qual)
        scope = qual.split("::")
        if scope[0] != "laneplan":
            continue
        if len(scope) >= 3 and scope[-2][0].isupper():
            keys.add(("class", scope[-2]))
        keys.add(("function", scope[-1], first_type(args.rsplit(")", 1)[0])))
    return keys


UNITY_INCLUDE = re.compile(r'#include "[^"]*/src/([a-z_]+)/[^"/]+\.cpp"')


def unity_stage(obj):
    """The stage of a unity build's object (one batch of files: CMakeLists.txt
    groups the library's by stage), read from its generated source; None when
    the batch is not of one stage of the library."""
    batch = obj.with_suffix("")  # unity_<group>_cxx.cxx
    if not batch.exists():
        return None
    stages = set(UNITY_INCLUDE.findall(batch.read_text()))
    if len(stages) > 1 and stages & set(ALLOWED):
        sys.exit(f"{batch}: a unity batch of several stages {sorted(stages)}: ci/layering.py "
                 "cannot tell which defines what (CMakeLists.txt sets UNITY_GROUP by stage)")
    return stages.pop() if len(stages) == 1 else None


def stage_objects(build):
    """(stage, object file) for every object of the library's stages."""
    root = pathlib.Path(build)
    for obj in root.glob("CMakeFiles/laneplan*.dir/src/*/*.o"):
        source = pathlib.Path("src", obj.parent.name, obj.name[: -len(".o")])
        if source.exists():  # else left behind by a source that moved or went
            yield obj.parent.name, obj
    for obj in root.glob("CMakeFiles/laneplan*.dir/Unity/*.o"):
        stage = unity_stage(obj)
        if stage:
            yield stage, obj


def header_stages(build):
    """Public header -> the set of stages implementing it (from object files)."""
    objects = {}
    for stage, obj in stage_objects(build):
        if stage not in ALLOWED:
            continue  # cli, tools: programs, not the library
        objects.setdefault(stage, set()).update(defined(obj))
    stages = {}
    for header in sorted(pathlib.Path("include").rglob("*.hpp")):
        names = declared(header)
        key = str(header.relative_to("include"))
        stages[key] = {s for s, keys in objects.items() if keys & names}
    return stages, bool(objects)


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    stages, have_objects = header_stages(build)
    bad = []
    for header, owners in stages.items():
        if len(owners) > 1:
            bad.append(f"include/{header}: implemented by more than one stage: {sorted(owners)}")
    for f in sorted(pathlib.Path("src").rglob("*.[ch]pp")):
        stage = f.parts[1] if len(f.parts) > 2 else None
        if stage not in ALLOWED:
            continue  # cli, tools: the executables may use any stage
        for n, line in enumerate(f.read_text().splitlines(), 1):
            m = re.match(r'#include "(([a-z_]+)/[a-z_/]+\.hpp)"', line)
            if not m:
                continue
            if m.group(2) == "laneplan":
                owners = stages.get(m.group(1), set())
            else:
                owners = {m.group(2)}
            for owner in owners - ALLOWED[stage]:
                bad.append(f"{f}:{n}: {stage}/ must not include {m.group(1)}, which {owner}/ "
                           f"implements ({line.strip()})")
    if not have_objects:
        print(f"(no object files in {build}: public headers not checked)")
    print("\n".join(bad) if bad else "ok")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
