#!/usr/bin/env python3
"""Copies an Open-RMF .building.yaml without the sections `recur import rmf` never reads
(furniture models, walls, floors, drawings' layers, crowd simulation), line by line, so that
the rest keeps the original text. Usage: trim-rmf-map.py IN OUT"""
import re
import sys

# Level sections (4 spaces in) and top-level sections that the importer ignores.
DROP_LEVEL = {"models", "walls", "floors", "layers", "features", "constraints", "holes",
              "physical_features", "wall_graph"}
DROP_TOP = {"crowd_sim"}

out, skip = [], None
for line in open(sys.argv[1], encoding="utf-8"):
    m = re.match(r"^( *)([A-Za-z0-9_]+):", line)
    if m:
        indent = len(m.group(1))
        if skip is not None and indent <= skip:
            skip = None
        if skip is None and ((indent == 4 and m.group(2) in DROP_LEVEL) or
                             (indent == 0 and m.group(2) in DROP_TOP)):
            skip = indent
            continue
    if skip is None:
        out.append(line)
open(sys.argv[2], "w", encoding="utf-8").write("".join(out))
