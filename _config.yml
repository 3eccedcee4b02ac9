# Jupyter Book 1.x configuration for "Geometric Mechanics of Robotic Locomotion".
# Built by `make book` (jupyter-book build . -W -n --keep-going): every warning
# fails the build, so keep this file warning-free.
#
# Offline policy: the built pages must request nothing outside the host that
# serves them.  MathJax, RequireJS and the ipywidgets HTML manager are vendored
# from npm (package.json) into _vendor/ by scripts/vendor_js.py and published
# under _static/.  tests/browser/test_static_site.py enforces this.

title: "Geometric Mechanics of Robotic Locomotion"
author: "The geomech contributors"
copyright: "2026"
logo: ""

only_build_toc_files: true
exclude_patterns:
  - .venv
  - .venv-bench
  - lib
  - tests
  - _build
  - node_modules
  - _vendor
  - "**.ipynb_checkpoints"
  - README.md

execute:
  # Every notebook is re-executed on every build, so the published book always
  # shows what the current `geomech` library computes.  `make book` does the same
  # on every core: it executes the notebooks side by side into an emptied
  # jupyter-cache and builds from that cache (a copy of this file with
  # `execute_notebooks: cache`; see the Makefile); `make book-stored` builds
  # from the stored outputs (`"off"`).  Both rewrite the line below: keep it as is.
  execute_notebooks: force
  timeout: 600
  allow_errors: false
  # Text a cell writes to stderr (warnings, deprecations) is shown on the page
  # AND reported as a build warning, which -W turns into a failed build.
  stderr_output: warn

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - linkify
    - substitution
    - tasklist

bibtex_bibfiles:
  - book/references.bib

# The book's public repository. Binder, JupyterHub, Colab and the repository, issues and
# edit buttons all need it, so while it is empty the pages show none of them (no links to
# nowhere). Set it, e.g. url: https://github.com/ORG/REPO, and book/_ext/book_pages.py
# turns them on: the launch menu on every notebook page, the repository buttons on all.
# tests/browser/test_launch_and_downloads.py builds the book with a sample repository and
# a sample JupyterHub and checks each button's link.
repository:
  url: ""
  path_to_book: ""
  branch: main

html:
  # Off here because Jupyter Book refuses them without a repository URL; the extension
  # turns all three on when repository.url is set.
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: true
  home_page_in_navbar: true
  use_multitoc_numbering: true
  comments:
    hypothesis: false
    utterances: false

# Online extras: links to services outside this host, opened only when a reader clicks
# them (nothing in the book loads from them). jupyterhub_url: the hub the book's readers
# use, if any (the button pulls the repository there with nbgitpuller).
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  jupyterhub_url: ""
  colab_url: https://colab.research.google.com
  deepnote_url: ""
  # "Live Code": the page's cells run on a Binder kernel of the repository (Thebe, loaded
  # from unpkg.com on the click; book/_ext/book_pages.py loads sphinx_thebe only when
  # the repository is set). Offline, `make lab` runs every chapter live instead.
  thebe: true

sphinx:
  # book/_ext/book_pages.py: the .ipynb + .md download menu of every page.
  local_extensions:
    book_pages: book/_ext
  extra_extensions:
    - sphinx_proof
    - sphinx_exercise
    - sphinx.ext.autodoc
    - sphinx.ext.autosummary
    - sphinx.ext.napoleon
    - sphinx.ext.viewcode
  config:
    # The full extension list: Jupyter Book 1.0.4's defaults + bibtex +
    # extra_extensions above, MINUS sphinx_thebe, which book_pages loads only
    # when repository.url is set (Thebe needs a Binder of the repository), and
    # which puts its inline `const THEBE_JS_URL = ...` script into every page
    # twice (a SyntaxError; book_pages drops the repeat).  This value
    # replaces Jupyter Book's list, so keep it in sync with extra_extensions.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx.ext.intersphinx
      - sphinx_design
      - sphinx_book_theme
      - sphinxcontrib.bibtex
      - sphinx_proof
      - sphinx_exercise
      - sphinx.ext.autodoc
      - sphinx.ext.autosummary
      - sphinx.ext.napoleon
      - sphinx.ext.viewcode
      - book_pages
    # API reference (book/api/*.md): Google-style docstrings through napoleon; the type
    # hints stay in the signatures as text (no cross-reference targets for numpy types).
    autodoc_member_order: bysource
    autodoc_typehints: none
    autosummary_generate: false
    napoleon_google_docstring: true
    napoleon_numpy_docstring: false
    napoleon_use_rtype: false
    add_module_names: false
    # sympy's and numpy's classes appear in dataclass field types, but neither ships an
    # inventory here (the build is offline): do not ask for targets that cannot exist.
    nitpick_ignore_regex:
      - ["py:class", "sympy\\..*"]
      - ["py:class", "numpy\\..*"]
    # _vendor/ (created by scripts/vendor_js.py, gitignored) is copied into
    # _build/html/_static/.  Never create a root _static/ folder: Jupyter Book
    # would inject every .js/.css found there into every page.
    # assets/ holds the book's own CSS (committed).
    html_static_path: ["_vendor", "assets"]
    html_css_files: ["css/geomech.css"]
    # Local MathJax 3 (relative paths are resolved against _static/).
    mathjax_path: "mathjax/es5/tex-chtml.js"
    mathjax3_config:
      tex:
        # Without `noundefined`, an unknown macro is a TeX error (rendered as
        # mjx-merror, which the browser check reports) instead of red text.
        packages: {"[-]": ["noundefined"]}
    # Local replacement for myst-nb's default nb_ipywidgets_js (which points
    # at cdnjs require.min.js 2.3.4 and jsdelivr html-manager@1.0.6).  These
    # scripts are only added to pages whose notebook carries widget state.
    # Attributes as myst-nb's defaults, except:
    #  - no `integrity`: myst-nb's hash is for the CDN file; same-origin files
    #    need none.
    #  - `data-jupyter-widgets-cdn`: embed-amd.js falls back to this URL for
    #    widget modules it does not bundle (it bundles @jupyter-widgets/base,
    #    controls and output, i.e. all of ipywidgets).  Pointing it at a
    #    non-existent local folder keeps such a fallback on this host, where
    #    it fails visibly (404 + console error in the browser check) instead
    #    of silently fetching code from a CDN.
    #  - html-manager/offline-setup.js (ours, scripts/widgets-offline-setup.js)
    #    runs in between: it points RequireJS at the folder of embed-amd.js
    #    (for the fonts it loads) and gives MathJax 3 the MathJax 2
    #    `Hub.Queue` that the widgets call to typeset their labels.
    nb_ipywidgets_js:
      requirejs/require.js:
        crossorigin: anonymous
      html-manager/offline-setup.js:
        crossorigin: anonymous
      html-manager/embed-amd.js:
        data-jupyter-widgets-cdn: "no-widget-cdn/"
        crossorigin: anonymous
    bibtex_reference_style: author_year
    # Markdown that a cell displays (e.g. geomech_book.errata.comparison) is parsed as MyST, so
    # it may hold math, roles and directives.
    nb_render_markdown_format: myst
    html_context:
      # pydata-sphinx-theme otherwise gets an empty default mode and logs
      # "Got invalid theme mode" to the console on every page.  Light, since
      # the figures are drawn for a light background (readers can still
      # switch with the theme button).
      default_mode: light
