#!/usr/bin/env bash
# Regenerates every golden frame of tests/goldens/goldens.json with the pbrcheck given (default
# build/pbrcheck), exactly as tests/golden_test renders them. Review the new PNGs before committing.
#   tests/goldens/update.sh [path/to/pbrcheck]     (or: cmake --build build --target update_goldens)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pbrcheck=${1:-$here/../../build/pbrcheck}
python3 - "$here" "$pbrcheck" <<'PY'
import json, os, shutil, subprocess, sys, tempfile
here, pbrcheck = sys.argv[1], sys.argv[2]
spec = json.load(open(os.path.join(here, "goldens.json")))
with tempfile.TemporaryDirectory() as tmp:
    for case in spec["cases"]:
        out = os.path.join(tmp, case["name"])
        args = [pbrcheck, "render", "-o", out, "--quiet"] + spec["render"]
        for s in case["set"]:
            args += ["--set", s]
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
        shutil.copyfile(os.path.join(out, "frame.png"), os.path.join(here, case["name"] + ".png"))
        print("updated", os.path.join(here, case["name"] + ".png"))
PY
