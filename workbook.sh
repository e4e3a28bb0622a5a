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
#   bash workbook.sh execute [NOTEBOOK...]   re-execute every notebook (or the ones named) in place
#   bash workbook.sh student DIR   write the student edition to DIR: the notebooks without their solution cells
#   bash workbook.sh book      build the HTML book from the executed notebooks into build/book/html
#   bash workbook.sh setup     only create or update the environment
# The environment is (re)installed only when requirements.txt or pyproject.toml change.
# AEROWORKBOOK_VENV=DIR puts the environment elsewhere.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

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
        [ -d work ] || cp -r notebooks work
        extra=()
        [ "$(id -u)" = 0 ] && extra+=(--allow-root)   # JupyterLab refuses root without it (containers)
        exec "$VENV/bin/jupyter" lab --ServerApp.root_dir=work --LabApp.default_url=/lab/tree/00-start.ipynb \
            "${extra[@]}" "$@" ;;
    app)
        setup
        # voila.json (read from this directory) ends the kernel of a closed page within a minute; the
        # template in app/jupyter is Voila's lab template without the icon font it fetches from a CDN.
        JUPYTER_PATH="$PWD/app/jupyter${JUPYTER_PATH:+:$JUPYTER_PATH}" \
            exec "$VENV/bin/voila" --template=aeroworkbook app/explorer.ipynb "$@" ;;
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
            --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.kernel_name=python3 "${notebooks[@]}" ;;
    student)
        [ $# -eq 1 ] || die "usage: bash workbook.sh student DIR (the folder for the student edition)"
        setup
        mkdir -p "$1"
        # nbconvert's own tag-based removal: every cell tagged 'solution' goes, and the note that says where the
        # solutions are ('solution-note'); the rest, outputs included, stays.
        "$VENV/bin/jupyter" nbconvert --to notebook --log-level=WARN \
            --TagRemovePreprocessor.enabled=True --TagRemovePreprocessor.remove_cell_tags=solution \
            --TagRemovePreprocessor.remove_cell_tags=solution-note \
            --output-dir "$1" notebooks/[0-9][0-9]-*.ipynb
        cp -r notebooks/figures "$1"/   # the pictures the notebooks show
        echo "workbook.sh: the student edition is in $1 (run it with the package installed: pip install $(pwd))" >&2 ;;
    book)
        setup
        exec "$PY" book/build.py "$@" ;;
    *)
        sed -n '2,/^# AEROWORKBOOK_VENV/p' "$0" | sed 's/^# \{0,1\}//'
        [ -z "$cmd" ] || die "unknown command '$cmd'"
        exit 2 ;;
esac
