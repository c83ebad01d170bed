#!/bin/sh
# Audits the DXF template export with ezdxf (`pip install ezdxf`; not run in CI): a strict
# load (ezdxf.readfile), then ezdxf's auditor; fails on any load error or audit error, and
# checks the units ($INSUNITS = 4, mm), the DASHED line type of the reference layers, the
# section blocks inserted side by side and the title block's provenance rows.
# Usage: tools/dxf_audit.sh [path/to/frogbench]   (default target/release/frogbench)
set -eu
bin=${1:-target/release/frogbench}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin" export --format dxf --out "$dir/frog.dxf" --wing \
    --sections 200,300,450,600,900 --reference ref_1in15_semi_ellipse >/dev/null
python3 - "$dir/frog.dxf" <<'PY'
import sys
import ezdxf

path = sys.argv[1]
doc = ezdxf.readfile(path)
auditor = doc.audit()
for e in auditor.errors:
    print("error:", e.message)
for f in auditor.fixes:
    print("fixed:", f.message)
assert doc.dxfversion == "AC1015", doc.dxfversion
assert doc.header["$INSUNITS"] == 4, doc.header["$INSUNITS"]
assert "DASHED" in doc.linetypes, "no DASHED line type"
refs = [l for l in doc.layers if l.dxf.name.startswith("REF_")]
assert refs and all(l.dxf.linetype == "DASHED" for l in refs), "reference layers not dashed"
inserts = [e for e in doc.modelspace() if e.dxftype() == "INSERT"]
xs = [e.dxf.insert.x for e in inserts]
assert len(xs) == 5 and xs == sorted(set(xs)), xs
texts = [e.dxf.text for e in doc.modelspace() if e.dxftype() == "TEXT"]
for row in ("scale: 1:1   units: mm", "sections: x = 200, 300, 450, 600, 900 mm from TP",
            "design source: ", "session file: ", "date: "):
    assert any(t.startswith(row) for t in texts), f"title block lacks '{row}': {texts}"
print(f"{path}: AC1015, $INSUNITS 4, {len(refs)} dashed reference layers, "
      f"{len(inserts)} section blocks, {len(texts)} title block rows, "
      f"{len(auditor.errors)} audit errors, "
      f"{len(auditor.fixes)} fixes")
sys.exit(1 if auditor.has_errors else 0)
PY
