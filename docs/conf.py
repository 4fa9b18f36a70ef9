# Sphinx configuration of the USER-ANNULUS documentation (built by
# tools/check-habits with Debian's python3-sphinx, warnings as errors):
#   sphinx-build -W --keep-going -b html docs <dir>
project = "USER-ANNULUS"
author = "USER-ANNULUS developers"
copyright = "USER-ANNULUS developers"

# Only Sphinx's own extensions: the build needs nothing beyond Debian's package.
extensions = ["sphinx.ext.mathjax"]
root_doc = "index"
source_suffix = {".rst": "restructuredtext"}
exclude_patterns = ["README.md", "_build"]
html_theme = "alabaster"  # Sphinx's default, shipped with Debian's Sphinx
html_static_path = []


def setup(app):
    # The pages mark LAMMPS input like the LAMMPS manual does; Pygments has no
    # lexer for it, so it is shown as plain text.
    from pygments.lexers.special import TextLexer

    app.add_lexer("LAMMPS", TextLexer)
