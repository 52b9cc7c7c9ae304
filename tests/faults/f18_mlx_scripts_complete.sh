#!/usr/bin/env bash
# F18 (MeshLab 2020.09, documented in docs/meshlab-plugin.md): meshlabserver aborts (SIGABRT,
# before the plugin runs) on a script that leaves out a parameter or gives a RichInt/RichFloat
# that is not a number. So every .mlx script we ship or show — tests/plugin/*.mlx and the
# FilterScript examples of docs/meshlab-plugin.md — must list exactly the parameters that
# plugin/filter_meshinv.cpp declares for its filter, with the declared types, whole numbers within
# int range for RichInt, numbers for RichFloat and an index within range for RichEnum.
# Usage: f18_mlx_scripts_complete.sh SOURCE_DIR
set -u
exec /usr/bin/python3 - "$1" <<'PY'
import re, sys, xml.etree.ElementTree as ET
root = sys.argv[1]
source = open(f"{root}/plugin/filter_meshinv.cpp").read()
names = dict(re.findall(r'constexpr char (k\w+)\[\] = "(\w+)";', source))
filter_ids = dict((m[1], m[0]) for m in re.findall(r'case (k\w+):\s*return "([^"]+)";', source))
declared = {}  # filter id -> {parameter name: type}
# initParameterSet: case kFilter: add_<filter>_parameters(parameters); each such function adds
# the filter's parameters.
functions = dict(re.findall(r'void add_(\w+)_parameters\(RichParameterList& parameters\) \{(.*?)\n\}',
                            source, re.S))
for case, function in re.findall(r'case (k\w+):\s*add_(\w+)_parameters\(parameters\);', source):
    params = re.findall(r'addParam\(\s*(Rich\w+)\(\s*(k\w+)', functions.get(function, ""))
    if params:
        declared[case] = {names[constant]: kind for kind, constant in params}
failures = []
if set(declared) != {"kReconstruct", "kProject"} or not all(declared.values()):
    failures.append(f"could not read the filters' parameters from filter_meshinv.cpp: {declared}")

def check_script(where, text):
    script = ET.fromstring(re.sub(r"<!DOCTYPE[^>]*>", "", text))
    for filter_element in script.iter("filter"):
        title = filter_element.get("name")
        if title not in filter_ids:
            failures.append(f"{where}: unknown filter {title!r}")
            continue
        expected = declared.get(filter_ids[title], {})
        given = {p.get("name"): p for p in filter_element.iter("Param")}
        for name in sorted(set(expected) - set(given)):
            failures.append(f"{where}: {title}: parameter {name} missing")
        for name in sorted(set(given) - set(expected)):
            failures.append(f"{where}: {title}: parameter {name} is not the filter's")
        for name, param in given.items():
            kind, value = param.get("type"), param.get("value")
            if name in expected and kind != expected[name]:
                failures.append(f"{where}: {name} is {kind}, the filter declares {expected[name]}")
            if kind == "RichInt" and not (re.fullmatch(r"-?\d+", value or "")
                                          and -2**31 <= int(value) < 2**31):
                failures.append(f"{where}: {name}={value!r} is not a whole number in int range")
            if kind == "RichFloat":
                try:
                    float(value)
                except (TypeError, ValueError):
                    failures.append(f"{where}: {name}={value!r} is not a number")
            if kind == "RichEnum" and not (re.fullmatch(r"\d+", value or "") and
                                           int(value) < int(param.get("enum_cardinality", "0"))):
                failures.append(f"{where}: {name}={value!r} is not one of its choices")

scripts = 0
for mlx in ("reconstruct.mlx", "project.mlx"):
    check_script(f"tests/plugin/{mlx}", open(f"{root}/tests/plugin/{mlx}").read())
    scripts += 1
doc = open(f"{root}/docs/meshlab-plugin.md").read()
examples = re.findall(r"```xml\n(.*?)```", doc, re.S)
for k, example in enumerate(examples):
    check_script(f"docs/meshlab-plugin.md example {k + 1}", example)
    scripts += 1
shown = {f.get("name") for e in examples for f in ET.fromstring(
    re.sub(r"<!DOCTYPE[^>]*>", "", e)).iter("filter")}
for title in sorted(set(filter_ids) - shown):
    failures.append(f"docs/meshlab-plugin.md shows no script for {title!r}")
for failure in failures:
    print("FAIL:", failure)
print(f"{scripts} scripts checked against {len(declared)} filters")
sys.exit(1 if failures else 0)
PY
