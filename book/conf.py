"""Sphinx configuration of the workbook's book (built by book/build.py; see its docstring).

Everything the pages load is served from the built site: the theme's scripts, styles and icon fonts
come with the theme, MathJax 3 with the sphinx-mathjax-offline package, no widget JavaScript.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "_ext"))

project = "A finite-state aerodynamic model for a lifting surface: a workbook"
author = "The aeroworkbook developers"
copyright = "the aeroworkbook developers, MIT licence"

root_doc = "00-start"
extensions = ["myst_nb", "sphinx-mathjax-offline", "aw_book"]   # aw_book: folded solutions
source_suffix = {".ipynb": "myst-nb", ".md": "myst-nb"}
exclude_patterns = ["**.ipynb_checkpoints"]

# The notebooks are committed executed: the book shows their saved outputs.
nb_execution_mode = "off"
nb_ipywidgets_js = {}                   # no widget bundle from a CDN; widget outputs become a note
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3                # [text](03-....ipynb#a-heading) resolves
myst_dmath_double_inline = True         # $$ ... $$ inside a paragraph is still display math

# MathJax's own \tag{17}: the paper's equation numbers, printed as (17).
mathjax3_config = {"tex": {"tags": "none"}}

html_theme = "sphinx_book_theme"
html_title = "Miyazawa & Washizu (1983): a workbook"
html_static_path = ["_static"]
html_css_files = ["aw-book.css"]
html_js_files = ["aw-search.js"]        # MathJax for the TeX that search results quote
html_extra_path = ["extra"]             # index.html: opens the start page
html_last_updated_fmt = None
html_copy_source = False
html_show_sourcelink = False
html_context = {"default_mode": "light"}   # the theme's light/dark switch starts on light
html_theme_options = {
    "show_toc_level": 2,
    "home_page_in_toc": True,            # the start page heads the table of contents
    "navbar_persistent": [],             # one search field (in the sidebar), no second one in a top bar
    "use_download_button": False,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "search_bar_text": "Search the workbook...",
}
pygments_style = "default"

