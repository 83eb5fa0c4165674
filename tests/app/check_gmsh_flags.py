#!/usr/bin/env python3
"""Every flag of gmsh 4.8.4's -help (read from `gmsh -help` itself) given to geovm on a
small model: geovm must accept it (exit 0), or, for the flags that need a module geovm
does not have, stop before any work with the one documented error, "Error   : Option
'-x': ... is not implemented yet", and write nothing.
Usage: check_gmsh_flags.py GEOVM_BINARY"""
import os
import re
import subprocess
import sys
import tempfile

SQUARE = """Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5};
Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Surface("plate") = {1};
"""

# Flags refused at start-up because geovm lacks what they need (README, "Command line").
NOT_IMPLEMENTED = {"-match", "-reclassify", "-reparam",
                   "-optimize_ho", "-listen", "-run", "-watch"}

# Arguments for each flag that takes some (by flag, else by the help's argument word).
ARGS = {"-format": ["msh22"], "-algo": ["del2d"], "-order": ["2"], "-setnumber": ["lc", "0.5"],
        "-setstring": ["s", "abc"], "-string": ["lc = 1;"], "-part_weight": ["tri", "2"],
        "-theme": ["gtk+"], "-display": [":0"], "-minterpreter": ["octave"],
        "-pyinterpreter": ["python3"], "-listen": ["sock"], "-watch": ["*.msh"],
        "-o": ["out2.msh"], "-log": ["run.log"], "-option": ["opt.geo"], "-bg": ["bg.png"],
        "-bgm": ["bg.pos"], "-v": ["3"], "-nt": ["1"], "-smooth": ["2"], "-clcurv": ["20"],
        # take a value though gmsh's help does not say so
        "-optimize_threshold": ["0.3"], "-numsubedges": ["2"], "-ho_min": ["0.1"],
        "-ho_max": ["2"], "-ho_nlayers": ["6"]}
ARG_WORDS = {"value", "int", "angle", "file", "files", "string", '"string"', "filename",
             "pattern", "name"}
BY_WORD = {"value": "0.5", "int": "1", "angle": "40", "file": "other.msh", "string": "x",
           "filename": "run.log", "pattern": "*.msh"}


def gmsh_flags():
    """(flag, argument words) for every flag of gmsh -help, the combined ones expanded."""
    text = subprocess.run(["gmsh", "-help"], capture_output=True, text=True).stdout
    out = []
    for line in text.splitlines():
        m = re.match(r"^  (-\S*(?:, -\S*)*)((?: [^ -][^ ]*)*)\s{2,}", line + "  ")
        if not m:
            continue
        # argument words only: a long flag column runs into its help text
        words = []
        for w in m.group(2).split():
            if w not in ARG_WORDS and not w.startswith("["):
                break
            words.append(w)
        for f in m.group(1).split(", "):
            opt = re.fullmatch(r"(-\w+)\[(_?\w+)\]", f)  # -optimize[_netgen]
            alt = re.fullmatch(r"(-\w+_)\[(\w+)\](\w+)", f)  # -part_[no_]topo
            many = re.fullmatch(r"(-\w+_)\[([\w,]+)\]", f)  # -ho_[min,max,nlayers]
            if opt:
                out += [(opt.group(1), words), (opt.group(1) + opt.group(2), words)]
            elif alt:
                out += [(alt.group(1) + alt.group(3), words),
                        (alt.group(1) + alt.group(2) + alt.group(3), words)]
            elif many:
                out += [(many.group(1) + k, words) for k in many.group(2).split(",")]
            else:
                out.append((f, words))
    return out


def main():
    geovm = os.path.abspath(sys.argv[1])
    flags = gmsh_flags()
    failures = []
    if len(flags) < 80:
        failures.append(f"read only {len(flags)} flags from gmsh -help")
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "square.geo"), "w") as f:
            f.write(SQUARE)
        with open(os.path.join(tmp, "meshed.geo"), "w") as f:
            f.write(SQUARE + "Mesh 2;\n")
        with open(os.path.join(tmp, "bg.pos"), "w") as f:  # -bgm: a view over the model
            f.write('View "bg" { ST(-10,-10,0, 10,-10,0, 0,10,0){0.2,0.2,0.2}; };\n')
        with open(os.path.join(tmp, "opt.geo"), "w") as f:
            f.write("Mesh.Algorithm = 5;\n")
        for flag, words in flags:
            args = ARGS.get(flag, [BY_WORD.get(w, "1") for w in words if not w.startswith("[")])
            if flag == "-part_weight":
                args = ARGS[flag]
            model = "meshed.geo" if flag == "-refine" else "square.geo"
            out = os.path.join(tmp, "out.msh")
            if os.path.exists(out):
                os.remove(out)
            cmd = [geovm, flag] + args + [model, "-2", "-o", out]
            if flag in ("-o",):
                cmd = [geovm, model, "-2", flag] + args
            if flag == "-convert":  # every argument after it is a file (check_batch_modes.py)
                cmd = [geovm, flag, model]
            r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp, timeout=120,
                               stdin=subprocess.DEVNULL)
            errors = [l for l in r.stderr.splitlines() if l.startswith("Error")]
            if flag in NOT_IMPLEMENTED:
                ok = (r.returncode == 1 and len(errors) == 1 and not os.path.exists(out) and
                      re.fullmatch(rf"Error   : Option '{re.escape(flag)}': .* is not implemented yet",
                                   errors[0]) is not None)
            else:
                ok = r.returncode == 0 and not errors
            print(f"{'ok  ' if ok else 'FAIL'} {' '.join([flag] + args)}: status {r.returncode}"
                  f"{' ' + errors[0] if errors else ''}", flush=True)
            if not ok:
                failures.append(flag)
    print(f"{len(flags)} flags, {len(failures)} failures: {' '.join(failures)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
