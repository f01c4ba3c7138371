title: "Biphasic cartilage contact with tangential displacements: an executable compendium"
author: "The cartilage compendium team, after A.A. Koroleva, S.V. Rogosin and G.S. Mishuris"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "README.md", "**/.ipynb_checkpoints/*", "tests/*", "cartilage/*", ".pytest_cache/*", ".hypothesis/*", ".ruff_cache/*", "figures/*", "*.egg-info/*", "book/_ext/*", "book/_static/*"]

execute:
  # The book is built from the chapters' stored outputs: `make test` first executes every chapter twice under nbval,
  # which compares each cell's output with the stored one, so the build shows what has just been reproduced and
  # starts no kernel (tools/kernels.py says why that matters on a busy machine); `make notebooks` stores them.
  execute_notebooks: "off"
  # seconds per cell, for nbval and `make notebooks`: the slowest cell takes 17 s on a quiet machine (identities,
  # sympy) and up to 9 times longer with the cores loaded (load average 18 on 2 cores), so a stall fails a cell
  # within four times that, naming the chapter and the cell
  timeout: 600
  allow_errors: false
  stderr_output: warn

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - book/references.bib

html:
  favicon: book/images/favicon.png
  use_issues_button: false
  use_repository_button: false
  use_download_button: true
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  thebe: false

sphinx:
  # book/_ext/offline.py: no script from another host (thebe removed, BokehJS served by the book)
  local_extensions:
    offline: book/_ext
    # book/_ext/gallery_images.py: the gallery page's images, from the chapters, written into the built book
    gallery_images: book/_ext
    # book/_ext/paper_numbers.py: the printed equation number after every cited label, EqFP_new (2.14)
    paper_numbers: book/_ext
    # book/_ext/exercises.py: answers only inside their dropdowns; hide_solutions (below) for a build for students
    exercises: book/_ext
    # book/_ext/citation.py: a "cite this" block from CITATION.cff and a link to the source on every page
    citation: book/_ext
  extra_extensions:
    - sphinx_proof
    # MathJax 3 served from the book itself, so equations render offline too
    - sphinx-mathjax-offline
  config:
    # book/_static/book.css: long code wraps, tables and equations fit narrow screens
    html_static_path: ["book/_static"]
    html_css_files: ["book.css"]
    # true in the students' build (make book-student): no Solution or Answer, in the pages or the downloads
    hide_solutions: false
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    nb_execution_raise_on_error: true
    # one stdout block per cell, however the kernel happened to flush it
    nb_merge_streams: true
    # the live ipywidgets explorers are for Jupyter; no widget manager from cdnjs/jsdelivr in the book
    nb_ipywidgets_js: {}
    mathjax3_config:
      # typeset the equations as they scroll into view (MathJax's lazy typesetting, served with the rest): a long
      # chapter no longer holds the browser's main thread for a second and more while it loads
      loader:
        load: ["ui/lazy"]
      tex:
        macros:
          K: "\\mathcal{K}"
          dd: "\\mathrm{d}"
          x: "\\mathbf{x}"
