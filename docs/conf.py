"""Sphinx configuration: `make docs` builds build/docs/index.html from this folder.

Sphinx with autodoc, because autodoc imports the compiled module and reads what pybind11 puts
there (docstrings, and signatures with their default values), so the reference of
neurocore._core comes from the bindings themselves with nothing to keep in sync. The maths
(theory.md) and these pages are Markdown or reStructuredText, read by myst-parser and Sphinx.
"""

import neurocore

project = "neurocore"
author = "the neurocore developers"
copyright = "2026, the neurocore developers"
release = neurocore.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinxarg.ext",  # the command line, from neurocore.cli.build_parser()
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
# the benchmark summary `make bench` writes; performance.md includes it. The benchmark study's
# summary likewise: studies.md includes it
exclude_patterns = ["performance/summary.md", "benchmark/summary.md"]

# the maths: $...$, $$...$$ and amsmath environments; #-links to headings of theory.md
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3

# RobotArm is optional (built with Pinocchio): without it the page keeps its place, empty
try:
    import neurocore._robot  # noqa: F401
except ImportError:
    autodoc_mock_imports = ["neurocore._robot"]

autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": True}
autodoc_typehints = "signature"
autodoc_class_signature = "separated"  # __init__ documented apart from the class text

html_theme = "furo"
html_title = f"neurocore {release}"
