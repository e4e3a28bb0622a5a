"""The project's own promises: the quick start, CI, pins, the notebook list."""

import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def readme_quick_start():
    text = (ROOT / "README.md").read_text()
    section = text.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    block = re.search(r"```bash\n(.*?)```", section, re.S).group(1)
    return [line.split("#")[0].strip() for line in block.strip().splitlines()]


def test_quick_start_is_two_commands_and_ci_runs_the_test_one():
    commands = readme_quick_start()
    assert commands == ["bash workbook.sh lab", "bash workbook.sh test"]
    ci = (ROOT / ".ci" / "run").read_text()
    assert "bash workbook.sh test" in ci


def test_ci_runs_the_notebooks_again_on_one_blas_thread():
    ci = (ROOT / ".ci" / "run").read_text()
    assert "bash workbook.sh variants threads-1 -- notebooks" in ci
    script = (ROOT / "workbook.sh").read_text()
    variants = script.split("    variants)", 1)[1].split("    execute)", 1)[0]
    for setting in ("OPENBLAS_NUM_THREADS=1", "OPENBLAS_NUM_THREADS=2", "OPENBLAS_CORETYPE=Prescott",
                    "NPY_DISABLE_CPU_FEATURES=X86_V3", "AEROWORKBOOK_CACHE=\"$cache\"", "mktemp -d"):
        assert setting in variants, setting
    # a machine that sets the kernel itself keeps it: the Prescott variant is skipped there
    assert "OPENBLAS_CORETYPE:-}${OPENBLAS_L2_SIZE:-}" in variants


def test_an_unknown_variant_is_refused_by_name():
    import subprocess

    r = subprocess.run(["bash", str(ROOT / "workbook.sh"), "variants", "threads-7"], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode != 0 and "unknown variant 'threads-7'" in r.stderr


def test_workbook_script_knows_its_commands():
    script = (ROOT / "workbook.sh").read_text()
    for cmd in ("lab)", "app)", "test)", "variants)", "execute)", "setup)"):
        assert cmd in script
    assert "00-start.ipynb" in script and "app/explorer.ipynb" in script
    assert (ROOT / "app" / "explorer.ipynb").exists()


def test_reading_the_notebooks_does_not_dirty_the_repository():
    """`bash workbook.sh lab` opens JupyterLab on work/, a copy of notebooks/ that git ignores."""
    script = (ROOT / "workbook.sh").read_text()
    lab = script.split("    lab)", 1)[1].split(";;", 1)[0]
    assert "cp -r notebooks work" in lab and "--ServerApp.root_dir=work" in lab and "--fresh" in lab
    ignored = (ROOT / ".gitignore").read_text().split()
    assert "/work/" in ignored and "/work.previous/" in ignored


def pins(lines):
    out = {}
    for line in lines:
        line = line.strip().lstrip("- ").strip()
        if "==" in line and not line.startswith("#"):
            name, version = line.split("==")
            out[name.lower().replace("_", "-")] = version
    return out


def test_environment_yml_mirrors_requirements():
    req = pins((ROOT / "requirements.txt").read_text().splitlines())
    env = pins((ROOT / "environment.yml").read_text().splitlines())
    assert env, "environment.yml pins nothing"
    for name, version in env.items():
        assert req.get(name) == version, f"{name}: environment.yml {version}, requirements.txt {req.get(name)}"
    for needed in ("numpy", "scipy", "matplotlib", "ipywidgets", "jupyterlab", "nbval", "pytest", "ruff"):
        assert needed in req and needed in env


def test_every_notebook_is_on_the_start_page_and_links_resolve():
    notebooks = sorted(p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))
    assert notebooks[0] == "00-start.ipynb"
    start = json.loads((ROOT / "notebooks" / "00-start.ipynb").read_text())
    text = "".join("".join(c["source"]) for c in start["cells"] if c["cell_type"] == "markdown")
    links = set(re.findall(r"\]\(([^)]+\.ipynb)\)", text))
    for nb in notebooks[1:]:
        assert nb in links, f"{nb} is not linked from the start page"
    for link in links:
        assert (ROOT / "notebooks" / link).exists(), f"the start page links a missing {link}"
    readme = (ROOT / "README.md").read_text()
    for nb in notebooks:
        assert nb.removesuffix(".ipynb") in readme, f"{nb} is not in the README's notebook list"


def test_notebooks_are_committed_executed():
    for path in (ROOT / "notebooks").glob("*.ipynb"):
        nb = json.loads(path.read_text())
        code = [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]
        assert all(c.get("execution_count") for c in code), f"{path.name} has unexecuted cells"
        assert nb["metadata"]["kernelspec"]["name"] == "python3", f"{path.name}: use the plain python3 kernel"
        # JupyterLab does not restore saved widget state (the explorers show their text until run), and the
        # explorers' stills would make it 100 kB a notebook: `bash workbook.sh execute` keeps none
        assert "widgets" not in nb["metadata"], f"{path.name} carries saved widget state"


def test_package_data_is_shipped():
    toml = (ROOT / "pyproject.toml").read_text()
    assert "data/*.json" in toml and "*.mplstyle" in toml


def test_readme_images_exist():
    readme = (ROOT / "README.md").read_text()
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", readme)
    assert images, "the README shows no figure"
    for image in images:
        assert (ROOT / image).exists(), image


def test_figure_and_widget_cells_are_ignored_by_nbval():
    """nbval compares text; a cell that shows a figure or a widget must carry the nbval-ignore-output tag."""
    for path in (ROOT / "notebooks").glob("*.ipynb"):
        nb = json.loads(path.read_text())
        for n, cell in enumerate(nb["cells"]):
            if cell["cell_type"] != "code":
                continue
            kinds = {key for out in cell.get("outputs", []) for key in out.get("data", {})}
            if kinds & {"image/png", "application/vnd.jupyter.widget-view+json"}:
                assert "nbval-ignore-output" in cell["metadata"].get("tags", []), f"{path.name} cell {n}"


# Warnings mean something and stay on (the design): no session-wide ignore filter anywhere.

def _ignore_filters(tree):
    import ast

    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr in ("simplefilter", "filterwarnings") and node.args
                and isinstance(node.args[0], ast.Constant) and node.args[0].value == "ignore"):
            yield node.lineno


def test_no_notebook_cell_or_package_module_installs_an_ignore_filter():
    import ast
    import json

    root = ROOT / "aeroworkbook"
    found = []
    for path in sorted(root.rglob("*.py")):
        found += [f"{path.relative_to(root.parent)}:{line}" for line in _ignore_filters(ast.parse(path.read_text()))]
    for path in sorted((root.parent / "notebooks").glob("*.ipynb")):
        for i, cell in enumerate(json.loads(path.read_text())["cells"]):
            if cell["cell_type"] == "code":
                source = "\n".join(line for line in "".join(cell["source"]).splitlines()
                                   if not line.lstrip().startswith(("%", "!")))
                found += [f"{path.name} cell {i}" for _ in _ignore_filters(ast.parse(source))]
    assert found == []
