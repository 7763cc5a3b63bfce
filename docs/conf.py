"""Sphinx configuration: `make docs` builds build/docs/index.html from this folder.

Sphinx with autodoc, because autodoc imports the compiled module and reads what pybind11 puts
there (docstrings, and signatures with their default values), so the reference of
neurocore._core comes from the bindings themselves with nothing to keep in sync. The maths
(theory.md) and these pages are Markdown or reStructuredText, read by MyST and Sphinx; the
tutorial notebooks (tutorials/*.ipynb, stored without outputs) are read by myst-nb, which
executes each one during the build so that its page shows the outputs and figures of this
build's neurocore. myst-nb reads the Markdown pages too, through the same MyST parser as
myst-parser's (myst-nb is built on it; the two cannot both claim .md).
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
    "myst_nb",  # MyST Markdown (myst-parser's parser) and Jupyter notebooks
]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
# the benchmark summary `make bench` writes and the studies' timing `make bench-studies` writes;
# performance.md includes them. The benchmark study's summary likewise: studies.md includes it
exclude_patterns = ["performance/summary.md", "performance/studies.md", "benchmark/summary.md",
                    "**/.ipynb_checkpoints"]

# the maths: $...$, $$...$$ and amsmath environments; #-links to headings of theory.md
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3

# the notebooks: executed at every build (they are stored without outputs), in a temporary
# folder, in the "python3" kernel of the notebook's metadata, which is the Python running Sphinx
# (jupyter_client starts ipykernel's kernel with sys.executable); a failing cell fails the build
nb_execution_mode = "force"
nb_execution_in_temp = True
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_execution_timeout = 300  # s per cell
nb_merge_streams = True  # a cell's prints as one block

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
