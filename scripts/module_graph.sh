#!/usr/bin/env bash
# docs/module-graph.png: the core/ module graph as CMake declares it (bedlab_module DEPS in
# core/CMakeLists.txt), from `cmake --graphviz` and Graphviz's dot. Needs graphviz
# (Debian: apt-get install -y --no-install-recommends graphviz).
#   scripts/module_graph.sh [BUILD_DIR=build-graph]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build-graph}"
cmake -S . -B "$BUILD" -DBEDLAB_TESTS=OFF -DBEDLAB_BENCH=OFF -DBEDLAB_WITH_VIEWS=OFF --graphviz="$BUILD/graph/modules.dot" >/dev/null
# Keep the core modules (bedlab_<folder>) and the edges between them; name nodes by folder.
python3 - "$BUILD/graph/modules.dot" "$BUILD/graph/core.dot" <<'PY'
import re, sys
src = open(sys.argv[1]).read()
names = dict(re.findall(r'"(node\d+)" \[ label = "([^"]+)"', src))
skip = {"bedlab_base", "bedlab_hdf5", "bedlab_core", "bedlab_module_graph"}
keep = {n: l[len("bedlab_"):] for n, l in names.items() if l.startswith("bedlab_") and l not in skip}
edges = sorted({(keep[a], keep[b]) for a, b in re.findall(r'"(node\d+)" -> "(node\d+)"', src) if a in keep and b in keep})
with open(sys.argv[2], "w") as out:
    out.write('digraph modules {\n  rankdir=TB; nodesep=0.35; ranksep=0.6;\n  label="core/ modules, top floor first: each arrow points to a module it depends on (bedlab_module DEPS)";\n'
              '  labelloc=t; fontname="DejaVu Sans"; fontsize=14;\n  node [shape=box, style=filled, fillcolor="#e8f0fe", fontname="DejaVu Sans"];\n')
    for n in sorted(set(keep.values())): out.write(f'  "{n}";\n')
    for a, b in edges: out.write(f'  "{a}" -> "{b}";\n')
    out.write('}\n')
PY
dot -Tpng -Gdpi=110 "$BUILD/graph/core.dot" -o docs/module-graph.png
echo "wrote docs/module-graph.png"
