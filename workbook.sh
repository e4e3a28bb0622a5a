#!/usr/bin/env bash
# Set up the workbook's environment (a virtual environment in .venv with the pinned
# requirements) and run one of:
#   bash workbook.sh lab       open JupyterLab on your working copy of the notebooks, work/ (git ignores it;
#                              made from notebooks/ once; 'lab --fresh' remakes it, the old one kept in work.previous/)
#   bash workbook.sh app       the explorer as a web app (Voila), app/explorer.ipynb
#   bash workbook.sh test      run every test: ruff, the unit tests and strict nbval on the notebooks
#   bash workbook.sh variants [NAME...] [-- PYTEST-ARGS]   the unit tests and strict nbval under settings that
#                              stand for other machines, each with a fresh cache: threads-1, threads-2, prescott,
#                              no-x86-v3 (default: all four; see README, "Every machine")
#   bash workbook.sh execute [NOTEBOOK...]   re-execute every notebook (or the ones named) in place (keeping no
#                              widget state: JupyterLab does not restore it, and the explorers show their text)
#   bash workbook.sh student DIR   write the student edition to DIR: the notebooks without their solution cells
#                              (DIR new or empty, outside the repository; 'student --force DIR' writes into a
#                              folder that has files, keeping those it replaces in DIR/backup-TIME/)
#   bash workbook.sh book      build the HTML book from the executed notebooks into build/book/html
#                              ('book --serve [--port N]' then serves it on http://127.0.0.1:8000 until
#                              Ctrl-C: opened as a file, its search cannot quote the pages)
#   bash workbook.sh grade SUBMISSIONS   grade the students' notebooks (one folder or .zip per student, or nbgrader's
#                              submitted/): each runs in a fresh kernel, every exercise is marked by the package's
#                              own check; writes gradebook.csv, feedback/, summary.csv and summary.png into
#                              ./grades ('grade SUBMISSIONS --out DIR --notebooks 03,07 --jobs N --timeout S')
#   bash workbook.sh setup     only create or update the environment
# The environment is (re)installed only when requirements.txt or pyproject.toml change.
# AEROWORKBOOK_VENV=DIR puts the environment elsewhere.
set -euo pipefail
CALLER_DIR=$PWD     # a folder named on the command line is relative to where the command was given
cd "$(dirname "${BASH_SOURCE[0]}")"
HERE=$(pwd -P)

VENV="${AEROWORKBOOK_VENV:-.venv}"
PY="$VENV/bin/python"

die() { echo "workbook.sh: $*" >&2; exit 1; }

make_venv() {
    command -v python3 >/dev/null || die "python3 is not installed (on Debian: apt-get install python3)"
    python3 -c 'import sys; sys.exit(sys.version_info < (3, 10))' \
        || die "Python >= 3.10 is needed; python3 is $(python3 -V 2>&1)"
    if python3 -m venv "$VENV" 2>/dev/null; then
        return
    fi
    rm -rf "$VENV"
    # Debian ships venv and ensurepip separately from python3.
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        echo "workbook.sh: python3 cannot create a virtual environment; installing Debian's python3-venv" >&2
        ver=$(python3 -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "python${ver}-venv" >/dev/null \
            || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
        python3 -m venv "$VENV" || die "python3 -m venv still fails after installing python3-venv"
    else
        die "python3 cannot create a virtual environment: install Debian's python3-venv (sudo apt-get install python3-venv) and run again"
    fi
}

setup() {
    if ! { [ -x "$PY" ] && "$PY" -m pip --version >/dev/null 2>&1; }; then
        # A half-made environment is made again; one this user cannot change is not removed.
        if [ -e "$VENV" ] && ! [ -w "$VENV" ]; then
            die "the environment $VENV does not run for this user and is not this user's to remake: run as its owner, or set AEROWORKBOOK_VENV to a folder of your own"
        fi
        rm -rf "$VENV"
        make_venv
    fi
    local stamp
    stamp=$(cat requirements.txt pyproject.toml | "$PY" -c 'import hashlib, sys; print(hashlib.sha256(sys.stdin.buffer.read()).hexdigest())')
    if [ "$(cat "$VENV/.installed" 2>/dev/null)" != "$stamp" ]; then
        echo "workbook.sh: installing the pinned requirements into $VENV (once; a few minutes)" >&2
        "$PY" -m pip install --quiet --disable-pip-version-check --upgrade pip
        "$PY" -m pip install --quiet --disable-pip-version-check -r requirements.txt
        "$PY" -m pip install --quiet --disable-pip-version-check --no-deps -e .
        # No "Jupyter news" pop-up over the workbook (the setting lives inside the environment).
        "$VENV/bin/jupyter" labextension disable --level=sys_prefix "@jupyterlab/apputils-extension:announcements" \
            >/dev/null 2>&1 || true
        echo "$stamp" > "$VENV/.installed"
    fi
    check_installed_from_here
}

# An environment installed (editable) from another clone gives the notebook kernels that clone's package while
# the tests here import this one; the stamp above cannot tell. find_spec locates the package without running it.
check_installed_from_here() {
    local found
    found=$("$PY" -I -c 'import importlib.util as u, os; s = u.find_spec("aeroworkbook")
print(os.path.dirname(os.path.realpath(s.origin)) if s and s.origin else "")')
    if [ -z "$found" ]; then
        echo "workbook.sh: $VENV does not have the aeroworkbook package; installing this checkout into it" >&2
        "$PY" -m pip install --quiet --disable-pip-version-check --no-deps -e .
    elif [ "$found" != "$HERE/aeroworkbook" ]; then
        die "the environment $VENV imports aeroworkbook from ${found%/aeroworkbook}, not from this checkout ($HERE): its notebook kernels would run that code while the tests run this one. Use an environment of this checkout (unset AEROWORKBOOK_VENV, or point it at a new folder), or install this checkout into that one: $PY -m pip install --no-deps -e $HERE"
    fi
}

STAGE=""    # student: the edition is written here, inside DIR, and moved into place only when it is whole
trap '[ -z "$STAGE" ] || rm -rf "$STAGE"' EXIT

# The student edition, into a folder outside the repository (in notebooks/ it would replace the key with the
# edition); a folder that has files already (a student's own notebook, say) is written into only with --force,
# and what the edition replaces there is moved into DIR/backup-TIME/.
student() {
    local usage="usage: bash workbook.sh student [--force] DIR (a new or empty folder outside the repository)"
    local force="" dir="" arg
    for arg in "$@"; do
        case "$arg" in
            --force) force=1 ;;
            -*) die "unknown option '$arg'; $usage" ;;
            *) [ -z "$dir" ] || die "$usage"; dir=$arg ;;
        esac
    done
    [ -n "$dir" ] || die "$usage"
    case "$dir" in /*) ;; *) dir="$CALLER_DIR/$dir" ;; esac
    command -v python3 >/dev/null || die "python3 is not installed (on Debian: apt-get install python3)"
    local real
    real=$(python3 -c 'import os, sys; print(os.path.realpath(sys.argv[1]))' "$dir")
    case "$real/" in
        "$HERE"/*) die "$real is inside the repository ($HERE): give a folder outside it, e.g. ~/aeroworkbook-student (the edition would mix with the workbook's own files; in notebooks/ it would replace the key)" ;;
    esac
    if [ -e "$real" ] || [ -L "$real" ]; then
        [ -d "$real" ] || die "$real exists and is not a folder"
        { [ -r "$real" ] && [ -w "$real" ] && [ -x "$real" ]; } || die "cannot write into $real: it is read-only"
        if [ -z "$force" ] && [ -n "$(ls -A "$real")" ]; then
            die "$real is not empty: the edition would replace files in it; give a new or empty folder, or add --force to write into it, keeping the files it replaces in $real/backup-TIME/"
        fi
    fi
    setup
    # On Ctrl-C or SIGTERM the EXIT trap removes the half-written edition.
    trap 'echo "workbook.sh: interrupted: the student edition was not written" >&2; exit 130' INT
    trap 'echo "workbook.sh: terminated: the student edition was not written" >&2; exit 143' TERM
    local out
    out=$(mkdir -p -- "$real" 2>&1) || die "cannot create $real: ${out##*: }"
    STAGE=$(mktemp -d "$real/.student.XXXXXX" 2>&1) || { out=$STAGE; STAGE=""; die "cannot write into $real: ${out##*: }"; }
    # nbconvert's own tag-based removal: every cell tagged 'solution' goes, the note that says where the
    # solutions are ('solution-note') and the notes for instructors ('instructor': where the key is); the rest,
    # outputs included, stays.
    if ! "$VENV/bin/jupyter" nbconvert --to notebook --log-level=WARN \
            --TagRemovePreprocessor.enabled=True --TagRemovePreprocessor.remove_cell_tags=solution \
            --TagRemovePreprocessor.remove_cell_tags=solution-note \
            --TagRemovePreprocessor.remove_cell_tags=instructor \
            --output-dir "$STAGE" notebooks/[0-9][0-9]-*.ipynb 2>"$STAGE/.nbconvert.log"; then
        die "nbconvert could not write the edition into $real: $(grep . "$STAGE/.nbconvert.log" | tail -n 1)"
    fi
    cp -r notebooks/figures "$STAGE"/   # the pictures the notebooks show
    local backup="" path name n=1
    for path in "$STAGE"/*.ipynb "$STAGE"/figures; do
        name=${path##*/}
        if [ -e "$real/$name" ] || [ -L "$real/$name" ]; then
            if [ -z "$backup" ]; then
                backup="$real/backup-$(date +%Y%m%d-%H%M%S)"
                while [ -e "$backup" ]; do backup="$real/backup-$(date +%Y%m%d-%H%M%S)-$n"; n=$((n + 1)); done
                mkdir "$backup"
            fi
            mv -- "$real/$name" "$backup/"
        fi
        mv -- "$path" "$real/$name"
    done
    echo "workbook.sh: the student edition is in $real (run it with the package installed: pip install $HERE)" >&2
    [ -z "$backup" ] || echo "workbook.sh: the files it replaced are kept in $backup" >&2
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
    setup)
        setup ;;
    lab)
        setup
        # Reading and running the notebooks changes them (outputs, widget state): do it in a copy.
        if [ "${1:-}" = "--fresh" ]; then
            shift
            if [ -d work ]; then rm -rf work.previous; mv work work.previous; fi
        fi
        if [ ! -d work ]; then
            cp -r notebooks work
            rm -f work/nbval-sanitize.cfg     # the test suite's, not a reader's
        fi
        extra=()
        [ "$(id -u)" = 0 ] && extra+=(--allow-root)   # JupyterLab refuses root without it (containers)
        exec "$VENV/bin/jupyter" lab --ServerApp.root_dir=work --LabApp.default_url=/lab/tree/00-start.ipynb \
            "${extra[@]}" "$@" ;;
    app)
        setup
        # voila.json (read from this directory) keeps one kernel running the app ahead of the next reader
        # and ends the kernel of a closed page within a minute; the template in app/jupyter is Voila's lab
        # template without the icon font it fetches from a CDN; app/voila_server.py is Voila without the
        # traceback a closed page leaves in its log.
        JUPYTER_PATH="$PWD/app/jupyter${JUPYTER_PATH:+:$JUPYTER_PATH}" \
            exec "$PY" app/voila_server.py --template=aeroworkbook app/explorer.ipynb "$@" ;;
    test)
        setup
        "$VENV/bin/ruff" check .
        # pytest's options (strict nbval, the sanitizer, the test paths) are in pyproject.toml.
        exec "$PY" -m pytest "$@" ;;
    variants)
        setup
        names=()
        while [ $# -gt 0 ] && [ "$1" != "--" ]; do names+=("$1"); shift; done
        [ "${1:-}" = "--" ] && shift
        [ ${#names[@]} -gt 0 ] || names=(threads-1 threads-2 prescott no-x86-v3)
        # Some processors need OPENBLAS_CORETYPE (or OPENBLAS_L2_SIZE) set: leave them as they are and skip
        # the variant that would change the kernel.
        machine_sets_kernel=""
        [ -n "${OPENBLAS_CORETYPE:-}${OPENBLAS_L2_SIZE:-}" ] && machine_sets_kernel=1
        failed=() skipped=() passed=()
        for name in "${names[@]}"; do
            case "$name" in
                threads-1) setting=(OPENBLAS_NUM_THREADS=1) ;;
                threads-2) setting=(OPENBLAS_NUM_THREADS=2) ;;
                prescott) setting=(OPENBLAS_CORETYPE=Prescott) ;;   # OpenBLAS's generic x86-64 kernels
                no-x86-v3) setting=(NPY_DISABLE_CPU_FEATURES=X86_V3) ;;  # numpy without its AVX2/FMA loops
                *) die "unknown variant '$name' (threads-1, threads-2, prescott, no-x86-v3)" ;;
            esac
            if [ "$name" = prescott ] && [ -n "$machine_sets_kernel" ]; then
                echo "workbook.sh: skipping variant $name: this machine sets OPENBLAS_CORETYPE/OPENBLAS_L2_SIZE" >&2
                skipped+=("$name"); continue
            fi
            cache=$(mktemp -d)
            echo "workbook.sh: variant $name (${setting[*]}), fresh cache" >&2
            if env "${setting[@]}" AEROWORKBOOK_CACHE="$cache" "$PY" -m pytest -p no:cacheprovider "$@"; then
                passed+=("$name")
            else
                failed+=("$name")
            fi
            rm -rf "$cache"
        done
        echo "workbook.sh: variants passed: ${passed[*]:-none}; failed: ${failed[*]:-none}; skipped: ${skipped[*]:-none}" >&2
        [ ${#failed[@]} -eq 0 ] ;;
    execute)
        setup
        if [ $# -gt 0 ]; then notebooks=("$@"); else mapfile -t notebooks < <(ls notebooks/[0-9][0-9]-*.ipynb); fi
        MPLBACKEND=module://matplotlib_inline.backend_inline \
            "$VENV/bin/jupyter" nbconvert --to notebook --execute --inplace \
            --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.kernel_name=python3 \
            --ExecutePreprocessor.store_widget_state=False "${notebooks[@]}" ;;
    student)
        student "$@" ;;
    book)
        setup
        exec "$PY" book/build.py "$@" ;;
    grade)
        setup
        # Paths on the command line are the caller's: run from there, with this checkout's environment.
        py=$(cd "$(dirname "$PY")" && pwd -P)/$(basename "$PY")
        cd "$CALLER_DIR"
        exec "$py" -m aeroworkbook grade "$@" ;;
    *)
        sed -n '2,/^# AEROWORKBOOK_VENV/p' "$0" | sed 's/^# \{0,1\}//'
        [ -z "$cmd" ] || die "unknown command '$cmd'"
        exit 2 ;;
esac
